// SPDX-License-Identifier: BSD-3-Clause
#include "lboPlacement.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>

namespace lbo
{
void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& w)
{
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(axis).normalized();
  w = n.cross(u);
}

namespace
{
using Row6 = Eigen::Matrix<double, 6, 1>;

Row6 Monomials(double x, double y)
{
  Row6 a;
  a << 1.0, x, y, x * x, x * y, y * y;
  return a;
}

// The quadric fit over p and the first `count` of its same-sheet neighbours, in p's tangent frame
// and in units of the spacing h: the residual variance RSS / (n - 6) (0 with fewer than 9 points,
// which leave too few degrees of freedom), and optionally S^-1, the inverse of the tangential
// second moments of the points about their centroid (in units 1 / h^2).
double QuadricVariance(const std::array<Eigen::Vector3d, NoiseFitNeighbors + 1>& local, int count,
  Eigen::Matrix2d* slopeInverse)
{
  if (count < 9)
  {
    if (slopeInverse)
    {
      slopeInverse->setZero();
    }
    return 0.0;
  }
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Row6 atz = Row6::Zero();
  for (int k = 0; k < count; ++k)
  {
    const Row6 a = Monomials(local[k].x(), local[k].y());
    ata.noalias() += a * a.transpose();
    atz += local[k].z() * a;
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(ata);
  const Row6 c = ldlt.solve(atz);
  double rss = 0.0;
  for (int k = 0; k < count; ++k)
  {
    const double r = local[k].z() - Monomials(local[k].x(), local[k].y()).dot(c);
    rss += r * r;
  }
  if (slopeInverse)
  {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int k = 0; k < count; ++k)
    {
      mean += local[k].head<2>();
    }
    mean /= static_cast<double>(count);
    Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
    for (int k = 0; k < count; ++k)
    {
      const Eigen::Vector2d d = local[k].head<2>() - mean;
      s += d * d.transpose();
    }
    const double det = s.determinant();
    *slopeInverse = det > 1e-12 * s.squaredNorm() ? Eigen::Matrix2d(s.inverse()) : Eigen::Matrix2d::Zero();
  }
  return ldlt.info() == Eigen::Success ? std::max(0.0, rss / static_cast<double>(count - 6)) : 0.0;
}

// 0 below `low`, 1 above `high`, a smooth step between.
double Step(double x, double low, double high)
{
  const double t = std::min(1.0, std::max(0.0, (x - low) / (high - low)));
  return t * t * (3.0 - 2.0 * t);
}
}

PlacementNoise AnalyzeNoise(const Points& points, const KnnGraph& graph, const Normals& normals,
  const std::vector<double>& tolerance, const std::vector<double>& spacing, const ParallelFor& pfor)
{
  const Index n = points.cols();
  PlacementNoise noise;
  noise.Variance.assign(static_cast<std::size_t>(n), 0.0);
  noise.Ratio.assign(static_cast<std::size_t>(n), 0.0);
  noise.Resolution.assign(static_cast<std::size_t>(n), 0.0);
  noise.SlopeInverse.assign(static_cast<std::size_t>(n), Eigen::Matrix2d::Zero());
  std::vector<double> small(static_cast<std::size_t>(n), 0.0);
  const Index k = std::min<Index>(graph.K, NoiseFitNeighbors);
  pfor(n, [&](Index begin, Index end) {
    std::array<Eigen::Vector3d, NoiseFitNeighbors + 1> local;
    Eigen::Vector3d u, w;
    for (Index i = begin; i < end; ++i)
    {
      const Eigen::Vector3d p = points.col(i);
      const Eigen::Vector3d np = normals.col(i);
      const double h = spacing[i];
      if (!(h > 0.0))
      {
        continue;
      }
      TangentBasis(np, u, w);
      // p first, then its same-sheet neighbours by distance; `inSmall` of them among the nearest
      // NoiseSmallNeighbors.
      int count = 0, inSmall = 0;
      local[count++] = Eigen::Vector3d::Zero();
      inSmall = 1;
      const Index* row = graph.Row(i);
      for (Index e = 0; e < k; ++e)
      {
        const Eigen::Vector3d v = points.col(row[e]) - p;
        if (!OnSameSheet(v, np, normals.col(row[e]), tolerance[i]))
        {
          continue;
        }
        local[count++] = Eigen::Vector3d(v.dot(u), v.dot(w), v.dot(np)) / h;
        if (e < NoiseSmallNeighbors)
        {
          inSmall = count;
        }
      }
      Eigen::Matrix2d slope;
      noise.Variance[i] = QuadricVariance(local, count, &slope) * h * h;
      noise.SlopeInverse[i] = slope / (h * h);
      small[i] = QuadricVariance(local, inSmall, nullptr) * h * h;
    }
  });
  // Pooled over p and its graph neighbours: one fit has 3 to 15 degrees of freedom.
  pfor(n, [&](Index begin, Index end) {
    for (Index i = begin; i < end; ++i)
    {
      double a = small[i], b = noise.Variance[i];
      const Index* row = graph.Row(i);
      for (Index e = 0; e < graph.K; ++e)
      {
        a += small[row[e]];
        b += noise.Variance[row[e]];
      }
      noise.Ratio[i] = b > 0.0 ? a / b : 0.0;
      noise.Resolution[i] =
        spacing[i] > 0.0 ? std::sqrt(b / static_cast<double>(graph.K + 1)) / spacing[i] : 0.0;
    }
  });
  return noise;
}

double AdaptiveDistance(const PlacementNoise& noise, Index p, Index q, const Eigen::Vector3d& v,
  const Eigen::Vector3d& np, const Eigen::Vector3d& nq, const Eigen::Vector2d& tangential)
{
  const double dp2 = tangential.squaredNorm();
  const double z = v.dot(np);
  // Geometry when both ends' residuals grow with the neighbourhood (low ratios), ...
  double w = 1.0 - std::max(Step(noise.Ratio[p], NoiseRatioLow, NoiseRatioHigh),
                      Step(noise.Ratio[q], NoiseRatioLow, NoiseRatioHigh));
  // ... when either end's neighbourhood does not resolve the surface, ...
  w = std::max(w, Step(noise.Resolution[p], NoiseResolutionLow, NoiseResolutionHigh));
  w = std::max(w, Step(noise.Resolution[q], NoiseResolutionLow, NoiseResolutionHigh));
  // ... or when the normals turn by more than the noise can turn them (signs ignored).
  const double tilt2 = noise.Variance[p] * noise.SlopeInverse[p].trace() +
    noise.Variance[q] * noise.SlopeInverse[q].trace();
  const double turn = std::min((nq - np).norm(), (nq + np).norm());
  w = std::max(w, tilt2 > 0.0 ? Step(turn / std::sqrt(tilt2), NormalTurnLow, NormalTurnHigh) : 1.0);
  const double leverage = tangential.dot(noise.SlopeInverse[p] * tangential);
  const double d2 = dp2 + w * z * z - (1.0 - w) * noise.Variance[p] * leverage;
  // The leverage correction is small (sigma^2 L << d_p^2); the floor only guards degenerate fits.
  return std::sqrt(std::max(d2, 0.25 * dp2));
}
}
