// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboMerge.h
 * @brief Points that cannot carry a cell of their own, merged into representatives so that the
 * operator stays well-posed: coincident points, isolated outliers, and points whose neighbours
 * give them no two-dimensional cell.
 *
 * The operator is built on the *distinct* points; a PointMap says which distinct point every
 * input point belongs to and which share of that point's cell area it gets. Every input point
 * keeps its place in the output: it takes the values (normal, eigenvector entries, Delta f) of
 * its distinct point, and its share of the area, so the area elements still sum to the surface
 * area and A-inner products over the input points equal those over the distinct points.
 *
 * - Coincident points. Points at exactly equal coordinates, and points closer than
 *   DuplicateTolerance (1e-6) times the smaller local spacing of the two (lboNeighbors.h), form
 *   one group, represented by its lowest-indexed point (its position and its input normal). The
 *   group's cell is shared equally: each of m copies gets 1/m of it. (Without this, copies either
 *   skip each other, so each gets the whole cell and the areas are counted m times, or split the
 *   cell along a bisector with a coupling l/d that grows without bound as d -> 0: the paper calls
 *   such a cloud singular and asks for resampling.) 1e-6 is far above round-off and far below any
 *   real sampling: the cells ignore tangential offsets below 1e-9 h, and a pair 1e-6 h apart would
 *   add a coupling of order 1e6 to S, which would cost the eigensolver about six digits.
 * - Isolated outliers. A point whose k-th neighbour distance r_k is more than OutlierFactor(k) =
 *   4 + 8/k times the median r_k of its k nearest neighbours is not part of the surface its
 *   neighbours sample: left in, it gets a large cell weakly coupled to the surface, that is a
 *   spurious low eigenvalue. Such a point is detached: it takes the values of its nearest
 *   remaining point and no area. On i.i.d. random, noisy and bounded clouds the ratio stays below
 *   the threshold at k = 20 and at k = 3 alike, with a margin at k = 20 (README, Raw scans and bad
 *   input, has the figures); an outlier at distance D from a surface of spacing h has a ratio of
 *   about D / (2.6 h) at k = 20, so outliers farther than about 12 h are caught. A cluster of fewer
 *   than k points far from the rest counts as outliers; a larger one is a component of its own.
 *   Nothing is detached when more than half of the points would be, or fewer than 4 would remain.
 * - Sparse background. Scanner noise scattered through the bounding box is as sparse as its own
 *   neighbours, so the test above misses it; the off-surface points of it (lboDimension.h
 *   BackgroundOutliers) are detached with the isolated outliers, under the same limit.
 * - Degenerate points. A point whose neighbours all lie on a line through it in its tangent plane
 *   (a filament, a scan line) gets a cell of zero area and no coupling: a zero mass that makes the
 *   pencil singular. DegenerateCells() finds cells of area below (DuplicateTolerance h_p)^2; the
 *   caller detaches them like outliers and rebuilds the cells.
 *
 * Requires finite coordinates.
 */
#ifndef lboMerge_h
#define lboMerge_h

#include "lboCells.h"
#include "lboCloud.h"
#include "lboDimension.h"

#include <memory>
#include <vector>

namespace lbo
{
/// Points closer than this times the local spacing coincide (see the file comment).
constexpr double DuplicateTolerance = 1e-6;

/// The outlier threshold on r_k(p) / median_q r_k(q) for k neighbours (see the file comment).
inline double OutlierFactor(Index k)
{
  return 4.0 + 8.0 / static_cast<double>(k > 0 ? k : 1);
}

/// How input points map to the distinct points the operator is built on.
struct PointMap
{
  /// Per input point: the distinct point whose values it takes.
  std::vector<Index> Target;
  /// Per input point: its fraction of the distinct point's cell area (1/m for each of m copies,
  /// 0 for a detached point); the shares of a distinct point sum to 1.
  std::vector<double> Share;
  /// Per distinct point: the input point it is (its position, its input normal).
  std::vector<Index> Source;

  Index InputSize() const { return static_cast<Index>(this->Target.size()); }
  Index Size() const { return static_cast<Index>(this->Source.size()); }
  bool IsIdentity() const { return this->Size() == this->InputSize(); }

