// SPDX-License-Identifier: BSD-3-Clause
#include "lboNeighbors.h"

#include <limits>

#include <nanoflann.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace lbo
{
namespace
{
// The interface nanoflann reads the points through.
struct PointsAdaptor
{
  const Points* Cloud;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(Cloud->cols()); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const
  {
    return (*Cloud)(static_cast<Index>(d), static_cast<Index>(i));
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const
  {
    return false;
  }
};

// A nanoflann result set that counts the points closer than sqrt(Radius2) and ends the search
// at Limit.
struct Counter
{
  double Radius2;
  std::size_t Limit;
  std::size_t Count = 0;
  bool full() const { return this->Count >= this->Limit; }
  bool addPoint(double, std::size_t)
  {
    return ++this->Count < this->Limit;
  }
  double worstDist() const { return this->Radius2; }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
  PointsAdaptor, 3, std::size_t>;
}

struct NeighborSearch::Impl
{
  PointsAdaptor Adaptor;
  KdTree Kd;
  explicit Impl(const Points& points)
    : Adaptor{ &points }
    , Kd(3, Adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16))
  {
    this->Kd.buildIndex();
  }
};

NeighborSearch::NeighborSearch(const Points& points)
  : Cloud(&points)
  , Tree(std::make_unique<Impl>(points))
{
}

NeighborSearch::~NeighborSearch() = default;

void NeighborSearch::Nearest(
  const Eigen::Vector3d& q, Index k, std::vector<Index>& ids, std::vector<double>& dist2) const
{
  const std::size_t want = static_cast<std::size_t>(std::min<Index>(std::max<Index>(k, 0), this->Size()));
  std::vector<std::size_t> found(want);
  dist2.resize(want);
  const std::size_t n = want ? this->Tree->Kd.knnSearch(q.data(), want, found.data(), dist2.data()) : 0;
  ids.assign(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(n));
  dist2.resize(n);
}

void NeighborSearch::WithinRadius2(
  const Eigen::Vector3d& q, double r2, std::vector<Index>& ids, std::vector<double>& dist2) const
{
  // One buffer per thread, kept between queries: a stage's million queries then allocate and
  // grow it once instead of each time (nanoflann clears it first).
  thread_local std::vector<std::pair<std::size_t, double>> matches;
  nanoflann::SearchParams params;
  params.sorted = false;
  this->Tree->Kd.radiusSearch(q.data(), r2, matches, params);
  // By distance, equal distances (a scan's grid) by index: the order, and so the sums over the
  // result, do not depend on the tree's order of visit (a distributed run's piece has another).
  std::sort(matches.begin(), matches.end(), [](const auto& a, const auto& b) {
    return a.second < b.second || (a.second == b.second && a.first < b.first);
  });
  ids.resize(matches.size());
  dist2.resize(matches.size());
  for (std::size_t j = 0; j < matches.size(); ++j)
  {
    ids[j] = static_cast<Index>(matches[j].first);
    dist2[j] = matches[j].second;
  }
}

double LargestKthDistance(const NeighborSearch& search, Index k, const ParallelFor& pfor)
{
  const Points& points = search.GetPoints();
  const Index n = points.cols();
  const Index kk = std::max<Index>(0, std::min(k, n - 1));
  if (kk == 0)
  {
    return 0.0;
  }
  // The k-th distance without the point itself is the (k+1)-th with it (with more than k + 1
  // coincident points both are 0).
  std::atomic<double> largest{ 0.0 };
  pfor(n, [&](Index begin, Index end) {
    std::vector<Index> ids;
    std::vector<double> d2;
    for (Index i = begin; i < end; ++i)
    {
      const double bound = largest.load(std::memory_order_relaxed);
      if (bound > 0.0 && search.CountCloser(points.col(i), bound, kk + 1) > kk)
      {
        continue; // k + 1 points, itself included, closer than the largest so far
      }
      search.Nearest(points.col(i), kk + 1, ids, d2);
      const double mine = d2.back();
      double seen = largest.load(std::memory_order_relaxed);
      while (mine > seen && !largest.compare_exchange_weak(seen, mine))
      {
      }
    }
  });
  return std::sqrt(largest.load());
}

Index NeighborSearch::CountCloser(const Eigen::Vector3d& q, double r2, Index limit) const
{
  if (limit <= 0)
  {
    return 0;
  }
  Counter counter{ r2, static_cast<std::size_t>(limit) };
  this->Tree->Kd.findNeighbors(counter, q.data(), nanoflann::SearchParams());
  return static_cast<Index>(counter.Count);
}

KnnGraph BuildKnnGraph(const NeighborSearch& search, Index k, const ParallelFor& pfor)
{
  const Points& points = search.GetPoints();
  const Index n = points.cols();
  KnnGraph graph;
  graph.K = std::max<Index>(0, std::min(k, n - 1));
  if (graph.K == 0)
  {
    return graph;
  }
  graph.Ids.resize(static_cast<std::size_t>(n * graph.K));
  graph.Dist2.resize(graph.Ids.size());
  pfor(n, [&](Index begin, Index end) {
    std::vector<Index> ids;
    std::vector<double> d2;
    std::vector<std::pair<double, Index>> order;
    for (Index i = begin; i < end; ++i)
    {
      // One more than needed, to see a tie at the cut: equidistant points (a scan's grid) are
      // then all taken and ordered by index, so that the neighbours do not depend on the tree's
      // order of visit (a rank's piece, ordered as the whole cloud, gets the serial rows).
      search.Nearest(points.col(i), graph.K + 2, ids, d2);
      const std::size_t cut = static_cast<std::size_t>(graph.K);
      if (ids.size() > cut + 1 && d2[cut] == d2[cut + 1])
      {
        search.WithinRadius2(points.col(i),
          std::nextafter(d2[cut], std::numeric_limits<double>::infinity()), ids, d2);
      }
      order.resize(ids.size());
      for (std::size_t j = 0; j < ids.size(); ++j)
      {
        order[j] = { d2[j], ids[j] };
      }
      std::sort(order.begin(), order.end());
      // Drop the point itself; with duplicate points it need not come first.
      Index out = i * graph.K;
      bool skipped = false;
      for (std::size_t j = 0; j < order.size() && out < (i + 1) * graph.K; ++j)
      {
        if (!skipped && order[j].second == i)
        {
          skipped = true;
          continue;
        }
        graph.Ids[out] = order[j].second;
        graph.Dist2[out] = order[j].first;
        ++out;
      }
    }
  });
  return graph;
}

std::vector<double> LocalSpacing(const KnnGraph& graph)
{
  const Index n = graph.Size();
  std::vector<double> h(static_cast<std::size_t>(n));
  const double factor = std::sqrt(M_PI / (static_cast<double>(graph.K) + 0.5));
  for (Index i = 0; i < n; ++i)
  {
    h[i] = factor * std::sqrt(graph.FarthestDist2(i));
  }
  return h;
}

std::vector<double> SheetTolerance(const Points& points, const KnnGraph& graph,
  const Normals& normals, const std::vector<double>& spacing, const ParallelFor& pfor)
{
  const Index n = static_cast<Index>(spacing.size());
  std::vector<double> tolerance(static_cast<std::size_t>(n));
  pfor(n, [&](Index begin, Index end) {
    const Index m = std::min<Index>(graph.K, SheetNoiseNeighbors);
    std::vector<double> offsets(static_cast<std::size_t>(m));
    for (Index i = begin; i < end; ++i)
    {
      const Index* row = graph.Row(i);
      for (Index k = 0; k < m; ++k)
      {
        offsets[k] = std::abs((points.col(row[k]) - points.col(i)).dot(normals.col(i)));
      }
      tolerance[i] = SheetSlack * spacing[i] + 3.0 * 1.4826 * Median(offsets);
    }
  });
  return tolerance;
}

void SurfacePaths::Compute(
  const Points& points, const KnnGraph& graph, Index source, const std::vector<Index>& ids)
{
  const Index m = static_cast<Index>(ids.size());
  this->Local.resize(static_cast<std::size_t>(m));
  for (Index k = 0; k < m; ++k)
  {
    this->Local[k] = { ids[k], k };
  }
  std::sort(this->Local.begin(), this->Local.end());
  const auto position = [this](Index id) -> Index {
    const auto it = std::lower_bound(
      this->Local.begin(), this->Local.end(), std::make_pair(id, Index(-1)));
    return it != this->Local.end() && it->first == id ? it->second : -1;
  };
  // The source is a node: its place in ids, or one more node after them.
  Index start = position(source);
  Index nodes = m;
  if (start < 0)
  {
    start = nodes++;
    const std::pair<Index, Index> entry(source, start);
    this->Local.insert(std::lower_bound(this->Local.begin(), this->Local.end(), entry), entry);
  }
  // Undirected edges: a - b when b is among the nearest neighbours of a, or a among b's; each
  // directed edge is listed at both ends (a pair that are each other's neighbours twice, which
  // leaves the shortest lengths as they are), by counting, without sorting.
  const Index kk = std::min<Index>(graph.K, SurfacePathNeighbors);
  std::vector<std::pair<Index, Index>>& pairs = this->PairScratch;
  pairs.clear();
  this->Offsets.assign(static_cast<std::size_t>(nodes) + 1, 0);
  for (Index a = 0; a < nodes; ++a)
  {
    const Index id = a < m ? ids[a] : source;
    const Index* row = graph.Row(id);
    for (Index e = 0; e < kk; ++e)
    {
      const Index b = position(row[e]);
      if (b >= 0 && b != a)
      {
        pairs.emplace_back(a, b);
        ++this->Offsets[a + 1];
        ++this->Offsets[b + 1];
      }
    }
  }
  for (Index a = 0; a < nodes; ++a)
  {
    this->Offsets[a + 1] += this->Offsets[a];
  }
  this->Cursor.assign(this->Offsets.begin(), this->Offsets.end() - 1);
  this->Adjacent.resize(2 * pairs.size());
  for (const auto& [a, b] : pairs)
  {
    this->Adjacent[this->Cursor[a]++] = b;
    this->Adjacent[this->Cursor[b]++] = a;
  }
  // Dijkstra from the source.
  const auto at = [&](Index a) { return points.col(a < m ? ids[a] : source); };
  this->Lengths.assign(static_cast<std::size_t>(nodes), std::numeric_limits<double>::infinity());
  this->Lengths[start] = 0.0;
  this->Heap.assign(1, { 0.0, start });
  const auto later = [](const std::pair<double, Index>& x, const std::pair<double, Index>& y) {
    return x.first > y.first;
  };
  while (!this->Heap.empty())
  {
    std::pop_heap(this->Heap.begin(), this->Heap.end(), later);
    const auto [d, a] = this->Heap.back();
    this->Heap.pop_back();
    if (d > this->Lengths[a])
    {
      continue;
    }
    for (Index e = this->Offsets[a]; e < this->Offsets[a + 1]; ++e)
    {
      const Index b = this->Adjacent[e];
      const double length = d + (at(b) - at(a)).norm();
      if (length < this->Lengths[b])
      {
        this->Lengths[b] = length;
        this->Heap.emplace_back(length, b);
        std::push_heap(this->Heap.begin(), this->Heap.end(), later);
      }
    }
  }
  this->Lengths.resize(static_cast<std::size_t>(m));
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0.0;
  }
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>((values.size() - 1) / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}
}
