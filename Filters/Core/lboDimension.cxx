// SPDX-License-Identifier: BSD-3-Clause
#include "lboDimension.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace lbo
{
namespace
{
// The centroid and the covariance about it (divided by their count) of the rows row[j] of
// `points` whose `keep` is unset or holds offsets[j] <= *keep; count is how many were taken.
struct PlaneMoments
{
  Eigen::Vector3d Mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Covariance = Eigen::Matrix3d::Zero();
  Index Count = 0;
};

PlaneMoments Moments(const Points& points, const Index* row, Index k,
  const std::vector<double>* offsets = nullptr, double keep = 0.0)
{
  PlaneMoments m;
  const auto taken = [&](Index j) { return !offsets || (*offsets)[j] <= keep; };
  for (Index j = 0; j < k; ++j)
  {
    if (taken(j))
    {
      m.Mean += points.col(row[j]);
      ++m.Count;
    }
  }
  const double count = static_cast<double>(std::max<Index>(m.Count, 1));
  m.Mean /= count;
  for (Index j = 0; j < k; ++j)
  {
    if (taken(j))
    {
      const Eigen::Vector3d d = points.col(row[j]) - m.Mean;
      m.Covariance.noalias() += d * d.transpose();
    }
  }
  m.Covariance /= count;
  return m;
}

// The plane of a point's neighbours fitted again without those far off the first fit (farther
// than three robust standard deviations, 1.4826 times the median offset, of the neighbours'
// offsets): a few stray points among the neighbours then neither tilt the plane nor widen the
// spread that protects noisy surfaces. The point's offset from it and the variance across it.
Neighborhood TrimmedNeighborhood(const Points& points, const Index* row, Index k, Index self)
{
  const PlaneMoments all = Moments(points, row, k);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> first(all.Covariance);
  const Eigen::Vector3d normal = first.eigenvectors().col(0);
  std::vector<double> offsets(static_cast<std::size_t>(k));
  for (Index j = 0; j < k; ++j)
  {
    offsets[j] = std::abs(normal.dot(points.col(row[j]) - all.Mean));
  }
  const PlaneMoments kept = Moments(points, row, k, &offsets, 3.0 * 1.4826 * Median(offsets));
  Neighborhood out;
  if (kept.Count < MinimumBackgroundNeighbors)
  {
    out.Variances = first.eigenvalues().cwiseMax(0.0).reverse();
    out.Offset = std::abs(normal.dot(points.col(self) - all.Mean));
    return out;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> second(kept.Covariance);
  out.Variances = second.eigenvalues().cwiseMax(0.0).reverse();
  out.Offset = std::abs(second.eigenvectors().col(0).dot(points.col(self) - kept.Mean));
  return out;
}
}

std::vector<Neighborhood> Neighborhoods(
  const Points& points, const KnnGraph& graph, const ParallelFor& pfor)
{
  const Index n = graph.Size();
  std::vector<Neighborhood> out(static_cast<std::size_t>(n));
  pfor(n,
    [&](Index begin, Index end)
    {
      for (Index i = begin; i < end; ++i)
      {
        const PlaneMoments m = Moments(points, graph.Row(i), graph.K);
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m.Covariance);
        // Ascending from Eigen; stored descending.
        out[i].Variances = solver.eigenvalues().cwiseMax(0.0).reverse();
        out[i].Offset = std::abs(solver.eigenvectors().col(0).dot(points.col(i) - m.Mean));
      }
    });
  return out;
}

LocalShape ClassifyShape(const Eigen::Vector3d& variances)
{
  if (!(variances[1] >= CurveRatio * variances[0]))
  {
    return LocalShape::Curve;
  }
  if (!(variances[1] >= StripRatio * variances[0]))
  {
    return LocalShape::Strip;
  }
  return variances[2] > VolumeRatio * variances[1] ? LocalShape::Volume : LocalShape::Surface;
}

ShapeCount CountShapes(const std::vector<Neighborhood>& neighborhoods)
{
  ShapeCount count;
  for (std::size_t i = 0; i < neighborhoods.size(); ++i)
  {
    const LocalShape shape = ClassifyShape(neighborhoods[i].Variances);
    if (shape == LocalShape::Curve)
    {
      count.FirstCurve = count.Curve++ == 0 ? static_cast<Index>(i) : count.FirstCurve;
    }
    else if (shape == LocalShape::Strip)
    {
      count.FirstStrip = count.Strip++ == 0 ? static_cast<Index>(i) : count.FirstStrip;
    }
    else if (shape == LocalShape::Volume)
    {
      count.FirstVolume = count.Volume++ == 0 ? static_cast<Index>(i) : count.FirstVolume;
    }
  }
  return count;
}

std::vector<Index> BackgroundOutliers(const KnnGraph& graph,
  const std::vector<Neighborhood>& neighborhoods, const ParallelFor& pfor, double offPlaneFactor,
  const Points* trimmedOn)
{
  const Index n = graph.Size();
  std::vector<Index> outliers;
  if (graph.K < MinimumBackgroundNeighbors)
  {
    return outliers; // too few neighbours for a plane and a spread
  }
  std::vector<double> rk2(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    rk2[i] = graph.FarthestDist2(i);
  }
  const double median2 = Median(rk2);
  std::vector<unsigned char> flag(static_cast<std::size_t>(n), 0);
  pfor(n,
    [&](Index begin, Index end)
    {
      std::vector<double> around(static_cast<std::size_t>(graph.K));
      for (Index i = begin; i < end; ++i)
      {
        for (Index k = 0; k < graph.K; ++k)
        {
          around[k] = rk2[graph.Row(i)[k]];
        }
        const double local2 = Median(around);
        const Neighborhood plane = trimmedOn
          ? TrimmedNeighborhood(*trimmedOn, graph.Row(i), graph.K, i)
          : neighborhoods[i];
        const double offset = plane.Offset;
        // Farther than 0.6 times the neighbours' reach (points of a surface, even at a sharp
        // crease or a corner, lie within about 0.4 of it) and than 5 standard deviations of their
        // own noise.
        const double noise2 = 25.0 * plane.Variances[2];
        const bool offPlane =
          offset * offset > std::max(offPlaneFactor * offPlaneFactor * local2, noise2);
        // Twice as sparse as the median point (its reach) and not on a surface of its own: a
        // volume-like scatter, or off the plane of its neighbours by more than half its own
        // reach. (With sqrt 2 instead of 2 more of the background is caught, but a surface with
        // noise of about one spacing, volume-like everywhere, loses points.)
        const bool sparseScatter = rk2[i] > 4.0 * median2 &&
          (neighborhoods[i].Variances[2] > ScatterRatio * neighborhoods[i].Variances[1] ||
            4.0 * offset * offset > rk2[i]);
        flag[i] = offPlane || sparseScatter;
      }
    });
  for (Index i = 0; i < n; ++i)
  {
    if (flag[i])
    {
      outliers.push_back(i);
    }
  }
  return outliers;
}
}