  static PointMap Identity(Index n);
};

/// The map input -> second's distinct points through first's; shares are split equally among
/// the input points that neither map detached.
PointMap Compose(const PointMap& first, const PointMap& second);

/// Groups points with exactly equal coordinates (by sorting; O(N log N)).
PointMap ExactDuplicates(const Points& points);

/// Groups points closer than tolerance * min(h_p, h_q) along the k-NN graph (h the local spacing).
PointMap NearDuplicates(
  const KnnGraph& graph, const std::vector<double>& spacing, double tolerance);
/// Whether NearDuplicates would group any two points (a parallel scan, no map built).
bool HasNearDuplicates(const KnnGraph& graph, const std::vector<double>& spacing,
  double tolerance, const ParallelFor& pfor = SerialFor);

/// The isolated outliers of the graph's points, ascending (see the file comment).
std::vector<Index> IsolatedOutliers(const KnnGraph& graph, const ParallelFor& pfor = SerialFor);

/// The points whose cell area is below (tolerance h_p)^2, or not finite, ascending.
std::vector<Index> DegenerateCells(const std::vector<double>& area,
  const std::vector<double>& spacing, double tolerance = DuplicateTolerance);

/// The standard deviations of the points along their principal axes, descending (0 for < 2 points).
Eigen::Vector3d PrincipalExtents(const Points& points);

/// The distinct points' columns of `points` (the sources).
Points GatherPoints(const Points& points, const PointMap& map);
/// Columns of the distinct points (3 x M, e.g. normals) given per input point: each source's.
Normals GatherColumns(const Normals& perInput, const PointMap& map);
/// Per input point, the column of its distinct point (3 x M -> 3 x N).
Normals ExpandColumns(const Normals& perDistinct, const PointMap& map);
/// Per input point, the row of its distinct point (M x c -> N x c).
Eigen::MatrixXd ExpandRows(const Eigen::MatrixXd& perDistinct, const PointMap& map);
/// Per input point, the value of its distinct point.
std::vector<unsigned char> ExpandValues(
  const std::vector<unsigned char>& perDistinct, const PointMap& map);
/// Per input point, its share of its distinct point's area.
std::vector<double> ExpandArea(const std::vector<double>& perDistinct, const PointMap& map);
/// Per distinct point, the sum of its input points' areas.
std::vector<double> SumArea(const std::vector<double>& perInput, const PointMap& map);
/// Per distinct point, the share-weighted mean of its input points' rows (N x c -> M x c).
Eigen::MatrixXd ReduceRows(const Eigen::MatrixXd& perInput, const PointMap& map);

/// What a MergedCloud merged, in input point indices (-1: none).
struct MergeSummary
{
  Index Coincident = 0; ///< input points merged into another one's group
  Index FirstCoincident = -1;
  Index Outliers = 0; ///< isolated outliers (IsolatedOutliers)
  Index FirstOutlier = -1;
  Index Background = 0; ///< off-surface background points (lboDimension.h BackgroundOutliers)
  Index FirstBackground = -1;
  Index Degenerate = 0;
  Index FirstDegenerate = -1;
};

/// The distinct points of a cloud with their neighbour structures (a Cloud), and the map from
/// the input points. Coincident points are merged and isolated outliers detached on
/// construction; degenerate points are detached on request, after the cells show them.
/// The rounds of the background test (lboDimension.h BackgroundOutliers): the first on the whole
/// cloud, each next one, while the previous found background, on what remains, where the
/// background points near the surface no longer have background neighbours.
constexpr int BackgroundRounds = 3;
/// The off-plane factor of the rounds after the first (lboDimension.h OffPlaneFactor)
constexpr double NearBackgroundOffPlaneFactor = 0.3;

class MergedCloud
{
public:
  /// `points` (finite) are read during construction only; k is the Cloud's number of neighbours.
  /// When the schedule reports a cancellation, construction stops early, leaving incomplete
  /// structures for the caller to discard.
  MergedCloud(const Points& points, Index numberOfNeighbors, ParallelFor pfor = SerialFor,
    double tolerance = DuplicateTolerance, bool detachOutliers = true);
  ~MergedCloud();
  MergedCloud(const MergedCloud&) = delete;
  MergedCloud& operator=(const MergedCloud&) = delete;

  const Cloud& GetCloud() const { return *this->Distinct; }
  const PointMap& GetMap() const { return this->Map; }
  const Points& GetPoints() const { return this->DistinctPoints; }
  /// The k the construction was given (the Cloud's graph holds at most N - 1 of them).
  Index GetNumberOfNeighbors() const { return this->NumberOfNeighbors; }
  const MergeSummary& GetSummary() const { return this->Summary; }
  double GetTolerance() const { return this->Tolerance; }

  /// The Neighborhood (lboDimension.h) of every distinct point over the current neighbour
  /// structures: those the outlier detection computed, or computed now (after a rebuild).
  const std::vector<Neighborhood>& GetNeighborhoods();

  /// Detaches the given distinct points (ascending; from DegenerateCells) and rebuilds the
  /// neighbour structures. Returns false, changing nothing, when fewer than 4 would remain.
  bool DetachDegenerate(const std::vector<Index>& points);

private:
  bool Detach(const std::vector<Index>& points, Index& count, Index& first);
  void DetachNearBackground();
  bool Cancelled() const;
  void Rebuild(Points points);

  Index NumberOfNeighbors;
  ParallelFor Schedule;
  double Tolerance;
  PointMap Map;
  Points DistinctPoints;
  std::unique_ptr<Cloud> Distinct;
  std::vector<Neighborhood> Shapes; ///< GetNeighborhoods(), empty until asked for
  MergeSummary Summary;
};
}

#endif
