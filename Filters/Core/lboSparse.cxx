// SPDX-License-Identifier: BSD-3-Clause
#include "lboSparse.h"

#include <algorithm>

namespace lbo
{
SparseMatrix PackSymmetricRows(std::vector<SparseRow>& rows)
{
  const Index n = static_cast<Index>(rows.size());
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
    SparseRow().swap(rows[static_cast<std::size_t>(i)]);
  }
  outer[n] = static_cast<int>(k);
  return s;
}

void LaplacianRow(Index i, const SparseRow& weights, SparseRow& row)
{
  row.clear();
  row.reserve(weights.size() + 1);
  double diagonal = 0.0;
  bool placed = false;
  for (const auto& [j, w] : weights)
  {
    if (!placed && j > i)
    {
      row.emplace_back(static_cast<int>(i), 0.0);
      placed = true;
    }
    row.emplace_back(j, -w);
    diagonal += w;
  }
  if (!placed)
  {
    row.emplace_back(static_cast<int>(i), 0.0);
  }
  for (auto& entry : row)
  {
    if (entry.first == i)
    {
      entry.second = diagonal;
    }
  }
}

std::vector<Index> ConnectedComponents(const SparseMatrix& s, Index& count)
{
  const Index n = s.rows();
  std::vector<Index> component(n, -1);
  std::vector<Index> stack;
  count = 0;
  for (Index seed = 0; seed < n; ++seed)
  {
    if (component[seed] >= 0)
    {
      continue;
    }
    component[seed] = count;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const Index k = stack.back();
      stack.pop_back();
      for (SparseMatrix::InnerIterator it(s, k); it; ++it)
      {
        if (it.value() != 0.0 && component[it.row()] < 0)
        {
          component[it.row()] = count;
          stack.push_back(it.row());
        }
      }
    }
    ++count;
  }
  return component;
}
}
