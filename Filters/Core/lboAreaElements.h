// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboAreaElements.h
 * @brief Area elements of a point cloud from the anisotropic Voronoi diagram (AVD) of
 * Qin et al., section 3 (Eqs. 9-12, Fig. 2).
 *
 * For a point p with unit normal n_p and tangent plane T_p:
 * 1. Neighbours: the union of the delta-ball around p and its k nearest neighbours, that is every
 *    q with |q - p| <= max(delta_p, r_k(p)).
 * 2. Placement (approximate inverse exponential map, Eq. 11-12): q is put in T_p along the
 *    direction of its orthogonal projection q_p, at the symmetric distance
 *    1/2 (|proj_Tp(q - p)| + |proj_Tq(q - p)|), i.e. the midpoint x-hat splits the estimated
 *    geodesic p-q into two halves measured in T_p and in T_q. This distance is the same seen from
 *    p and from q, which is what keeps the cells well-formed across sharp creases.
 * 3. Cell: the Voronoi cell of p among the placed neighbours, intersected with the disk of radius
 *    delta_p (a 64-gon of the same area), built by clipping that polygon with the bisector
 *    half-plane of every placed neighbour. The area element is the polygon's area.
 *
 * Defaults: delta_p = 3 h_p, with h_p the local spacing (lboNeighbors.h). A Voronoi cell of a
 * well-spread sample reaches about one spacing from p, so only neighbours up to about twice that
 * can bound it; 3 h_p leaves room for elongated cells of random and non-uniform clouds, and the
 * k-NN union covers sparse regions. Neighbours whose tangential offset is below 1e-9 h_p
 * (duplicates, or points straight above p) give no direction and are skipped.
 *
 * Cost: O(N m) with m the neighbourhood size (about 30-40 at the defaults).
 */
#ifndef lboAreaElements_h
#define lboAreaElements_h

#include "lboNeighbors.h"

#include <vector>

namespace lbo
{
struct AreaOptions
{
  /// delta_p = RadiusFactor * h_p when Radius is 0.
  double RadiusFactor = 3.0;
  /// An absolute delta used for every point when > 0.
  double Radius = 0.0;
};

/// AVD area element of every point. `normals` must be unit length; `spacing` is LocalSpacing().
std::vector<double> AvdAreaElements(const NeighborSearch& search, const Normals& normals,
  const KnnGraph& graph, const std::vector<double>& spacing, const AreaOptions& options = {},
  const ParallelFor& pfor = SerialFor);

/// Area of the convex cell of the origin in the plane: the regular 64-gon of area pi r^2 clipped
/// by the half-planes {x : x.s <= |s|^2 / 2} of the given sites (2 x m). Sites at the origin are
/// ignored. Exposed for tests.
double ClippedCellArea(const Eigen::Matrix2Xd& sites, double radius);
}

#endif
