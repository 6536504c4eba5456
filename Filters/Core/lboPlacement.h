// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboPlacement.h
 * @brief The Adaptive placement of a cell's neighbours (AreaMethod::Adaptive, lboCells.h): the
 * chord where the offsets across the surface are geometry, the projection where they are noise.
 *
 * A neighbour q of p, v = q - p, splits into its projection on p's tangent plane (length d_p)
 * and its offset z = v . n_p across it. The chord sqrt(d_p^2 + z^2) is the better distance on
 * clean samples, however coarse (it falls short of the geodesic by a third of what the
 * projections miss, lboCells.h), but noise across the surface adds its variance to every z^2
 * and inflates every cell: the chord has no way to tell a noisy offset from a curved one. The
 * Adaptive placement keeps z only where the neighbourhood says that it is geometry:
 *   d^2 = d_p^2 + w z^2 - (1 - w) sigma_p^2 L_pq,
 * with a weight w in [0, 1] per pair: 1 (the chord) where the offsets are geometry, 0 (the
 * projection, corrected for the plane's fit) where p's or q's neighbourhood looks like noise.
 *
 * Per point, over p and its same-sheet neighbours among the graph's nearest (OnSameSheet):
 * - a quadric z = f(x, y) is fitted by least squares in p's tangent frame, over the nearest
 *   NoiseFitNeighbors (20) and over the nearest NoiseSmallNeighbors (12). Its residual variance
 *   RSS / (n - 6) is an unbiased estimate of the variance sigma^2 of the noise across the surface
 *   wherever the quadric fits, whatever the curvature; where it does not fit (a coarse sampling of
 *   a thin or strongly curved part), the misfit is geometry;
 * - the two differ in how the residual changes with the neighbourhood's size: noise leaves it as
 *   it is, a misfit grows with the cubic terms, as r^6 in the variance (the 20 nearest reach
 *   about (21/13)^(1/2) times as far as the 12, so a misfit's ratio is about 0.24). The ratio
 *   of the small fits' to the large fits' variances, each summed over p and its graph
 *   neighbours (one fit alone has too few degrees of freedom), is near 1 on noise and falls
 *   towards 0.24 on geometry. The pair is noise-like (w = 0) when either ratio exceeds
 *   NoiseRatioHigh (0.75), geometry (w = 1) when both fall below NoiseRatioLow (0.6), with
 *   a smooth step between. The two bounds are set between the two regimes: the pooled ratio of
 *   pure noise scatters about 1 and rarely falls below 0.75; a point whose residual is below
 *   CleanResidual (a thousandth of a spacing, no noise a cell could feel) counts as geometry;
 * - two checks override a noise-like ratio. A residual of more than NoiseResolution (0.4 to
 *   0.5) spacings, pooled as the ratio is, is the sheet test's slack: the neighbourhood does not
 *   resolve the surface there (the tip of a thin part, where both fits miss alike), and the
 *   offsets are geometry; so is a turn of the normals from p to q larger than 3 to 5 standard
 *   deviations of what the noise does to PCA normals (sigma^2 tr(S^-1) at each end, S the
 *   tangential second moments of the fit's points), a curvature the noise cannot fake.
 *
 * The projection on a noisy cloud is not unbiased either: p's PCA plane is fitted to q too, so
 * it leans towards q's noise and the projection keeps part of it. For the least-squares plane
 * the expected excess of d_p^2 is sigma^2 L_pq, with L_pq = x_q^T S^-1 x_q the leverage of q's
 * tangential position x_q on the plane's slope; it is removed where w < 1. (Without it the
 * projection overestimates areas by about sigma^2 / S, as PBMH and AVD do on noisy clouds.)
 *
 * Where noise meets strong curvature (the normals turn beyond the noise's reach) the chord is
 * kept and so is the noise's share of it: the placement removes noise where the sampling
 * resolves the surface, not everywhere.
 *
 * Where the offsets are geometry the chord is lengthened by what it misses on a curved surface.
 * A neighbour at arc length s in a direction of normal curvature kappa_t lies at the chord
 * c = s (1 - kappa_t^2 s^2 / 24); a disk of chords then has the area pi s^2 (1 - <kappa_t^2> s^2 /
 * 12), the mean taken over the directions, against the geodesic disk's pi s^2 (1 - K s^2 / 12),
 * K the Gaussian curvature. The two agree on a sphere (kappa_t^2 = K: the chord's cap is exact)
 * and nowhere else: <kappa_t^2> - K = 3 (kappa_1 - kappa_2)^2 / 8, so cells on cylinders and
 * saddles, the thin parts of real scans sampled coarsely, lose a relative s^2 (kappa_1 -
 * kappa_2)^2 / 32 (percents on coarse random subsets of a scan: README, Adaptive placement,
 * has the figures of this and of the rules below). The placed
 * distance is c (1 + (kappa_t^2 - K) c^2 / 24), with kappa_t and K from p's large quadric fit
 * (the same fit, so a sphere gets exactly 0), the relative change capped at CurvatureCap (5 %):
 * past it the quadric of a coarse or creased neighbourhood is no reliable curvature (a twice
 * larger cap overshot the area of the 120 degree fold and of the bunny's mesh).
 * Adaptive also asks a surface path of cell-bounding neighbours whose normal turns more than
 * 15 degrees (AdaptiveCosPathAngle), not 30: on coarse random subsets of the dragon neighbours
 * across its thin parts at 15 to 30 degrees clipped cells, while on random spheres no bounding
 * neighbour turns that far (asked at every angle, the path test cut the voids of random spheres
 * and added area).
 *
 * The cell stays the anisotropic Voronoi cell of the paper; only the distance at which a
 * neighbour is placed changes. Cost: per point, one pass over its graph neighbours accumulating
 * the fits' moments and two 7 x 7 Cholesky factorizations (the residual is the bordered normal
 * matrix's last pivot), then the pooling; per pair a few comparisons, the chord mostly.
 */
#ifndef lboPlacement_h
#define lboPlacement_h

#include "lboNeighbors.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lbo
{
constexpr Index NoiseFitNeighbors = 20;
constexpr Index NoiseSmallNeighbors = 12;
constexpr double NoiseRatioLow = 0.6;
constexpr double NoiseRatioHigh = 0.75;
constexpr double NoiseResolutionLow = 0.4;
constexpr double NoiseResolutionHigh = 0.5;
constexpr double NormalTurnLow = 3.0;
constexpr double NormalTurnHigh = 5.0;
constexpr double CleanResidual = 1e-3;
constexpr double CurvatureCap = 0.05;
/// Adaptive asks a surface path (SurfacePaths) of a cell-bounding neighbour whose normal turns
/// more than 15 degrees from p's (the other placements: CosSurfacePathAngle, 30 degrees).
constexpr double AdaptiveCosPathAngle = 0.96592582628906829;

/// An orthonormal basis (u, w) of the plane orthogonal to the unit vector n (the cells' frame).
void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& w);

/// What the Adaptive placement knows of one point's neighbourhood (see the file comment).
struct PointNoise
{
  double Variance = 0.0;   ///< sigma_p^2, the residual variance of the large fit
  double Ratio = 0.0;      ///< pooled small-fit over large-fit residual variance
  double Resolution = 0.0; ///< pooled sigma over the spacing
  double Turn2 = 0.0;      ///< sigma_p^2 tr(S^-1): the variance of the normal's noise
  double Sxx = 0.0, Sxy = 0.0, Syy = 0.0; ///< S^-1 in TangentBasis(n_p)
};

/// What a cell reads of each of its neighbours q, compact (a neighbour's record is a cache
/// miss on a cloud in random order): 1 - the ratio's step, the resolution's step, Turn2.
struct NeighborNoise
{
  float Geometry = 1.0f;
  float Unresolved = 0.0f;
  float Turn2 = 0.0f;
};

struct PlacementNoise
{
  std::vector<PointNoise> Points;
  std::vector<NeighborNoise> Neighbors;
  /// The large fit's quadratic part z = a x^2 + b x y + c y^2 in TangentBasis(n_p), (a, b, c):
  /// apart from Points, which the pooling reads at every neighbour (one cache line each).
  std::vector<Eigen::Vector3d> Forms;
  bool Empty() const { return this->Points.empty(); }
};

/// Asks the processor for q's record ahead of AdaptiveDistance (no effect on the result).
inline void PrefetchNoise(const PlacementNoise& noise, Index q)
{
#if defined(__GNUC__)
  __builtin_prefetch(noise.Neighbors.data() + q);
#else
  (void)noise;
  (void)q;
#endif
}

/// The per-point analysis, over the graph's nearest neighbours on p's sheet (tolerance from
/// SheetTolerance).
PlacementNoise AnalyzeNoise(const Points& points, const KnnGraph& graph, const Normals& normals,
  const std::vector<double>& tolerance, const std::vector<double>& spacing,
  const ParallelFor& pfor = SerialFor);

/// The chord lengthened by what it misses of the geodesic beyond the exact cap (see the file
/// comment): c (1 + (kappa_t^2 - K) c^2 / 24), kappa_t and K from p's quadric, the relative
/// change capped at CurvatureCap.
inline double CurvedChord(const Eigen::Vector3d& f, const Eigen::Vector3d& v, const Eigen::Vector2d& t)
{
  const double c2 = v.squaredNorm();
  const double dp2 = t.squaredNorm();
  // The normal curvature along t (the second fundamental form of z = a x^2 + b x y + c y^2 is
  // twice it) and the Gaussian curvature 4 a c - b^2.
  const double normal = 2.0 * (f[0] * t.x() * t.x() + f[1] * t.x() * t.y() + f[2] * t.y() * t.y()) / dp2;
  const double gauss = 4.0 * f[0] * f[2] - f[1] * f[1];
  const double change = (normal * normal - gauss) * c2 / 24.0;
  return std::sqrt(c2) * (1.0 + std::min(CurvatureCap, std::max(-CurvatureCap, change)));
}

/// The rest of AdaptiveDistance, where the pair may be noise: w so far and the normals' noise.
double AdaptiveDistanceSlow(const PlacementNoise& noise, Index p, const Eigen::Vector3d& v,
  const Eigen::Vector3d& np, const Eigen::Vector3d& nq, const Eigen::Vector2d& tangential,
  double w, double turn2);

/// The placed distance of q from p: v = q - p, `tangential` the projection of v on T_p in
/// TangentBasis(n_p) coordinates (length d_p > 0). Inline for the common case, the chord.
inline double AdaptiveDistance(const PlacementNoise& noise, Index p, Index q,
  const Eigen::Vector3d& v, const Eigen::Vector3d& np, const Eigen::Vector3d& nq,
  const Eigen::Vector2d& tangential)
{
  const NeighborNoise& mine = noise.Neighbors[p];
  const NeighborNoise& theirs = noise.Neighbors[q];
  // Geometry when both ends' residuals grow with the neighbourhood (low ratios), or when either
  // end's neighbourhood does not resolve the surface: the chord.
  const double w = std::max(std::max(std::min(mine.Geometry, theirs.Geometry), mine.Unresolved),
    theirs.Unresolved);
  const double turn2 = static_cast<double>(mine.Turn2) + static_cast<double>(theirs.Turn2);
  if (w >= 1.0 || !(turn2 > 0.0))
  {
    return CurvedChord(noise.Forms[p], v, tangential);
  }
  return AdaptiveDistanceSlow(noise, p, v, np, nq, tangential, w, turn2);
}
}

#endif
