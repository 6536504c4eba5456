// SPDX-License-Identifier: BSD-3-Clause
#include "lboBoundary.h"

namespace lbo
{
std::vector<Index> FreeRows(const std::vector<unsigned char>& fixed)
{
  std::vector<Index> rows;
  for (std::size_t i = 0; i < fixed.size(); ++i)
  {
    if (!fixed[i])
    {
      rows.push_back(static_cast<Index>(i));
    }
  }
  return rows;
}

SparseMatrix RestrictSymmetric(const SparseMatrix& s, const std::vector<Index>& rows)
{
  // The new index of every kept row (-1: removed); the kept entries stay sorted in each column.
  std::vector<int> renumber(static_cast<std::size_t>(s.rows()), -1);
  for (std::size_t k = 0; k < rows.size(); ++k)
  {
    renumber[static_cast<std::size_t>(rows[k])] = static_cast<int>(k);
  }
  const Index m = static_cast<Index>(rows.size());
  std::vector<SparseRow> kept(static_cast<std::size_t>(m));
  for (Index k = 0; k < m; ++k)
  {
    SparseRow& row = kept[static_cast<std::size_t>(k)];
    for (SparseMatrix::InnerIterator it(s, rows[static_cast<std::size_t>(k)]); it; ++it)
    {
      const int to = renumber[static_cast<std::size_t>(it.row())];
      if (to >= 0)
      {
        row.emplace_back(to, it.value());
      }
    }
  }
  return PackSymmetricRows(kept);
}

Index ComponentsWithoutBoundary(const SparseMatrix& s, const std::vector<unsigned char>& fixed)
{
  Index count = 0;
  const std::vector<Index> component = ConnectedComponents(s, count);
  std::vector<char> touched(static_cast<std::size_t>(count), 0);
  for (std::size_t i = 0; i < component.size() && i < fixed.size(); ++i)
  {
    if (fixed[i])
    {
      touched[static_cast<std::size_t>(component[i])] = 1;
    }
  }
  Index closed = 0;
  for (char t : touched)
  {
    closed += t ? 0 : 1;
  }
  return closed;
}
}
