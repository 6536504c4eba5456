// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboNormals.h
 * @brief Unit normals of a point cloud: PCA, a robust iterative refinement, and orientation.
 *
 * 1. PCA [Pauly, Gross, Kobbelt 2002]: the eigenvector of the smallest eigenvalue of the
 *    covariance of p and its k nearest neighbours about their centroid (that of the nearest 8
 *    where the k hold two facing sheets: TwoSheetAngle below).
 * 2. Robust refinement (the paper's section 3.5 asks for a robust, iterative, convergent filter
 *    after PCA): an iteratively reweighted plane fit through p, in the spirit of mean shift. Each
 *    neighbour q gets the weight exp(-(r_q / sigma)^2) from its distance r_q = |(q - p).n| to the
 *    current tangent plane of p, with sigma = RobustScale * h_p (h_p the local spacing), and the
 *    normal becomes the least-variance direction of the weighted covariance about the weighted
 *    centroid (about the centroid, not p, so that curvature does not tilt it). Neighbours across a
 *    crease or off-surface outliers sit far from p's plane and fade out; samples of p's own smooth
 *    sheet (noise and curvature residuals well below a spacing) keep weights near 1. The weights
 *    are anchored at p's plane, and the iteration starts from the PCA plane of the 8 nearest
 *    neighbours, so a point next to a crease converges to its own side. Iterated until the normal
 *    moves by less than 1e-13, at most RobustIterations times. Not the default: it gives better
 *    normals next to creases, but at the crease itself it picks one face, where the PCA bisector is
 *    the better tangent plane for a cell: on a square folded by 120 degrees, cells on robust
 *    normals lose more of the area and move the first ten eigenvalues further than cells on PCA
 *    normals (README, Accuracy: the table of the normals).
 * 3. Orientation. PCA leaves the sign free:
 *    - Consistent (default): propagated along a minimum spanning tree of the symmetrised 10-NN
 *      graph (Hoppe et al. 1992), from the highest point (largest z) of each connected component,
 *      whose normal is turned to +z; closed surfaces come out oriented outwards. The normal n_p is
 *      carried to q along the circle through p and q tangent to p's plane (n_p reflected in
 *      their bisector plane), the edge costs 1 - |n_q . carried n_p|, and q takes the sign that
 *      agrees with the carried normal. On a smooth sheet that is Hoppe's rule; at the rim of a
 *      thin part, where the normal turns by 180 degrees within a spacing or two and n_p . n_q is
 *      near 0 or negative, it follows the turn instead of guessing. Edges between points not on
 *      one sheet (OnSameSheet, lboNeighbors.h: across a thin part or a gap) are left out. On a
 *      scan with thin parts (the bunny's ears, under two spacings thick) far fewer normals point
 *      against the mesh's than with plain n_p . n_q (README, Accuracy: the table of the rules for
 *      rims and thin parts);
 *    - Centroid: away from the centroid of the cloud (outwards on star-shaped closed surfaces);
 *    - None: the sign the eigensolver gives.
 */
#ifndef lboNormals_h
#define lboNormals_h

#include "lboNeighbors.h"

#include <optional>

namespace lbo
{
enum class NormalOrientation
{
  Consistent,
  Centroid,
  None
};

/// Two sheets in one neighbourhood. Where two parts of a shape face each other a few spacings
/// apart (a dragon's tail along its flank), the k nearest neighbours hold both sheets, and when
/// the gap is wider than the sheets' extent in the neighbourhood the least-variance direction
/// lies in the sheets, 90 degrees off. The NearSheetNeighbors nearest lie within about 1.6
/// spacings, on p's own sheet; when their plane and the k-neighbour plane differ by more than
/// TwoSheetAngle (60 degrees), the near plane is taken. Curvature, noise and creases move the two
/// planes apart by much less (at a 120 degree fold the k-neighbour plane bisects, 30 degrees from
/// either face), so elsewhere the k-neighbour PCA normal stays as it was.
constexpr Index NearSheetNeighbors = 8;
constexpr double CosTwoSheetAngle = 0.5;

struct NormalOptions
{
  /// 0 (the default) gives plain PCA; see the file comment for why.
  int RobustIterations = 0;
  /// sigma of the robust weights in local spacings.
  double RobustScale = 0.5;
  NormalOrientation Orientation = NormalOrientation::Consistent;
  /// Centroid orientation: the centre the normals point away from, when the points are a part of
  /// a larger cloud (one rank's piece); unset, the centroid of the points.
  std::optional<Eigen::Vector3d> Center;
};

/// Unit normals over the graph's K nearest neighbours of each point (plus the point itself).
Normals EstimateNormals(const Points& points, const KnnGraph& graph,
  const std::vector<double>& spacing, const NormalOptions& options = {},
  const ParallelFor& pfor = SerialFor);

/// Flips normals so that neighbours agree (the Consistent orientation above).
void OrientConsistently(const Points& points, const KnnGraph& graph, Normals& normals);
}

#endif
