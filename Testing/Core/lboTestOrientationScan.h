// SPDX-License-Identifier: BSD-3-Clause
// A one-sided scan of a bumpy height field from a low sensor, with the true normals: shared by
// the core orientation tests and the Normals filter's test.
#ifndef lboTestOrientationScan_h
#define lboTestOrientationScan_h

#include "lboCommon.h"

#include <cmath>
#include <random>
#include <vector>

namespace lbo
{
namespace shapes
{
/// z = f(x, y) on the unit square: bumps of height 0.06 and wavelengths about 0.3 to 0.5.
inline double Bumps(double x, double y)
{
  return 0.06 * std::sin(2.0 * M_PI * 2.0 * x) * std::cos(2.0 * M_PI * 1.5 * y) +
    0.04 * std::sin(2.0 * M_PI * (1.2 * x + 2.7 * y));
}

inline Eigen::Vector3d BumpsNormal(double x, double y)
{
  const double fx = 0.06 * 4.0 * M_PI * std::cos(4.0 * M_PI * x) * std::cos(3.0 * M_PI * y) +
    0.04 * 2.4 * M_PI * std::cos(2.0 * M_PI * (1.2 * x + 2.7 * y));
  const double fy = -0.06 * 3.0 * M_PI * std::sin(4.0 * M_PI * x) * std::sin(3.0 * M_PI * y) +
    0.04 * 5.4 * M_PI * std::cos(2.0 * M_PI * (1.2 * x + 2.7 * y));
  return Eigen::Vector3d(-fx, -fy, 1.0).normalized();
}

struct Scan
{
  Points P;
  Normals True;        ///< the surface's normals, towards the sensors (up)
  Points Sensors;      ///< the sensor that saw each point
  double Grazing = 0.0; ///< the fraction of points seen within 10 degrees of their tangent plane
};

/// Whether the segment from p to the sensor stays above the surface (p itself excluded).
inline bool Visible(const Eigen::Vector3d& p, const Eigen::Vector3d& sensor)
{
  for (int k = 1; k <= 400; ++k)
  {
    const Eigen::Vector3d r = p + (k / 400.0) * (sensor - p);
    if (r.x() < 0.0 || r.x() > 1.0 || r.y() < 0.0 || r.y() > 1.0)
    {
      return true; // off the surface's extent
    }
    if (r.z() < Bumps(r.x(), r.y()))
    {
      return false;
    }
  }
  return true;
}

/// i.i.d. samples of the unit square's height field that one of the sensors sees (facing it and
/// not hidden by a bump), each with the first sensor that sees it; `tries` samples are drawn.
/// Each sample is then moved along its ray by Gaussian range noise of deviation `noise`.
inline Scan BumpyScan(
  Index tries, const std::vector<Eigen::Vector3d>& sensors, double noise, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<Eigen::Vector3d> p, t, s;
  Index grazing = 0;
  for (Index i = 0; i < tries; ++i)
  {
    const double x = uniform(rng), y = uniform(rng);
    const Eigen::Vector3d q(x, y, Bumps(x, y)), n = BumpsNormal(x, y);
    for (const Eigen::Vector3d& sensor : sensors)
    {
      const double cosine = n.dot((sensor - q).normalized());
      if (cosine > 0.0 && Visible(q, sensor))
      {
        p.push_back(q + gauss(rng) * (sensor - q).normalized());
        t.push_back(n);
        s.push_back(sensor);
        grazing += cosine < std::sin(10.0 * M_PI / 180.0) ? 1 : 0;
        break;
      }
    }
  }
  Scan scan;
  const Index m = static_cast<Index>(p.size());
  scan.P.resize(3, m);
  scan.True.resize(3, m);
  scan.Sensors.resize(3, m);
  for (Index i = 0; i < m; ++i)
  {
    scan.P.col(i) = p[i];
    scan.True.col(i) = t[i];
    scan.Sensors.col(i) = s[i];
  }
  scan.Grazing = m > 0 ? static_cast<double>(grazing) / static_cast<double>(m) : 0.0;
  return scan;
}

/// The fraction of normals pointing against the true ones.
inline double FlippedFraction(const Normals& normals, const Normals& truth)
{
  Index flipped = 0;
  for (Index i = 0; i < normals.cols(); ++i)
  {
    flipped += normals.col(i).dot(truth.col(i)) < 0.0 ? 1 : 0;
  }
  return normals.cols() > 0 ? static_cast<double>(flipped) / static_cast<double>(normals.cols()) : 1.0;
}
}
}

#endif
