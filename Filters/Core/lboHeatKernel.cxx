// SPDX-License-Identifier: BSD-3-Clause
#include "lboHeatKernel.h"

#include <algorithm>
#include <cmath>

namespace lbo
{
double DefaultKernelWidth(const std::vector<double>& spacing, double factor)
{
  const double h = Median(spacing);
  return factor * h * h;
}

std::vector<double> KernelWidths(const KnnGraph& graph, const std::vector<double>& spacing,
  const HeatKernelOptions& options, const ParallelFor& pfor)
{
  const std::size_t n = spacing.size();
  const double fixed = options.KernelWidth > 0.0
    ? options.KernelWidth
    : DefaultKernelWidth(spacing, options.KernelWidthFactor);
  if (options.KernelWidth > 0.0 || !options.AdaptiveWidth || graph.K < 1 || n == 0)
  {
    return std::vector<double>(n, fixed);
  }
  // Mean over a point and its k neighbours, repeated until the smoothing reaches the kernel's
  // radius R = 2 sqrt(s_c t): one pass spreads by a step of variance r_k^2 / 2 (the second moment
  // of a disk of radius r_k), so P passes reach r_k sqrt(P / 2), and P = 2 (R / r_k)^2.
  std::vector<double> radius2(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    radius2[i] = graph.FarthestDist2(static_cast<Index>(i));
  }
  const double rk2 = Median(radius2);
  const double reach2 = 4.0 * options.KernelSupport * fixed;
  const int passes = rk2 > 0.0 ? static_cast<int>(std::ceil(std::min(2.0 * reach2 / rk2, 64.0))) : 1;
  std::vector<double> s = spacing, next(n);
  for (int pass = 0; pass < passes; ++pass)
  {
    pfor(static_cast<Index>(n), [&](Index begin, Index end) {
      for (Index i = begin; i < end; ++i)
      {
        double sum = s[static_cast<std::size_t>(i)];
        const Index* row = graph.Row(i);
        for (Index k = 0; k < graph.K; ++k)
        {
          sum += s[static_cast<std::size_t>(row[k])];
        }
        next[static_cast<std::size_t>(i)] = sum / static_cast<double>(graph.K + 1);
      }
    });
    s.swap(next);
  }
  std::vector<double> widths(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    widths[i] = options.KernelWidthFactor * s[i] * s[i];
  }
  return widths;
}

namespace
{
// The squared length of the path p_i -> q -> p_j through the midpoint projected on the tangent
// plane of the sample nearest to it. Computed from (lo, hi) = the pair in index order, so (i, j)
// and (j, i) get the same bits.
double CreasePath2(const NeighborSearch& search, const Normals& normals, Index lo, Index hi,
  std::vector<Index>& nearest, std::vector<double>& d2)
{
  const Points& points = search.GetPoints();
  const Eigen::Vector3d a = points.col(lo), b = points.col(hi);
  const Eigen::Vector3d m = 0.5 * (a + b);
  search.Nearest(m, 1, nearest, d2);
  Eigen::Vector3d q = m;
  if (!nearest.empty())
  {
    const Eigen::Vector3d n = normals.col(nearest[0]);
    if (n.allFinite())
    {
      q -= n.dot(m - points.col(nearest[0])) * n;
    }
  }
  const double length = (a - q).norm() + (q - b).norm();
  return length * length;
}
}

SparseMatrix HeatKernelStiffness(const NeighborSearch& search, const std::vector<double>& area,
  const std::vector<double>& widths, double support, bool normalize, const Normals* normals,
  const ParallelFor& pfor)
{
  const Points& points = search.GetPoints();
  const Index n = points.cols();
  const double truncated = 1.0 - (1.0 + support) * std::exp(-support);
  const double tmax = n > 0 ? *std::max_element(widths.begin(), widths.end()) : 0.0;

  // Rows are built independently (each by one thread), then packed. The pair width is the
  // harmonic mean t_ij = 2 t_i t_j / (t_i + t_j) <= 2 t_i tmax / (t_i + tmax), so row i finds all
  // its pairs within that radius. Every quantity of a pair is computed from the two points in a
  // commutative way, so the pattern and the values of (i, j) and (j, i) are exactly the same.
  std::vector<SparseRow> rows(static_cast<std::size_t>(n));
  std::vector<double> scale(static_cast<std::size_t>(n), 1.0);
  pfor(n, [&](Index begin, Index end) {
    std::vector<Index> ids, nearest;
    std::vector<double> d2, nearestD2;
    for (Index i = begin; i < end; ++i)
    {
      const Eigen::Vector3d p = points.col(i);
      const double ti = widths[static_cast<std::size_t>(i)];
      const double reach = 4.0 * support * (2.0 * ti * tmax / (ti + tmax));
      search.WithinRadius2(p, reach * (1.0 + 1e-12), ids, d2);
      SparseRow& weights = rows[static_cast<std::size_t>(i)];
      double moment = 0.0;
      for (const Index j : ids)
      {
        if (j == i)
        {
          continue;
        }
        const double tj = widths[static_cast<std::size_t>(j)];
        const double t = ti == tj ? ti : 2.0 * (ti * tj) / (ti + tj);
        const double cutoff2 = 4.0 * t * support;
        double r2 = (points.col(j) - p).squaredNorm();
        if (r2 > cutoff2)
        {
          continue;
        }
        if (normals)
        {
          r2 = CreasePath2(search, *normals, std::min(i, j), std::max(i, j), nearest, nearestD2);
          if (r2 > cutoff2)
          {
            continue;
          }
        }
        const double k = std::exp(-r2 / (4.0 * t)) / (4.0 * M_PI * t * t);
        moment += area[j] * k * r2;
        // A_i A_j first: the product commutes exactly, so (i, j) and (j, i) get the same bits.
        weights.emplace_back(static_cast<int>(j), (area[i] * area[j]) * k);
      }
      std::sort(weights.begin(), weights.end());
      if (normalize && moment > 0.0)
      {
        scale[static_cast<std::size_t>(i)] = std::min(
          std::max(4.0 / moment, 1.0 / (MaxKernelNormalization * truncated)),
          MaxKernelNormalization / truncated);
      }
      else
      {
        scale[static_cast<std::size_t>(i)] = 1.0 / truncated;
      }
    }
  });
  pfor(n, [&](Index begin, Index end) {
    SparseRow weights;
    for (Index i = begin; i < end; ++i)
    {
      SparseRow& row = rows[static_cast<std::size_t>(i)];
      const double si = scale[static_cast<std::size_t>(i)];
      for (auto& [j, w] : row)
      {
        w *= 0.5 * (si + scale[static_cast<std::size_t>(j)]);
      }
      weights.swap(row);
      LaplacianRow(i, weights, row);
    }
  });
  return PackSymmetricRows(rows);
}
}
