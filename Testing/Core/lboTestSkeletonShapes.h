// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboTestSkeletonShapes.h
 * @brief Surfaces with known curve skeletons (capsules and a Y of three capsules) and the
 * distance to their medial curves, for the skeleton tests and the report.
 */
#ifndef lboTestSkeletonShapes_h
#define lboTestSkeletonShapes_h

#include "lboCommon.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace lbo
{
namespace shapes
{
/// A segment of the medial curve.
struct Segment
{
  Eigen::Vector3d A, B;
  double Distance(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = this->B - this->A;
    const double t = std::clamp((p - this->A).dot(d) / d.squaredNorm(), 0.0, 1.0);
    return (p - (this->A + t * d)).norm();
  }
};

/// The distance of p to the nearest segment.
inline double CurveDistance(const std::vector<Segment>& curve, const Eigen::Vector3d& p)
{
  double d = std::numeric_limits<double>::infinity();
  for (const Segment& s : curve)
  {
    d = std::min(d, s.Distance(p));
  }
  return d;
}

/// A point uniform by area on the capsule of radius r around the segment s (a cylinder and two
/// hemispherical caps).
inline Eigen::Vector3d CapsulePoint(const Segment& s, double r, std::mt19937_64& rng)
{
  const Eigen::Vector3d axis = (s.B - s.A).normalized();
  const double length = (s.B - s.A).norm();
  Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double cylinder = 2.0 * M_PI * r * length, sphere = 4.0 * M_PI * r * r;
  if (unit(rng) * (cylinder + sphere) < cylinder)
  {
    const double a = 2.0 * M_PI * unit(rng), h = length * unit(rng);
    return s.A + h * axis + r * (std::cos(a) * u + std::sin(a) * v);
  }
  // Uniform on the sphere (Archimedes: z uniform), each half on its cap.
  const double z = 2.0 * unit(rng) - 1.0, a = 2.0 * M_PI * unit(rng);
  const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
  const Eigen::Vector3d offset = r * (z * axis + rho * (std::cos(a) * u + std::sin(a) * v));
  return (z < 0.0 ? s.A : s.B) + offset;
}

/// n points i.i.d. uniform by area on the union of the capsules of radius r around the
/// segments (points inside another capsule dropped), seeded.
inline Points CapsuleUnion(const std::vector<Segment>& segments, double r, Index n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, segments.size() - 1);
  Points p(3, n);
  for (Index i = 0; i < n;)
  {
    const std::size_t k = pick(rng); // equal lengths: equal areas
    const Eigen::Vector3d q = CapsulePoint(segments[k], r, rng);
    bool inside = false;
    for (std::size_t j = 0; j < segments.size(); ++j)
    {
      inside = inside || (j != k && segments[j].Distance(q) < r);
    }
    if (!inside)
    {
      p.col(i++) = q;
    }
  }
  return p;
}

/// The axis of a capsule along z, from -length / 2 to length / 2.
inline std::vector<Segment> CapsuleAxis(double length)
{
  return { { Eigen::Vector3d(0, 0, -length / 2), Eigen::Vector3d(0, 0, length / 2) } };
}

/// Three segments of the given length from the origin, 120 degrees apart in the xy plane.
inline std::vector<Segment> YAxes(double length)
{
  std::vector<Segment> y;
  for (int k = 0; k < 3; ++k)
  {
    const double a = 2.0 * M_PI * k / 3.0;
    y.push_back({ Eigen::Vector3d::Zero(), length * Eigen::Vector3d(std::cos(a), std::sin(a), 0) });
  }
  return y;
}

/// The distance of p to the core circle of the torus around z of major radius R.
inline double TorusCoreDistance(const Eigen::Vector3d& p, double major)
{
  return std::hypot(std::hypot(p.x(), p.y()) - major, p.z());
}
}
}

#endif
