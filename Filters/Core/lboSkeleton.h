// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboSkeleton.h
 * @brief Curve skeletons of point clouds by Laplacian contraction (after Cao, Tagliasacchi,
 * Olson, Zhang, Huang and Zhang 2010, "Point cloud skeletons via Laplacian-based contraction";
 * the paper's [TAOZ12] application).
 *
 * 1. Contraction. With S the operator's symmetric stiffness (S 1 = 0; the finite-volume weights
 *    w_pq = l_pq / d_pq are the cotangent weights of the local Voronoi cells, dimensionless) the
 *    points X (N x 3) are moved by iterated implicit least-squares steps
 *      min |W_L S X'|^2 + sum_p W_H,p^2 |X'_p - X_p|^2,  i.e.  (W_L^2 S^T S + W_H^2) X' = W_H^2 X,
 *    one sparse Cholesky factorization per step (lboSolve.h). The contraction weight grows,
 *    W_L <- s_L W_L, from W_L0 = ContractionWeight D / sqrt(mean A) (D the bounding-box
 *    diagonal, A the area elements: Cao et al. take 1/(5 sqrt(mean one-ring area)) on a cloud
 *    scaled to unit size, i.e. ContractionWeight 0.2). The attraction weights follow the shrink
 *    of each point's neighbourhood, W_H,p = W_H0 sqrt(a_p^0 / a_p^t) (a_p^t / a_p^0 kept above
 *    1e-8), which slows the parts that have already collapsed onto a curve. Once a point's
 *    neighbourhood is thin, sqrt(l_2 / l_1) < ThinRatio (0.1; l_1 >= l_2 the two largest
 *    eigenvalues of the covariance below: its width under a tenth of its length, so it lies on a
 *    curve to about a tenth of the spacing), its W_H grows by s_L per step from then on, like
 *    W_L: the point keeps the balance W_L / W_H it had when it reached the curve. Without that,
 *    W_H is bounded by the residual thickness of the contracted curve (the sampling's irregularity
 *    leaves a_p^t / a_p^0 well above 0: README, Applications, the Skeleton section) while W_L grows
 *    by s_L per step, so a part that collapsed early (a thin limb, a scan's ears) went on
 *    shortening along itself for as many steps as the thick parts still needed (a dragon scan's
 *    nodes then spanned far less of its length at the end than after two steps, and the bunny's
 *    ears ended as stubs: README, Applications, the Skeleton's table of the scans). The ratio is
 *    dimensionless: the rule does not depend on the scale or the sampling density.
 *    The operator is NOT rebuilt from the contracted points (a contracted cloud is no longer a
 *    surface, so its cells cannot be computed): S keeps the weights of the input surface, and the
 *    re-weighting is carried by W_H alone. The local area a_p is measured without cells: the
 *    square root of the product of the two largest eigenvalues of the covariance of the offsets
 *    to the neighbours of p in S (a disc of spacing h gives about h^2 / 4, a curve 0), so
 *    a_p^t / a_p^0 is the shrink ratio of the neighbourhood's area.
 *    It stops when the area ratio r_t = sum_p A_p a_p^t / a_p^0 / sum_p A_p drops below AreaRatio,
 *    after MaximumIterations steps, or when a step shrinks r_t by less than 5 % after an earlier
 *    one shrank it more (converged: the held thin parts no longer shrink and the rest has settled,
 *    as on the dragon scans), and it undoes and stops at a step that stalls: one whose factor f_t =
 *    r_t / r_{t-1} (r_0 = 1) exceeds StallRatio after an earlier step's factor did not (the
 *    shrinking slows down after it sped up): the surface has then collapsed onto a curve (the ratio
 *    levels off at the curve's residual thickness), and further steps only shorten the curve along
 *    itself, moving the nodes of a torus ever farther off its core (README, Applications, the
 *    Skeleton's table of the stall rule).
 * 2. Curve. The contracted points are covered by balls of radius SampleRadius, chosen by
 *    farthest-point sampling (each new centre is the point farthest from all centres so far,
 *    from point 0, until every point lies within the radius); every point joins its nearest
 *    centre (its node). Two nodes are joined when some pair of neighbours in S lies in their two
 *    clusters (the adjacency of the input surface, so the topology follows the surface, not the
 *    contracted positions). The graph is then simplified to a curve: while an edge lies on a
 *    triangle, the shortest such edge is collapsed (Cao et al.); then every cycle shorter than
 *    LoopLength SampleRadius is collapsed through its shortest edge (short loops that a band of
 *    nodes across a not fully contracted part leaves). A node sits at the mean of its cluster's
 *    contracted points.
 * 3. Topology: loops = E - V + C (the cycle rank), branches = the paths between nodes of degree
 *    other than 2 (half the sum of their degrees), junctions = nodes of degree >= 3.
 */
#ifndef lboSkeleton_h
#define lboSkeleton_h

#include "lboSolve.h"

#include <functional>
#include <utility>
#include <vector>

namespace lbo
{
struct ContractionOptions
{
  double ContractionWeight = 0.2; ///< W_L0 in units of sqrt(mean A) / D (> 0)
  double ContractionGrowth = 3.0; ///< s_L (> 1)
  double AttractionWeight = 1.0;  ///< W_H0 (> 0)
  double AreaRatio = 0.01;        ///< stop below this area ratio (in (0, 1))
  double StallRatio = 0.5;    ///< a step of a larger factor after a faster one stalls (in (0, 1])
  double ThinRatio = 0.1;     ///< a neighbourhood thinner than this has reached the curve (>= 0)
  int MaximumIterations = 20; ///< >= 1
};

struct ContractionResult
{
  Points Contracted;             ///< the contracted points
  int Iterations = 0;            ///< the steps kept
  bool Stalled = false;          ///< whether a stalled step was undone
  bool Converged = false;        ///< whether the last step shrank the area ratio by < 5 %
  std::vector<double> AreaRatio; ///< after each step
};

/// The local area a_p of the file comment: of the offsets from column p to its neighbours in
/// the pattern of `stiffness`.
std::vector<double> LocalArea(const Points& points, const SparseMatrix& stiffness);

/// Called after every contraction step with the number of steps so far; returning false stops
/// the contraction (cancelled: the result holds the steps kept so far).
using StepFunction = std::function<bool(int)>;

/// Step 1 of the file comment. `stiffness` and `area` (> 0) per point. Fails with a message
/// when a factorization fails (non-finite numbers).
Status Contract(const Points& points, const SparseMatrix& stiffness,
  const std::vector<double>& area, const ContractionOptions& options, ContractionResult& result,
  const StepFunction& step = {});

struct SkeletonOptions
{
  double SampleRadius = 0.0; ///< the ball radius of the cover, in coordinate units (> 0)
  double LoopLength = 8.0;   ///< cycles shorter than LoopLength SampleRadius are removed (>= 0)
};

struct CurveSkeleton
{
  Points Nodes;                               ///< one column per node
  std::vector<std::pair<Index, Index>> Edges; ///< node pairs, first < second
  std::vector<Index> NodeOfPoint;             ///< per contracted point, its node
};

/// Step 2 of the file comment: the skeleton of the contracted points, with the adjacency of the
/// pattern of `stiffness`.
CurveSkeleton BuildCurveSkeleton(
  const Points& contracted, const SparseMatrix& stiffness, const SkeletonOptions& options);

struct SkeletonTopology
{
  Index Components = 0;
  Index Loops = 0;
  Index Branches = 0;
  Index Junctions = 0;
  Index Endpoints = 0;
};

/// Step 3 of the file comment.
SkeletonTopology Topology(const CurveSkeleton& skeleton);
}

#endif
