// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboTestShapes.h
 * @brief Point samplers of surfaces with known geometry (and their exact quantities), for the
 * core tests, the report and the benchmark.
 */
#ifndef lboTestShapes_h
#define lboTestShapes_h

#include "lboApply.h"
#include "lboCommon.h"
#include "lboSparse.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace lbo
{
namespace shapes
{
/// n points of the Fibonacci spiral on the sphere of the given radius: near-uniform spacing.
inline Points FibonacciSphere(Index n, double radius = 1.0)
{
  Points p(3, n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (Index i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * static_cast<double>(i) + 1.0) / static_cast<double>(n);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * static_cast<double>(i);
    p.col(i) = radius * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
  }
  return p;
}

/// n i.i.d. uniform points on the unit sphere (seeded).
inline Points RandomSphere(Index n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  Points p(3, n);
  for (Index i = 0; i < n; ++i)
  {
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    p.col(i) = v.normalized();
  }
  return p;
}

/// An n x n grid of spacing 1 / (n - 1) covering the unit square [0, 1]^2 in the plane z = 0;
/// point (i, j) has index i * n + j and coordinates (i h, j h).
inline Points UnitSquareGrid(Index n)
{
  Points p(3, n * n);
  const double h = 1.0 / static_cast<double>(n - 1);
  for (Index i = 0; i < n; ++i)
  {
    for (Index j = 0; j < n; ++j)
    {
      p.col(i * n + j) = Eigen::Vector3d(h * static_cast<double>(i), h * static_cast<double>(j), 0.0);
    }
  }
  return p;
}

/// The grid of UnitSquareGrid(n) folded along the line x = 1/2: the half x > 1/2 is turned about
/// that line by `angle` (radians; 0 is flat), so the crease has dihedral angle pi - angle.
/// `normals`, if given, receives the exact normals of the two faces (+z side up).
inline Points FoldedSquare(Index n, double angle, Normals* normals = nullptr)
{
  Points p = UnitSquareGrid(n);
  if (normals)
  {
    normals->resize(3, p.cols());
  }
  for (Index i = 0; i < p.cols(); ++i)
  {
    const double x = p(0, i) - 0.5;
    if (x > 0.0)
    {
      p(0, i) = 0.5 + x * std::cos(angle);
      p(2, i) = x * std::sin(angle);
    }
    if (normals)
    {
      normals->col(i) = x > 0.0 ? Eigen::Vector3d(-std::sin(angle), 0.0, std::cos(angle)) : Eigen::Vector3d(0, 0, 1);
    }
  }
  return p;
}

/// The grid of UnitSquareGrid(n) with every point moved by up to `jitter` spacings at random
/// (uniform in each of x and y; points on an edge move only along it and the corners stay, so the
/// samples still cover exactly the unit square), then folded as FoldedSquare: the same surface
/// on an irregular sampling. Seeded.
inline Points JitteredFoldedSquare(Index n, double angle, double jitter, unsigned seed)
{
  Points p = UnitSquareGrid(n);
  const double h = 1.0 / static_cast<double>(n - 1);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * h, jitter * h);
  for (Index i = 0; i < p.cols(); ++i)
  {
    const double dx = u(rng), dy = u(rng);
    const bool xEdge = i / n == 0 || i / n == n - 1, yEdge = i % n == 0 || i % n == n - 1;
    p(0, i) += xEdge ? 0.0 : dx;
    p(1, i) += yEdge ? 0.0 : dy;
  }
  for (Index i = 0; i < p.cols(); ++i)
  {
    const double x = p(0, i) - 0.5;
    if (x > 0.0)
    {
      p(0, i) = 0.5 + x * std::cos(angle);
      p(2, i) = x * std::sin(angle);
    }
  }
  return p;
}

/// The intrinsic coordinate across the fold of FoldedSquare: x on the flat half, 1/2 plus the
/// distance from the crease on the turned half.
inline double UnfoldedCoordinate(const Eigen::Vector3d& p)
{
  return p.x() <= 0.5 && p.z() == 0.0 ? p.x() : 0.5 + std::hypot(p.x() - 0.5, p.z());
}

/// For a FoldedSquare and an operator (stiffness S, area elements): the RMS error of
/// Delta u^2 = 2 (u = UnfoldedCoordinate) over the points within `radius` of the crease and
/// 0.3 < y < 0.7 (away from the other edges), relative to 2.
inline double FoldCreaseError(
  const Points& p, const SparseMatrix& s, const std::vector<double>& area, double radius)
{
  Eigen::VectorXd f(p.cols()), u(p.cols());
  for (Index i = 0; i < p.cols(); ++i)
  {
    u[i] = UnfoldedCoordinate(p.col(i));
    f[i] = u[i] * u[i];
  }
  const Eigen::MatrixXd d = ApplyLaplacian(s, area, f);
  double sum = 0.0;
  int count = 0;
  for (Index i = 0; i < p.cols(); ++i)
  {
    if (std::abs(u[i] - 0.5) <= radius && p(1, i) > 0.3 && p(1, i) < 0.7)
    {
      sum += std::pow(d(i, 0) - 2.0, 2);
      ++count;
    }
  }
  return count > 0 ? std::sqrt(sum / count) / 2.0 : 0.0;
}

/// n near-uniform points on the open cone of base radius 1 and height 1 (apex at z = 1): a
/// Fibonacci spiral in the unrolled sector, area pi sqrt(2).
inline Points FibonacciCone(Index n)
{
  Points p(3, n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (Index i = 0; i < n; ++i)
  {
    const double r = std::sqrt((static_cast<double>(i) + 0.5) / static_cast<double>(n));
    const double phi = golden * static_cast<double>(i);
    p.col(i) = Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), 1.0 - r);
  }
  return p;
}

