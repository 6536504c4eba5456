// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboSparse.h
 * @brief The sparse matrix type of the operators, and its assembly from rows built in parallel.
 */
#ifndef lboSparse_h
#define lboSparse_h

#include "lboCommon.h"

#include <Eigen/SparseCore>

#include <utility>
#include <vector>

namespace lbo
{
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
/// One row of a matrix under construction: (column, value), sorted by column.
using SparseRow = std::vector<std::pair<int, double>>;

/// Packs the rows of a symmetric matrix (row i is also column i) into compressed storage,
/// releasing each row as it goes.
SparseMatrix PackSymmetricRows(std::vector<SparseRow>& rows);

/// Builds the row of a graph Laplacian S = D - W from the off-diagonal weights w_ij > 0 of row
/// i, given sorted by column: S_ij = -w_ij, S_ii = sum_j w_ij.
void LaplacianRow(Index i, const SparseRow& weights, SparseRow& row);

/// The connected components of the graph of a symmetric matrix (i ~ j when S_ij != 0): the
/// component of every row, numbered 0 .. count - 1 by their first row; `count` gets their number.
std::vector<Index> ConnectedComponents(const SparseMatrix& s, Index& count);
}

#endif
