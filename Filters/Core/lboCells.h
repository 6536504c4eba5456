// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboCells.h
 * @brief The local Voronoi cell of every point in its tangent plane: its area (the area element)
 * and, on request, the length of each of its edges (the finite-volume couplings).
 *
 * For a point p with unit normal n_p and tangent plane T_p:
 * 1. Neighbours: at least the union of the delta-ball around p and its k nearest neighbours,
 *    every q with |q - p| <= max(delta_p, r_k(p)); widened, when the cell reaches farther than
 *    half that radius, until it holds every point that could bound the cell (twice the distance
 *    of the farthest cell vertex), up to 2 delta_p. Cells are therefore exact Voronoi cells of
 *    the placed neighbours (within the delta-disk) on any sampling, and change continuously as
 *    points move.
 * 2. Placement: q is put in T_p along the direction of its orthogonal projection q_p, at
 *    - AVD (Qin et al., Eqs. 11-12): the symmetric distance 1/2 (|proj_Tp(q - p)| + |proj_Tq(q - p)|),
 *      the estimated geodesic p-q split at the midpoint into halves measured in T_p and T_q; it is
 *      the same seen from p and from q, which keeps cells well-formed across sharp creases;
 *    - Geodesic: the chord |q - p|, also symmetric. On a normal section of curvature kappa the
 *      geodesic s exceeds the chord by s^3 kappa^2 / 24 and the projections (hence AVD) by about
 *      s^3 kappa^2 / 8 (the paper's O(epsilon^2 / rho^2) term): three times less deficit, which
 *      matters on real scans (median kappa h 0.2, a tenth of the points above 0.5) and not on
 *      finely sampled smooth shapes. The arc of the circle tangent to T_p and T_q,
 *      |q - p| (theta / 2) / sin(theta / 2) with theta the angle between the normals, was measured
 *      as well and is worse: the noise of estimated normals inflates theta (README, Adaptive
 *      placement, has the areas of both on the bunny scan and the 120 degree fold);
 *      AVD stays the default: Geodesic is better on real scans and at creases with the
 *      finite-volume operator, slightly worse on fine smooth samplings and clearly on noisy
 *      ones, where the chord also measures the noise across the surface (README, Accuracy);
 *    - PBMH (Liu et al. 2012) and BSW (Belkin, Sun, Wang 2009): the plain projection;
 *    - Adaptive: the chord where the offset of q across T_p is geometry, the projection (less the
 *      part of the noise that p's fitted plane keeps) where it is noise across the surface, which
 *      lengthens every chord; a per-point quadric fit at two neighbourhood sizes tells the two
 *      apart, and the same fit's curvatures lengthen the chord by what it misses off a sphere
 *      (lboPlacement.h). It is not the paper's placement: the paper's AVD averages two
 *      projections, which miss the curvature of a coarse sampling, and the chord alone measures
 *      the noise; Adaptive keeps what each gets right.
 *    Only neighbours on p's sheet of the surface are placed (OnSameSheet, lboNeighbors.h): a
 *    sample across a thin part or a gap (its offset along n_p too large for its tangential
 *    distance and the angle between the normals), or on the far side of a closed surface when
 *    Radius is large, neither cuts p's cell nor is coupled to p. A neighbour that bounds the cell
 *    at more than 30 degrees to n_p (15 with Adaptive, lboPlacement.h), where that test must
 *    allow a large offset, must also be
 *    reached over the surface (SurfacePaths, lboNeighbors.h); if it is not, it is left out and
 *    the cell is made again.
 *
 * BSW area: a third of the area of the triangles around p in the local Delaunay triangulation of
 * the projected neighbours. The Delaunay triangles at p are dual to the vertices of p's Voronoi
 * cell, so the star is read off the cell: each cell vertex v contributes the area of the
 * Delaunay polygon of p and the sites whose bisectors meet at v, divided by its number of
 * corners (3 for a triangle). This is what makes the star well-posed on regular grids, where four
 * or more neighbours are co-circular and a triangulated star would depend on arbitrary diagonal
 * choices that need not agree between neighbouring points: a square grid gives each point
 * four quarter squares, h^2, instead of 2/3 h^2 or 4/3 h^2. Cell vertices on the bound (disk or
 * hull) have no Delaunay dual; a boundary point sums only its inner vertices (half a square on
 * an edge of a grid). Its finite-volume couplings are those of the PBMH cell.
 * 3. Cell: the Voronoi cell of p among the placed neighbours, intersected with the disk of radius
 *    delta_p (a 64-gon of the same area), built by clipping that polygon with the bisector
 *    half-plane of each placed neighbour. Every edge remembers the neighbour whose bisector it
 *    lies on (or the disk). The area element is the polygon's area.
 *
 * Boundaries: when p lies on the convex hull of its placed neighbours (some half-plane through p
 * holds them all), or when its placed neighbours within delta leave an angular gap wider than
 * 150 degrees (concave rims such as the inner rim of an annulus and holes, and points just
 * inside an irregular rim, whose cells would otherwise bulge past it), p is a boundary point,
 * flagged in Cells::Boundary. A gap that holds a sample within delta which the sheet or path
 * tests left out of the cell is no rim: the surface turns there and goes on (a thin part sampled
 * coarsely, such as a random subset of a scan's vertices, whose gaps were otherwise cut as rims);
 * the point is not flagged and those samples bound its cell, with no coupling, where a rim line
 * would. A gap point off the hull is cut at the line across its gap through
 * the nearer of the two samples that bound the gap (not behind p). Its cell, and that of any
 * point whose cell still reaches the delta-disk (a point just inside an irregular boundary), is
 * also clipped by that hull, so that it stops at the samples' extent instead of bulging out to
 * the delta-disk (disk-bounded cells inflated the total area of an open cone; README, Adaptive
 * placement, has the figure). On a regular
 * grid an edge point gets half a cell and a corner a quarter, exactly as the Voronoi diagram
 * restricted to the domain. Cells inside the disk are not clipped by the hull: next to a void it
 * can pass closer to p than the cell's true extent. A cell vertex beyond the line of the two
 * sites whose bisectors meet there (an obtuse Delaunay triangle at p), when that line is a rim
 * (no sample beyond it, placed or left out of the cell, and searched as far as that circle
 * reaches, closes a circle through both smaller than the delta-disk), is cut at that line: a point half a spacing in, where a sampling with no row on its rim (a spiral, a jittered
 * or random cloud) meets the rim between two samples, otherwise bulged past the rim. A rim line,
 * that cut or a hull edge, lies through the samples when they are a spacing apart along it (a
 * sampled rim); where they are two spacings apart or more, the rim was not sampled, its outermost
 * samples lie 0 to h/2 inside it, and the line is moved outward by the mean, h/4 (linearly in
 * between).
 *
 * Finite-volume couplings: for the edge of length l_pq on the bisector of the placed neighbour
 * q-hat at distance d_pq = |q-hat - p|, the coupling is l_pq / d_pq (the flux of a linear function
 * through that edge per unit difference). Edges on the disk carry no flux. Edges shorter than
 * 1e-9 h_p, round-off slivers where several neighbours are co-circular, are dropped.
 *
 * Defaults: delta_p = 3 h_p, with h_p the local spacing (lboNeighbors.h). delta_p only bounds
 * the cell: a Voronoi cell of a well-spread sample reaches about one spacing from p, and the
 * elongated cells of random clouds up to about two; the widened search above finds what bounds
 * them. (A fixed neighbourhood of 3 h_p, as the paper's delta-ball, clips random cells and
 * doubled the largest eigenvalue error of an i.i.d. sphere: README, Adaptive placement.)
 * Neighbours whose tangential offset is below 1e-9 h_p
 * (duplicates, or points straight above p) give no direction and are skipped.
 *
 * Cost: O(N m) with m the neighbourhood size (about 30-40 at the defaults).
 */
#ifndef lboCells_h
#define lboCells_h

#include "lboNeighbors.h"

#include <vector>

namespace lbo
{
enum class AreaMethod
{
  AVD,
  PBMH,
  BSW,
  Geodesic,
  Adaptive ///< the chord or the corrected projection, by the neighbourhood's noise (lboPlacement.h)
};

struct CellOptions
{
  AreaMethod Method = AreaMethod::AVD;
  /// delta_p = RadiusFactor * h_p when Radius is 0.
  double RadiusFactor = 3.0;
  /// An absolute delta used for every point when > 0.
  double Radius = 0.0;
  /// Also record the finite-volume couplings.
  bool Couplings = false;
};

struct Cells
{
  std::vector<double> Area; ///< the area element of every point
  std::vector<unsigned char> Boundary; ///< 1 where p lies on the hull of its placed neighbours
  /// With CellOptions::Couplings: the edges of the cell of point i are entries
  /// Offsets[i] .. Offsets[i+1]-1 of Neighbor (the neighbour's index) and Coupling (l / d).
  std::vector<Index> Offsets;
  std::vector<Index> Neighbor;
  std::vector<double> Coupling;
};

/// The cell of every point. `normals` must be unit length; `spacing` is LocalSpacing().
Cells ComputeCells(const NeighborSearch& search, const Normals& normals, const KnnGraph& graph,
  const std::vector<double>& spacing, const CellOptions& options = {},
  const ParallelFor& pfor = SerialFor);

/// Area of the cell of the origin in the plane: the regular 64-gon of area pi r^2 clipped by the
/// half-planes {x : x.s <= |s|^2 / 2} of the given sites (2 x m). Sites at the origin are ignored.
/// `edgeLengths`, when given, receives for each site the length of the cell edge on its bisector.
double ClippedCellArea(const Eigen::Matrix2Xd& sites, double radius, std::vector<double>* edgeLengths = nullptr);
}

#endif
