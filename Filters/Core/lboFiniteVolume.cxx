// SPDX-License-Identifier: BSD-3-Clause
#include "lboFiniteVolume.h"

#include <algorithm>

namespace lbo
{
SparseMatrix FiniteVolumeStiffness(const Cells& cells, const ParallelFor& pfor)
{
  const Index n = static_cast<Index>(cells.Area.size());
  // The transpose of the coupling graph (which cells see point i), by counting sort, so that
  // every row gathers both directions of each pair without shared writes.
  std::vector<Index> inOffsets(static_cast<std::size_t>(n) + 1, 0);
  for (const Index j : cells.Neighbor)
  {
    ++inOffsets[j + 1];
  }
  for (Index i = 0; i < n; ++i)
  {
    inOffsets[i + 1] += inOffsets[i];
  }
  std::vector<Index> inFrom(cells.Neighbor.size());
  std::vector<double> inCoupling(cells.Neighbor.size());
  {
    std::vector<Index> fill(inOffsets.begin(), inOffsets.end() - 1);
    for (Index i = 0; i < n; ++i)
    {
      for (Index e = cells.Offsets[i]; e < cells.Offsets[i + 1]; ++e)
      {
        const Index at = fill[cells.Neighbor[e]]++;
        inFrom[at] = i;
        inCoupling[at] = cells.Coupling[e];
      }
    }
  }

  std::vector<SparseRow> rows(static_cast<std::size_t>(n));
  pfor(n, [&](Index begin, Index end) {
    SparseRow weights;
    for (Index i = begin; i < end; ++i)
    {
      weights.clear();
      for (Index e = cells.Offsets[i]; e < cells.Offsets[i + 1]; ++e)
      {
        weights.emplace_back(static_cast<int>(cells.Neighbor[e]), 0.5 * cells.Coupling[e]);
      }
      for (Index e = inOffsets[i]; e < inOffsets[i + 1]; ++e)
      {
        weights.emplace_back(static_cast<int>(inFrom[e]), 0.5 * inCoupling[e]);
      }
      // Merge the two halves of each pair; (i, j) and (j, i) add the same two numbers.
      std::sort(weights.begin(), weights.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      std::size_t out = 0;
      for (std::size_t k = 0; k < weights.size(); ++k)
      {
        if (out > 0 && weights[out - 1].first == weights[k].first)
        {
          weights[out - 1].second += weights[k].second;
        }
        else
        {
          weights[out++] = weights[k];
        }
      }
      weights.resize(out);
      LaplacianRow(i, weights, rows[static_cast<std::size_t>(i)]);
    }
  });
  return PackSymmetricRows(rows);
}
}