/// The cone of FibonacciCone (area pi sqrt(2)) with samples on its rim: about n points, of which
/// m = round(2 pi / h) (h = sqrt(pi / n), the spacing in the xy-plane) lie evenly on the rim
/// r = 1 and the others on a Fibonacci spiral of the same density in r <= 1 - h / 2.
inline Points RimCone(Index n)
{
  const double h = std::sqrt(M_PI / static_cast<double>(n));
  const Index m = static_cast<Index>(std::lround(2.0 * M_PI / h));
  const double inner = 1.0 - 0.5 * h;
  const Index k = static_cast<Index>(std::lround(inner * inner / (h * h) * M_PI));
  Points p(3, k + m);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (Index i = 0; i < k; ++i)
  {
    const double r = inner * std::sqrt((static_cast<double>(i) + 0.5) / static_cast<double>(k));
    const double phi = golden * static_cast<double>(i);
    p.col(i) = Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), 1.0 - r);
  }
  for (Index i = 0; i < m; ++i)
  {
    const double phi = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(m);
    p.col(k + i) = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
  }
  return p;
}

/// The flat annulus 0.3 <= r <= 1 in the plane z = 0 sampled on a polar grid with spacing
/// about 1 / (n - 1) in r, rings on both rims; the count of ring i is its circumference over
/// that spacing. `inner` receives, per point, 1 on the inner rim, 2 on the outer, 0 inside.
inline Points PolarAnnulus(Index n, std::vector<int>* rims = nullptr)
{
  const double r0 = 0.3, h = (1.0 - r0) / static_cast<double>(n - 1);
  std::vector<Eigen::Vector3d> pts;
  if (rims)
  {
    rims->clear();
  }
  for (Index i = 0; i < n; ++i)
  {
    const double r = r0 + h * static_cast<double>(i);
    const Index m = static_cast<Index>(std::lround(2.0 * M_PI * r / h));
    for (Index j = 0; j < m; ++j)
    {
      const double phi = 2.0 * M_PI * (static_cast<double>(j) + 0.5 * static_cast<double>(i % 2)) /
                         static_cast<double>(m);
      pts.emplace_back(r * std::cos(phi), r * std::sin(phi), 0.0);
      if (rims)
      {
        rims->push_back(i == 0 ? 1 : i == n - 1 ? 2 : 0);
      }
    }
  }
  Points p(3, static_cast<Index>(pts.size()));
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    p.col(static_cast<Index>(i)) = pts[i];
  }
  return p;
}

