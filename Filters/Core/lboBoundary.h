// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboBoundary.h
 * @brief The boundary conditions of the eigenproblem S h = lambda A h on an open surface.
 *
 * Neumann (the operators as assembled: no flux across a cell's bound, S 1 = 0) keeps every row;
 * its constant mode is the zero eigenvalue of each connected component. Dirichlet (h = 0 on the
 * boundary points) removes the boundary points' rows and columns of S and A, solves the reduced
 * pencil, and gives the boundary points 0 in every eigenvector: the finite-volume and the
 * heat-kernel operators alike, since both are graph Laplacians whose rows are points. A component
 * with boundary points then has rows whose sums are no longer 0 (the removed couplings) and no
 * zero eigenvalue; a component without any keeps its constant mode and its zero.
 */
#ifndef lboBoundary_h
#define lboBoundary_h

#include "lboSparse.h"

#include <vector>

namespace lbo
{
enum class BoundaryCondition
{
  Neumann,  ///< every row kept (the operators' own condition)
  Dirichlet ///< the rows flagged as boundary removed: their value is 0
};

/// The rows not flagged in `fixed` (ascending).
std::vector<Index> FreeRows(const std::vector<unsigned char>& fixed);

/// S restricted to the rows and columns `rows` (ascending, as FreeRows gives them).
SparseMatrix RestrictSymmetric(const SparseMatrix& s, const std::vector<Index>& rows);

/// The number of connected components of S's graph with no row flagged in `fixed` (under
/// Dirichlet they keep a zero eigenvalue each).
Index ComponentsWithoutBoundary(const SparseMatrix& s, const std::vector<unsigned char>& fixed);
}

#endif
