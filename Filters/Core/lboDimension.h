// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboDimension.h
 * @brief The local dimension of a cloud: whether the neighbourhood of a point looks like a piece
 * of surface, of a curve or of a volume, from the principal variances of its k nearest
 * neighbours; and the off-surface points of a scan's sparse background.
 *
 * With the variances l1 >= l2 >= l3 of the k neighbours of p (p itself excluded):
 * - a curve (a circle, a helix, a scan line, a line with tiny noise): l2 < CurveRatio l1, that is
 *   a spread across below a tenth of the spread along. A surface sampled with k = 20 neighbours
 *   has l2 / l1 of about 1 in its interior and above 0.04 even on a strip two points wide.
 * - a volume (a 3-D lattice, a filled ball, a cloud of random background points): l3 > VolumeRatio
 *   l2, a spread across above 0.7 times the spread along the second axis. (A threshold of 0.25
 *   flagged a large share of the points of coarse scans of detailed surfaces, the bunny and the
 *   5k dragon: README, Raw scans and bad input, has the figures; a 90 degree crease has
 *   l3 / l2 = 0.28.) A surface of curvature
 *   radius R sampled at spacing h has l3 / l2 of about (2.6 h / R)^2 / 12 (0.003 on a unit sphere
 *   of 2000 points), noise of standard deviation s adds about (s / 1.3 h)^2 (0.06 at s = 0.3 h).
 * - a strip (a ribbon a couple of points wide): l2 < StripRatio l1, where the cells, bounded by
 *   their neighbours' hull on both sides, overestimate the area (README, Raw scans and bad input,
 *   has the figure for a random strip two spacings wide).
 * Points of a surface scan can look like a volume at its sharp corners, where three faces meet;
 * such points are few, so the filters warn only when a tenth or more of the points do not look
 * like a surface.
 *
 * Sparse uniform background (scanner noise: points scattered through the bounding box) is not
 * caught by the isolated-outlier test (lboMerge.h), since each background point's neighbours are as
 * sparse as itself. BackgroundOutliers() finds those off the surface: a point that lies farther
 * than OffPlaneFactor (0.6) times its neighbours' median k-th neighbour distance r from the
 * principal plane of its k neighbours (r is about 2.6 spacings at k = 20; a point of a surface lies
 * within about 0.3 r of it at a 90 degree crease or a cube corner, 0.36 r at a 60 degree one, and
 * on it at a boundary) and farther than 5 standard deviations of the neighbours' spread across that
 * plane (their noise; two sheets closer than r also spread that much); or a point with a k-th
 * neighbour distance above twice the median point's whose neighbours scatter in three directions
 * (l3 > ScatterRatio l2) or that lies farther than half its own reach from its neighbours' plane.
 * Background points within about 2 r of the surface, whose neighbours mix surface and background,
 * are not found on the whole cloud; the merge (lboMerge.h, BackgroundRounds) looks again on what
 * remains once the farther background is gone, where their neighbours are the surface's, with half
 * the off-plane factor (the noise bound still protects creases and noisy surfaces) and each point's
 * plane fitted again without the neighbours far off the first fit, so that the few background
 * points still among its neighbours neither tilt the plane towards it nor widen the spread that
 * protects it. README, Raw scans and bad input, has the figures. With fewer than
 * MinimumBackgroundNeighbors neighbours the plane and the spread are too uncertain, and nothing is
 * flagged.
 */
#ifndef lboDimension_h
#define lboDimension_h

#include "lboNeighbors.h"

#include <vector>

namespace lbo
{
/// l2 / l1 below this: the neighbourhood looks like a curve (see the file comment).
constexpr double CurveRatio = 0.01;
/// l2 / l1 below this (and above CurveRatio): a strip only a few points wide. A half-disk of
/// neighbours at the boundary of a surface has l2 / l1 = 1 - 64 / (9 pi^2) = 0.28.
constexpr double StripRatio = 0.1;
/// l3 / l2 above this: the neighbourhood looks like a volume.
constexpr double VolumeRatio = 0.5;
/// BackgroundOutliers: a point farther than this times its neighbours' median k-th neighbour
/// distance from their principal plane is off the surface.
constexpr double OffPlaneFactor = 0.6;
/// BackgroundOutliers: l3 / l2 above this makes a sparse neighbourhood a scatter (lower than
/// VolumeRatio: sparseness already says that the point is unusual; a 90 degree crease has 0.28,
/// but at the median density).
constexpr double ScatterRatio = 0.25;
/// BackgroundOutliers needs at least this many neighbours per point.
constexpr Index MinimumBackgroundNeighbors = 10;
/// The filters warn when at least this share of the points does not look like a surface.
constexpr double NonSurfaceShare = 0.1;

enum class LocalShape : unsigned char
{
  Surface,
  Curve,
  Strip,
  Volume
};

/// The principal variances (descending) of the k neighbours of a point and the distance of the
/// point from their principal plane.
struct Neighborhood
{
  Eigen::Vector3d Variances = Eigen::Vector3d::Zero();
  double Offset = 0.0;
};

/// The Neighborhood of every point of the graph (whose rows index `points`).
std::vector<Neighborhood> Neighborhoods(
  const Points& points, const KnnGraph& graph, const ParallelFor& pfor = SerialFor);

/// What the variances of a neighbourhood look like (see the file comment).
LocalShape ClassifyShape(const Eigen::Vector3d& variances);

/// How many points look like curves and volumes, with the first of each (-1: none).
struct ShapeCount
{
  Index Curve = 0;
  Index FirstCurve = -1;
  Index Strip = 0;
  Index FirstStrip = -1;
  Index Volume = 0;
  Index FirstVolume = -1;
};
ShapeCount CountShapes(const std::vector<Neighborhood>& neighborhoods);

/// The off-surface points of a sparse background, ascending (see the file comment). The same for
/// any schedule. With `trimmedOn` (the graph's points) the off-plane test fits each point's
/// plane again without the neighbours far off the first fit (three robust standard deviations):
/// the near-background rounds, where a few stray neighbours would tilt the plane and widen the
/// spread that protects the point.
std::vector<Index> BackgroundOutliers(const KnnGraph& graph,
  const std::vector<Neighborhood>& neighborhoods, const ParallelFor& pfor = SerialFor,
  double offPlaneFactor = OffPlaneFactor, const Points* trimmedOn = nullptr);
}

#endif
