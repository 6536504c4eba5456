// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboFiniteVolume.h
 * @brief The finite-volume (Voronoi-dual) Laplace-Beltrami operator on the local cells.
 *
 * On the cell of p (lboCells.h), the edge on the bisector of the placed neighbour q_j has length
 * l_pj and the placed neighbour lies at distance d_pj; integrating Delta f over the cell and
 * approximating the normal derivative across each edge by (f_j - f_p) / d_pj gives
 * (Delta f)(p) = (1 / A_p) sum_j (l_pj / d_pj) (f_j - f_p), the classical cotangent-like
 * scheme on the Voronoi dual. The cells of p and q live in different tangent planes, so the
 * couplings are symmetrised by their mean, w_pj = 1/2 (l_pj / d_pj + l_jp / d_jp) (unlike the
 * minimum or the geometric mean, the mean never disconnects two points one of whose cells sees the
 * other). S is the graph Laplacian of w and A = diag(AreaElement): S h = lambda A h. Every weight
 * is positive, so S is a symmetric M-matrix with S 1 = 0. Edges on the bounding disk carry no
 * flux, which is the natural (Neumann) boundary condition on surfaces with boundary.
 *
 * About 7 entries per row (a hexagonal cell and its centre), against about 110 for the heat
 * kernel, so factorizations and eigensolves are an order of magnitude cheaper.
 */
#ifndef lboFiniteVolume_h
#define lboFiniteVolume_h

#include "lboCells.h"
#include "lboSparse.h"

namespace lbo
{
/// The symmetric stiffness matrix of the finite-volume operator; `cells` must hold couplings.
SparseMatrix FiniteVolumeStiffness(const Cells& cells, const ParallelFor& pfor = SerialFor);
}

#endif