/// n points of a sunflower (Fibonacci) spiral filling the flat annulus inner <= r <= 1 (z = 0)
/// with uniform density: r^2 = inner^2 + (1 - inner^2) (i + 1/2) / n, angle i times the golden
/// angle. inner = 0 gives the disk. The first and the last points lie within (1 - inner^2) / (4 n)
/// of the rims, the others in between; no rim is sampled as a row.
inline Points SunflowerAnnulus(Index n, double inner)
{
  Points p(3, n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (Index i = 0; i < n; ++i)
  {
    const double r = std::sqrt(
      inner * inner + (1.0 - inner * inner) * (static_cast<double>(i) + 0.5) / static_cast<double>(n));
    const double phi = golden * static_cast<double>(i);
    p.col(i) = Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), 0.0);
  }
  return p;
}

/// The first seven non-zero Neumann eigenvalues of the annulus 1/2 <= r <= 1: k^2 for the roots
/// k of J_m'(k / 2) Y_m'(k) - J_m'(k) Y_m'(k / 2) = 0, m = 1, 1, 2, 2, 3, 3, 4 (each m > 0 twice,
/// cos and sin; the first radial mode, m = 0, is 40.87). Computed with scipy.special (jvp, yvp)
/// and brentq to 1e-6.
constexpr double HalfAnnulusNeumann[7] = { 1.835136, 1.835136, 7.188856, 7.188856, 15.663818,
  15.663818, 26.782982 };

/// Two parallel n x n grids of the unit square, at z = 0 and z = gap.
inline Points ParallelSquares(Index n, double gap)
{
  const Points one = UnitSquareGrid(n);
  Points p(3, 2 * one.cols());
  p.leftCols(one.cols()) = one;
  p.rightCols(one.cols()) = one;
  p.rightCols(one.cols()).row(2).setConstant(gap);
  return p;
}

/// n i.i.d. points on the unit sphere with density proportional to 1 + 9 (1 + z) / 2 (ten times
/// denser at the north pole than at the south pole), seeded.
inline Points NonUniformSphere(Index n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 10.0);
  Points p(3, n);
  for (Index i = 0; i < n;)
  {
    const Eigen::Vector3d v = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    if (u(rng) < 1.0 + 4.5 * (1.0 + v.z()))
    {
      p.col(i++) = v;
    }
  }
  return p;
}

/// The Fibonacci sphere with Gaussian noise of `fraction` spacings, independently in the normal
/// and in the two tangent directions (the paper's noisy sphere uses 5 %), seeded.
inline Points NoisySphere(Index n, double fraction, unsigned seed)
{
  Points p = FibonacciSphere(n);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, fraction * std::sqrt(4.0 * M_PI / static_cast<double>(n)));
  for (Index i = 0; i < n; ++i)
  {
    p.col(i) += Eigen::Vector3d(g(rng), g(rng), g(rng));
  }
  return p;
}

/// n i.i.d. uniform points on the unit sphere, each moved by isotropic Gaussian noise of standard
/// deviation `sigma` (absolute, in every direction), seeded.
inline Points NoisyRandomSphere(Index n, double sigma, unsigned seed)
{
  Points p = RandomSphere(n, seed);
  std::mt19937_64 rng(seed + 1000u);
  std::normal_distribution<double> g(0.0, sigma);
  for (Index i = 0; i < n; ++i)
  {
    p.col(i) += Eigen::Vector3d(g(rng), g(rng), g(rng));
  }
  return p;
}

