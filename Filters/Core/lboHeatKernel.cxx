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

SparseMatrix HeatKernelStiffness(const NeighborSearch& search, const std::vector<double>& area,
  double t, double support, const ParallelFor& pfor)
{
  const Points& points = search.GetPoints();
  const Index n = points.cols();
  const double cutoff2 = 4.0 * t * support;
  const double truncated = 1.0 - (1.0 + support) * std::exp(-support);
  const double c = 1.0 / (4.0 * M_PI * t * t * truncated);

  // Rows are built independently (each by one thread), then packed. Row i lists j != i with
  // |p_i - p_j|^2 <= cutoff2, computed from the coordinates in the same order for (i, j) and
  // (j, i), so the pattern and the values are exactly symmetric.
  std::vector<SparseRow> rows(static_cast<std::size_t>(n));
  pfor(n, [&](Index begin, Index end) {
    std::vector<Index> ids;
    std::vector<double> d2;
    SparseRow weights;
    for (Index i = begin; i < end; ++i)
    {
      const Eigen::Vector3d p = points.col(i);
      search.WithinRadius2(p, cutoff2 * (1.0 + 1e-12), ids, d2);
      weights.clear();
      for (const Index j : ids)
      {
        const double r2 = (points.col(j) - p).squaredNorm();
        if (j != i && r2 <= cutoff2)
        {
          // A_i A_j first: the product commutes exactly, so (i, j) and (j, i) get the same bits.
          weights.emplace_back(
            static_cast<int>(j), c * (area[i] * area[j]) * std::exp(-r2 / (4.0 * t)));
        }
      }
      std::sort(weights.begin(), weights.end());
      LaplacianRow(i, weights, rows[static_cast<std::size_t>(i)]);
    }
  });
  return PackSymmetricRows(rows);
}
}
