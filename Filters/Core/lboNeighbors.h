// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboNeighbors.h
 * @brief Neighbour search shared by every stage: one k-d tree, k-nearest-neighbour graph, and
 * the local point spacing derived from it.
 *
 * The k-d tree (nanoflann) is built once per cloud; its queries are const and thread-safe, so the
 * per-point stages query it concurrently.
 *
 * Local spacing. For a surface sampled with one point per area h^2, a disk of radius r holds about
 * pi r^2 / h^2 points. The distance r_k from p to its k-th nearest neighbour (p itself excluded)
 * therefore gives h_p = r_k sqrt(pi / (k + 1/2)). Unlike the 1-NN distance, which on an i.i.d.
 * random cloud is about half the lattice value at the same density, r_k for k of order 10-20 is
 * nearly the same for lattices and random clouds, so defaults built on h_p do not depend on how
 * regular the sampling is. h_p scales with the cloud, so every default derived from it does too.
 */
#ifndef lboNeighbors_h
#define lboNeighbors_h

#include "lboCommon.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace lbo
{
class NeighborSearch
{
public:
  /// Builds the tree over `points`, which must outlive this object.
  explicit NeighborSearch(const Points& points);
  ~NeighborSearch();
  NeighborSearch(const NeighborSearch&) = delete;
  NeighborSearch& operator=(const NeighborSearch&) = delete;

  const Points& GetPoints() const { return *this->Cloud; }
  Index Size() const { return this->Cloud->cols(); }

  /// The k points nearest to q (or all points if fewer), by ascending distance.
  void Nearest(const Eigen::Vector3d& q, Index k, std::vector<Index>& ids,
    std::vector<double>& dist2) const;
  /// All points with squared distance to q at most r2, by ascending distance, equal distances by
  /// ascending index.
  void WithinRadius2(const Eigen::Vector3d& q, double r2, std::vector<Index>& ids,
    std::vector<double>& dist2) const;

  /// The number of points with squared distance to q below r2, counted up to `limit` (the
  /// search ends there).
  Index CountCloser(const Eigen::Vector3d& q, double r2, Index limit) const;

private:
  struct Impl;
  const Points* Cloud;
  std::unique_ptr<Impl> Tree;
};

/// The K nearest neighbours of every point, itself excluded, by ascending distance (equal
/// distances by index, also at the K-th: the rows do not depend on the tree).
struct KnnGraph
{
  Index K = 0;
  std::vector<Index> Ids;     ///< N*K, row i holds the neighbours of point i
  std::vector<double> Dist2;  ///< N*K squared distances

  Index Size() const { return this->K > 0 ? static_cast<Index>(this->Ids.size()) / this->K : 0; }
  const Index* Row(Index i) const { return this->Ids.data() + i * this->K; }
  double FarthestDist2(Index i) const { return this->Dist2[i * this->K + this->K - 1]; }
};

/// k is clamped to N - 1. Requires N >= 2 and k >= 1.
KnnGraph BuildKnnGraph(const NeighborSearch& search, Index k, const ParallelFor& pfor = SerialFor);

/// The largest distance from a point to its k-th nearest neighbour (itself excluded; k clamped to
/// N - 1): the largest FarthestDist2 of BuildKnnGraph, square-rooted, exactly, but a point with k
/// other points closer than the largest distance found so far is only counted to k, not searched.
/// Requires N >= 2 and k >= 1.
double LargestKthDistance(const NeighborSearch& search, Index k, const ParallelFor& pfor = SerialFor);

/// h_p = r_k sqrt(pi / (k + 1/2)) for every point (see the file comment).
std::vector<double> LocalSpacing(const KnnGraph& graph);

/// Whether q = p + v, with unit normal nq, can lie on the same sheet of the surface as p (unit
/// normal np), rather than across a thin part or a gap. A surface that turns from n_p to n_q (the
/// angle theta between them, signs ignored) over the tangential distance t rises by about
/// t tan(theta / 2) along n_p (a circular arc; a crease of any angle stays below t tan(theta)); q
/// is on p's sheet when its offset |v . n_p| is at most t tan(min(theta, 80 deg)) plus
/// `tolerance`, p's allowance for noise (SheetTolerance). Parallel sheets (theta near 0) a spacing
/// or more apart fail it, and so do the far side of a closed surface and the other side of a thin
/// part. Symmetric in the signs of the normals, not in p and q.
inline bool OnSameSheet(
  const Eigen::Vector3d& v, const Eigen::Vector3d& np, const Eigen::Vector3d& nq, double tolerance)
{
  const double offset = std::abs(v.dot(np));
  const double c = std::min(1.0, std::abs(np.dot(nq)));
  const double tangential = std::sqrt(std::max(0.0, v.squaredNorm() - offset * offset));
  // tan(theta) = sqrt(1 - c^2) / c, capped at tan(80 deg).
  const double tanTheta = c > 0.173648 ? std::sqrt(1.0 - c * c) / c : 5.67128;
  return offset <= tangential * tanTheta + tolerance;
}

/// Neighbours that the surface does not lead to. A sample on another part of the shape that comes
/// within a few spacings (a dragon's claw against its leg) can pass OnSameSheet when the normals
/// differ by more than SurfacePathAngle (30 degrees, signs ignored), where the test must allow an
/// offset of t tan(theta). Such a q bounds p's cell only if the surface leads there: a path over
/// the edges between each point and its SurfacePathNeighbors nearest neighbours, inside p's
/// neighbourhood, no longer than SurfacePathFactor |q - p|. Over a sampled surface the path follows
/// the surface (on a dragon scan nearly every cell coupling's path is a direct edge and almost all
/// stay below the factor: README, Accuracy, the table of the rules for rims and thin parts, has the
/// figures); across a gap it must go round through the surface and is longer than twice the gap or
/// missing. Across a crease the nearest-neighbour edges cross it, and the neighbours stay. On
/// shapes sampled finely for their curvature no neighbours differ by that angle, and nothing
/// changes (i.i.d. random clouds have voids that such a path must go round: the test is kept to
/// where it is needed).
constexpr double CosSurfacePathAngle = 0.86602540378443865;
constexpr Index SurfacePathNeighbors = 8;
constexpr double SurfacePathFactor = 2.0;

/// Shortest path lengths from one point to the points of its neighbourhood over the undirected
/// graph of the SurfacePathNeighbors nearest neighbours, restricted to that neighbourhood;
/// computed on the first query after Reset(). Reusable scratch: one object per thread.
class SurfacePaths
{
public:
  void Reset() { this->Computed = false; }

  /// Whether the path from `source` to ids[k] (the neighbourhood `ids` in any order, which may
  /// hold `source`) is at most SurfacePathFactor times their distance.
  bool Reaches(const Points& points, const KnnGraph& graph, Index source,
    const std::vector<Index>& ids, std::size_t k)
  {
    if (!this->Computed)
    {
      this->Compute(points, graph, source, ids);
      this->Computed = true;
    }
    const double chord = (points.col(ids[k]) - points.col(source)).norm();
    return this->Lengths[k] <= SurfacePathFactor * chord;
  }

private:
  void Compute(const Points& points, const KnnGraph& graph, Index source, const std::vector<Index>& ids);

  bool Computed = false;
  std::vector<double> Lengths;
  std::vector<std::pair<Index, Index>> Local; // (point id, position in ids), sorted by id
  std::vector<std::pair<Index, Index>> PairScratch;
  std::vector<Index> Offsets, Cursor, Adjacent;
  std::vector<std::pair<double, Index>> Heap;
};

/// The noise allowance of OnSameSheet for every point: SheetSlack h_p plus three standard
/// deviations of the offsets |(q - p) . n_p| of p's SheetNoiseNeighbors nearest neighbours,
/// estimated robustly as 1.4826 times their median. The nearest few lie within about 1.4 spacings,
/// closer than the other side of a thin part, so the estimate sees the noise and not the other
/// sheet. On a clean sampling of a smooth surface it is about SheetSlack h_p; on a cloud with
/// noise along the normal it grows with the noise, so that noise alone does not cut same-sheet
/// neighbours out of a cell (which would tie the low eigenvectors to the noise).
constexpr double SheetSlack = 0.5;
constexpr Index SheetNoiseNeighbors = 6;
std::vector<double> SheetTolerance(const Points& points, const KnnGraph& graph,
  const Normals& normals, const std::vector<double>& spacing, const ParallelFor& pfor = SerialFor);

/// The median of the values (the lower one for an even count); 0 for an empty vector.
double Median(std::vector<double> values);
}

#endif