/// `count` of the columns of p drawn at random without repetition (in their original order),
/// seeded: an irregular subsample of a scan's vertices.
inline Points RandomColumns(const Points& p, Index count, unsigned seed)
{
  std::vector<Index> order(static_cast<std::size_t>(p.cols()));
  for (Index i = 0; i < p.cols(); ++i)
  {
    order[i] = i;
  }
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  order.resize(static_cast<std::size_t>(std::min(count, p.cols())));
  std::sort(order.begin(), order.end());
  Points q(3, static_cast<Index>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    q.col(static_cast<Index>(k)) = p.col(order[k]);
  }
  return q;
}

/// A torus around the z axis (radii major and minor), i.i.d. uniform by area, seeded.
inline Points RandomTorus(Index n, double major, double minor, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), u(0.0, major + minor);
  Points p(3, n);
  for (Index i = 0; i < n;)
  {
    const double a = angle(rng), b = angle(rng);
    if (u(rng) < major + minor * std::cos(b))
    {
      const double ring = major + minor * std::cos(b);
      p.col(i++) = Eigen::Vector3d(ring * std::cos(a), ring * std::sin(a), minor * std::sin(b));
    }
  }
  return p;
}

/// n i.i.d. uniform points in the open unit disk (z = 0) or on the open upper unit hemisphere
/// (z > 0), followed by a rim of points evenly spaced on the unit circle z = 0 at the interior's
/// mean spacing sqrt(area / n) (area pi or 2 pi), so that the sampled boundary is where the
/// analytic problem puts it. `rim` (optional) gets the number of rim points (the last ones).
inline Points RandomCapWithRim(Index n, bool hemisphere, unsigned seed, Index* rim = nullptr)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g;
  const double area = hemisphere ? 2.0 * M_PI : M_PI;
  const Index m =
    static_cast<Index>(std::lround(2.0 * M_PI / std::sqrt(area / static_cast<double>(n))));
  Points p(3, n + m);
  for (Index i = 0; i < n; ++i)
  {
    if (hemisphere)
    {
      Eigen::Vector3d v(g(rng), g(rng), g(rng));
      v.z() = std::abs(v.z());
      p.col(i) = v.normalized();
    }
    else
    {
      const double r = std::sqrt(u(rng)), phi = 2.0 * M_PI * u(rng);
      p.col(i) = Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), 0.0);
    }
  }
  for (Index j = 0; j < m; ++j)
  {
    const double phi = 2.0 * M_PI * static_cast<double>(j) / static_cast<double>(m);
    p.col(n + j) = Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0);
  }
  if (rim)
  {
    *rim = m;
  }
  return p;
}

/// The graph Laplacian of a path of n nodes: eigenvalues 2 - 2 cos(pi k / n), k = 0..n-1.
inline SparseMatrix PathLaplacian(Index n)
{
  std::vector<Eigen::Triplet<double>> t;
  for (Index i = 0; i + 1 < n; ++i)
  {
    t.emplace_back(i, i + 1, -1.0);
    t.emplace_back(i + 1, i, -1.0);
    t.emplace_back(i, i, 1.0);
    t.emplace_back(i + 1, i + 1, 1.0);
  }
  SparseMatrix s(n, n);
  s.setFromTriplets(t.begin(), t.end());
  return s;
}

/// Mean and largest relative error of the unit sphere's eigenvalues 1..35 (l = 1..5, each with
/// multiplicity 2l + 1) against l (l + 1); fewer if `values` holds fewer than 36.
inline std::pair<double, double> SphereEigenvalueErrors(const Eigen::VectorXd& values)
{
  const Index last = std::min<Index>(36, values.size());
  double mean = 0.0, worst = 0.0;
  for (Index k = 1; k < last; ++k)
  {
    const int l = static_cast<int>(std::floor(std::sqrt(static_cast<double>(k))));
    const double e = std::abs(values[k] / (l * (l + 1.0)) - 1.0);
    mean += e / static_cast<double>(last - 1);
    worst = std::max(worst, e);
  }
  return { mean, worst };
}

/// Unit normals of points on a sphere centred at the origin.
inline Normals SphereNormals(const Points& p)
{
  return p.colwise().normalized();
}
}
}

#endif
