// SPDX-License-Identifier: BSD-3-Clause
// Clouds with exact geodesic distances from one source, and the measure of issue 25, shared by
// the geodesic tests (lboTestGeodesic.cxx) and the accuracy benchmark (lboGeodesicAccuracy).
#ifndef lboTestGeodesicCases_h
#define lboTestGeodesicCases_h

#include "lboCloud.h"
#include "lboGeodesic.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

namespace lbo
{
namespace shapes
{
/// A cloud, one source and the exact geodesic distance of every point from it.
struct GeodesicCase
{
  std::string Name;
  Points P;
  Index Source = 0;
  Eigen::VectorXd Exact;
};

/// The unit sphere (Fibonacci or i.i.d. random, seeded) from its highest point: great circles.
inline GeodesicCase SphereCase(Index n, bool random, unsigned seed = 7)
{
  GeodesicCase c;
  c.Name = random ? "random sphere" : "Fibonacci sphere";
  c.P = random ? RandomSphere(n, seed) : FibonacciSphere(n);
  for (Index i = 0; i < n; ++i)
  {
    c.Source = c.P(2, i) > c.P(2, c.Source) ? i : c.Source;
  }
  c.Exact.resize(n);
  for (Index i = 0; i < n; ++i)
  {
    c.Exact[i] = std::acos(std::clamp(c.P.col(i).dot(c.P.col(c.Source)), -1.0, 1.0));
  }
  return c;
}

/// I.i.d. uniform points (seeded) on the unit square, or on the open cylinder of radius 1/2 and
/// height 2 around the z axis (flat: the distance is that of the unrolled cylinder, the shorter
/// way round), from the point nearest the centre (1/2, 1/2, 0), or (1/2, 0, 1) on the cylinder.
inline GeodesicCase FlatCase(Index n, bool cylinder, unsigned seed = 11)
{
  GeodesicCase c;
  c.Name = cylinder ? "random cylinder" : "random square";
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double radius = 0.5;
  c.P.resize(3, n);
  for (Index i = 0; i < n; ++i)
  {
    const double a = uniform(rng), b = uniform(rng);
    c.P.col(i) = cylinder ? Eigen::Vector3d(radius * std::cos(2.0 * M_PI * a),
                              radius * std::sin(2.0 * M_PI * a), 2.0 * b)
                          : Eigen::Vector3d(a, b, 0.0);
  }
  const Eigen::Vector3d centre = cylinder ? Eigen::Vector3d(radius, 0.0, 1.0)
                                          : Eigen::Vector3d(0.5, 0.5, 0.0);
  for (Index i = 0; i < n; ++i)
  {
    c.Source = (c.P.col(i) - centre).norm() < (c.P.col(c.Source) - centre).norm() ? i : c.Source;
  }
  const Eigen::Vector3d s = c.P.col(c.Source);
  c.Exact.resize(n);
  for (Index i = 0; i < n; ++i)
  {
    const Eigen::Vector3d q = c.P.col(i);
    const double turn =
      std::remainder(std::atan2(q.y(), q.x()) - std::atan2(s.y(), s.x()), 2.0 * M_PI);
    c.Exact[i] = cylinder ? std::hypot(radius * turn, q.z() - s.z()) : (q - s).norm();
  }
  return c;
}

/// The heat method at the filter's defaults (finite-volume operator on 20 neighbours, AVD
/// cells, t = factor h^2 with h the median spacing); `spacing` receives h.
inline Eigen::VectorXd HeatDistance(const GeodesicCase& c, double factor, double* spacing = nullptr)
{
  const FiniteVolumeSpectrum op = FiniteVolumeEigenpairs(c.P, 0);
  HeatGeodesics method;
  Eigen::VectorXd phi;
  if (!method.Prepare(c.P, op.Normal, op.Stiffness, op.Cell.Area, factor * op.Spacing * op.Spacing)
         .Ok ||
    !method.Distance({ c.Source }, phi).Ok)
  {
    phi = Eigen::VectorXd::Constant(c.P.cols(), std::nan(""));
  }
  if (spacing)
  {
    *spacing = op.Spacing;
  }
  return phi;
}

/// Issue 25's measure: the mean of |phi - d| / d over the points with d > 0.3 (away from the
/// source, where the relative error is not dominated by the smoothing at the source).
inline double FarRelativeError(const Eigen::VectorXd& phi, const Eigen::VectorXd& exact)
{
  double sum = 0.0;
  Index count = 0;
  for (Index i = 0; i < exact.size(); ++i)
  {
    if (exact[i] > 0.3)
    {
      sum += std::abs(phi[i] - exact[i]) / exact[i];
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : std::nan("");
}
}
}

#endif
