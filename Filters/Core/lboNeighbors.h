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
  /// All points with squared distance to q at most r2, by ascending distance.
  void WithinRadius2(const Eigen::Vector3d& q, double r2, std::vector<Index>& ids,
    std::vector<double>& dist2) const;

private:
  struct Impl;
  const Points* Cloud;
  std::unique_ptr<Impl> Tree;
};

/// The K nearest neighbours of every point, itself excluded, by ascending distance.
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

/// h_p = r_k sqrt(pi / (k + 1/2)) for every point (see the file comment).
std::vector<double> LocalSpacing(const KnnGraph& graph);

/// The median of the values (the lower one for an even count); 0 for an empty vector.
double Median(std::vector<double> values);
}

#endif
