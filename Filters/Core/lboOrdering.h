// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboOrdering.h
 * @brief A fill-reducing ordering of a sparse symmetric matrix from the coordinates of its rows'
 * points: nested dissection by recursive coordinate bisection.
 *
 * The rows of the operators are points on a surface and the couplings join near points, so a
 * plane cuts the matrix's graph along a short band. The set of points is split at the median of
 * its coordinate of largest extent (ties broken by the row number, so the split is unique). The
 * separator is a minimum vertex cover of the graph edges across the cut (Koenig's theorem, from
 * a maximum matching between the two sides' endpoints): never larger than either side's
 * endpoints. Both halves, without the separator, are split again, down to leaves of at most
 * LeafSize rows. Rows are numbered leaf by leaf, left half before right half, and each separator
 * after both its halves (nested dissection), so eliminating one half never fills the other. A
 * separator of half its set or more (points that a plane does not separate, e.g. coincident
 * ones) ends the recursion there: the set becomes a leaf.
 *
 * Within a part (a leaf or a separator) rows keep their order; the analysis (lboCholmod.h) then
 * orders them by constrained minimum degree (CHOLMOD's CAMD with the parts as constraints, so
 * the parts keep their order). Leaves of a few hundred rows ordered so filled less than smaller
 * leaves kept in order, most on clouds whose numbering is random, for a little more analysis.
 *
 * Cost: O(N log N) for the splits; at each level only the edges of the points near the cut
 * (within their longest edge of the plane) are read. The result depends only on the inputs (no
 * threads, no randomness).
 */
#ifndef lboOrdering_h
#define lboOrdering_h

#include "lboSparse.h"

#include <vector>

namespace lbo
{
/// Which fill-reducing ordering a sparse Cholesky factorization uses.
enum class OrderingType
{
  /// Coordinates from CoordinateOrderingFrom rows, when the points are given, else Cholmod. The
  /// default: at large sizes the dissection fills less than AMD and is analysed many times faster
  /// than METIS; below, AMD fills as little or less.
  Automatic,
  /// The nested dissection of this file whenever the rows' points are given, else Cholmod.
  Coordinates,
  /// CHOLMOD's own choice (AMD, then METIS when AMD's fill is high), for comparison.
  Cholmod
};

/// What the factorization of a sparse symmetric matrix reports.
struct FactorizationStatistics
{
  /// The ordering used: Coordinates or Cholmod (OrderingType says when each is used).
  OrderingType Ordering = OrderingType::Cholmod;
  double AnalysisSeconds = 0.0;      ///< the fill-reducing ordering and the symbolic analysis
  double FactorizationSeconds = 0.0; ///< the numeric factorization
  /// The nonzeros of the Cholesky factor L (CHOLMOD's count, without the zeros that supernodes
  /// store); 0 without CHOLMOD.
  double FactorEntries = 0.0;
  /// The floating-point operations of the factorization (CHOLMOD's count for a simplicial LL^T;
  /// a measure of its cost that does not depend on the machine's load); 0 without CHOLMOD.
  double FactorFlops = 0.0;
};

/// The rows from which OrderingType::Automatic orders by the points: below, CHOLMOD's own
/// ordering (AMD at such sizes) fills as little on clouds numbered at random.
constexpr Index CoordinateOrderingFrom = 100000;

struct Dissection
{
  /// Permutation[k] = the row eliminated k-th (CHOLMOD's UserPerm, Eigen's indices()).
  std::vector<int> Permutation;
  /// Part[i] = the part (leaf or separator) of row i; parts are numbered in elimination order.
  std::vector<int> Part;
  Index Parts = 0;
  /// Per part: 1 for a separator, 0 for a leaf.
  std::vector<char> IsSeparator;
  Index Separators = 0;  ///< rows in separators
  Index LargestLeaf = 0; ///< rows in the largest leaf
};

/// Rows per leaf of the dissection by default (see the file comment).
constexpr Index DefaultLeafSize = 256;

/// The nested dissection of the file comment for the symmetric graph of the off-diagonal entries
/// of the lower triangle of `matrix` (the upper one is not read), with one point per row.
/// Empty (no rows) when the sizes do not match or the matrix is not square.
Dissection CoordinateDissection(
  const Points& points, const SparseMatrix& matrix, Index leafSize = DefaultLeafSize);

/// Whether `perm` holds every number 0 .. n - 1 exactly once.
bool IsPermutation(const std::vector<int>& perm, Index n);
}

#endif
