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
  std::vector<std::vector<std::pair<int, double>>> rows(static_cast<std::size_t>(n));
  pfor(n, [&](Index begin, Index end) {
    std::vector<Index> ids;
    std::vector<double> d2;
    for (Index i = begin; i < end; ++i)
    {
      const Eigen::Vector3d p = points.col(i);
      search.WithinRadius2(p, cutoff2 * (1.0 + 1e-12), ids, d2);
      auto& row = rows[static_cast<std::size_t>(i)];
      row.clear();
      row.reserve(ids.size());
      double diagonal = 0.0;
      for (const Index j : ids)
      {
        if (j == i)
        {
          continue;
        }
        const double r2 = (points.col(j) - p).squaredNorm();
        if (r2 > cutoff2)
        {
          continue;
        }
        const double wij = c * area[i] * area[j] * std::exp(-r2 / (4.0 * t));
        row.emplace_back(static_cast<int>(j), -wij);
        diagonal += wij;
      }
      row.emplace_back(static_cast<int>(i), diagonal);
      std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    }
  });

  // S is symmetric, so row i is also column i of the column-major matrix.
  SparseMatrix s(n, n);
  std::size_t nnz = 0;
  for (const auto& row : rows)
  {
    nnz += row.size();
  }
  s.resizeNonZeros(static_cast<Index>(nnz));
  int* outer = s.outerIndexPtr();
  int* inner = s.innerIndexPtr();
  double* values = s.valuePtr();
  std::size_t k = 0;
  for (Index i = 0; i < n; ++i)
  {
    outer[i] = static_cast<int>(k);
    for (const auto& entry : rows[static_cast<std::size_t>(i)])
    {
      inner[k] = entry.first;
      values[k] = entry.second;
      ++k;
    }
    std::vector<std::pair<int, double>>().swap(rows[static_cast<std::size_t>(i)]);
  }
  outer[n] = static_cast<int>(k);
  return s;
}
}
