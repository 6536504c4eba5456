// SPDX-License-Identifier: BSD-3-Clause
#include "lboMerge.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>

namespace lbo
{
namespace
{
// Gives every attached input point (share > 0) of a distinct point an equal share.
void EqualShares(PointMap& map)
{
  std::vector<Index> attached(static_cast<std::size_t>(map.Size()), 0);
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    attached[map.Target[i]] += map.Share[i] > 0.0;
  }
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    map.Share[i] = map.Share[i] > 0.0 ? 1.0 / static_cast<double>(attached[map.Target[i]]) : 0.0;
  }
}

// The map of a grouping given as the representative (the lowest index) of every point.
PointMap FromRepresentatives(const std::vector<Index>& representative)
{
  const Index n = static_cast<Index>(representative.size());
  PointMap map;
  map.Target.resize(representative.size());
  map.Share.assign(representative.size(), 1.0);
  std::vector<Index> distinct(representative.size(), -1);
  for (Index i = 0; i < n; ++i)
  {
    if (representative[i] == i)
    {
      distinct[i] = map.Size();
      map.Source.push_back(i);
    }
  }
  for (Index i = 0; i < n; ++i)
  {
    map.Target[i] = distinct[representative[i]];
  }
  EqualShares(map);
  return map;
}

Index FindRoot(std::vector<Index>& parent, Index i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
}

PointMap PointMap::Identity(Index n)
{
  PointMap map;
  map.Target.resize(static_cast<std::size_t>(n));
  std::iota(map.Target.begin(), map.Target.end(), Index(0));
  map.Share.assign(static_cast<std::size_t>(n), 1.0);
  map.Source = map.Target;
  return map;
}

PointMap Compose(const PointMap& first, const PointMap& second)
{
  PointMap map;
  map.Target.resize(first.Target.size());
  map.Share.resize(first.Share.size());
  for (Index i = 0; i < first.InputSize(); ++i)
  {
    const Index middle = first.Target[i];
    map.Target[i] = second.Target[middle];
    map.Share[i] = first.Share[i] > 0.0 && second.Share[middle] > 0.0 ? 1.0 : 0.0;
  }
  map.Source.resize(second.Source.size());
  for (Index j = 0; j < second.Size(); ++j)
  {
    map.Source[j] = first.Source[second.Source[j]];
  }
  EqualShares(map);
  return map;
}

PointMap ExactDuplicates(const Points& points)
{
  const Index n = points.cols();
  // Sorted by coordinates, then index: contiguous keys rather than indices into the points, so
  // that the sort does not chase pointers (several times faster on large clouds).
  struct Key
  {
    double X[3];
    Index I;
  };
  std::vector<Key> keys(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    keys[i] = Key{ { points(0, i), points(1, i), points(2, i) }, i };
  }
  const auto less = [](const Key& a, const Key& b)
  {
    for (int d = 0; d < 3; ++d)
    {
      if (a.X[d] != b.X[d])
      {
        return a.X[d] < b.X[d];
      }
    }
    return a.I < b.I;
  };
  std::sort(keys.begin(), keys.end(), less);
  std::vector<Index> representative(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < keys.size(); ++k)
  {
    const bool same = k > 0 && keys[k].X[0] == keys[k - 1].X[0] &&
      keys[k].X[1] == keys[k - 1].X[1] && keys[k].X[2] == keys[k - 1].X[2];
    // Equal points are sorted by index, so a run starts with its lowest index.
    representative[keys[k].I] = same ? representative[keys[k - 1].I] : keys[k].I;
  }
  return FromRepresentatives(representative);
}

bool HasNearDuplicates(const KnnGraph& graph, const std::vector<double>& spacing,
  double tolerance, const ParallelFor& pfor)
{
  std::vector<unsigned char> near(static_cast<std::size_t>(graph.Size()), 0);
  const bool done = pfor(graph.Size(),
    [&](Index begin, Index end)
    {
      for (Index i = begin; i < end; ++i)
      {
        for (Index k = 0; k < graph.K && !near[i]; ++k)
        {
          const double limit = tolerance * std::min(spacing[i], spacing[graph.Row(i)[k]]);
          near[i] = graph.Dist2[i * graph.K + k] <= limit * limit;
        }
      }
    });
  // (When cancelled, the caller discards what it built.)
  return done && std::find(near.begin(), near.end(), 1) != near.end();
}

PointMap NearDuplicates(const KnnGraph& graph, const std::vector<double>& spacing, double tolerance)
{
  const Index n = static_cast<Index>(spacing.size());
  std::vector<Index> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), Index(0));
  for (Index i = 0; i < graph.Size(); ++i)
  {
    for (Index k = 0; k < graph.K; ++k)
    {
      const Index j = graph.Row(i)[k];
      const double limit = tolerance * std::min(spacing[i], spacing[j]);
      if (graph.Dist2[i * graph.K + k] <= limit * limit)
      {
        // Union, keeping the lower index as the root: the root is the lowest index of its set.
        const Index a = FindRoot(parent, i), b = FindRoot(parent, j);
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  std::vector<Index> representative(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    representative[i] = FindRoot(parent, i);
  }
  return FromRepresentatives(representative);
}

std::vector<Index> IsolatedOutliers(const KnnGraph& graph, const ParallelFor& pfor)
{
  const Index n = graph.Size();
  std::vector<unsigned char> flag(static_cast<std::size_t>(n), 0);
  const double factor2 = OutlierFactor(graph.K) * OutlierFactor(graph.K);
  pfor(n,
    [&](Index begin, Index end)
    {
      std::vector<double> r2(static_cast<std::size_t>(graph.K));
      for (Index i = begin; i < end; ++i)
      {
        for (Index k = 0; k < graph.K; ++k)
        {
          r2[k] = graph.FarthestDist2(graph.Row(i)[k]);
        }
        const auto mid = r2.begin() + static_cast<std::ptrdiff_t>(r2.size() / 2);
        std::nth_element(r2.begin(), mid, r2.end());
        flag[i] = graph.FarthestDist2(i) > factor2 * *mid;
      }
    });
  std::vector<Index> outliers;
  for (Index i = 0; i < n; ++i)
  {
    if (flag[i])
    {
      outliers.push_back(i);
    }
  }
  return outliers;
}

std::vector<Index> DegenerateCells(
  const std::vector<double>& area, const std::vector<double>& spacing, double tolerance)
{
  std::vector<Index> degenerate;
  for (std::size_t i = 0; i < area.size(); ++i)
  {
    const double floor = tolerance * spacing[i];
    if (!(area[i] > floor * floor))
    {
      degenerate.push_back(static_cast<Index>(i));
    }
  }
  return degenerate;
}

Eigen::Vector3d PrincipalExtents(const Points& points)
{
  const Index n = points.cols();
  if (n < 2)
  {
    return Eigen::Vector3d::Zero();
  }
  const Eigen::Vector3d mean = points.rowwise().mean();
  const Eigen::Matrix3Xd centred = points.colwise() - mean;
  const Eigen::Matrix3d cov = centred * centred.transpose() / static_cast<double>(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ascending = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return ascending.reverse();
}

Points GatherPoints(const Points& points, const PointMap& map)
{
  Points out(3, map.Size());
  for (Index j = 0; j < map.Size(); ++j)
  {
    out.col(j) = points.col(map.Source[j]);
  }
  return out;
}

Normals GatherColumns(const Normals& perInput, const PointMap& map)
{
  return GatherPoints(perInput, map);
}

Normals ExpandColumns(const Normals& perDistinct, const PointMap& map)
{
  Normals out(3, map.InputSize());
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    out.col(i) = perDistinct.col(map.Target[i]);
  }
  return out;
}

Eigen::MatrixXd ExpandRows(const Eigen::MatrixXd& perDistinct, const PointMap& map)
{
  Eigen::MatrixXd out(map.InputSize(), perDistinct.cols());
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    out.row(i) = perDistinct.row(map.Target[i]);
  }
  return out;
}

std::vector<unsigned char> ExpandValues(
  const std::vector<unsigned char>& perDistinct, const PointMap& map)
{
  std::vector<unsigned char> out(map.Target.size());
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    out[i] = perDistinct[map.Target[i]];
  }
  return out;
}

std::vector<double> ExpandArea(const std::vector<double>& perDistinct, const PointMap& map)
{
  std::vector<double> out(map.Target.size());
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    out[i] = map.Share[i] * perDistinct[map.Target[i]];
  }
  return out;
}

std::vector<double> SumArea(const std::vector<double>& perInput, const PointMap& map)
{
  std::vector<double> out(static_cast<std::size_t>(map.Size()), 0.0);
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    out[map.Target[i]] += perInput[i];
  }
  return out;
}

Eigen::MatrixXd ReduceRows(const Eigen::MatrixXd& perInput, const PointMap& map)
{
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(map.Size(), perInput.cols());
  for (Index i = 0; i < map.InputSize(); ++i)
  {
    if (map.Share[i] > 0.0)
    {
      out.row(map.Target[i]) += map.Share[i] * perInput.row(i);
    }
  }
  return out;
}

MergedCloud::MergedCloud(const Points& points, Index numberOfNeighbors, ParallelFor pfor,
  double tolerance, bool detachOutliers)
  : NumberOfNeighbors(numberOfNeighbors)
  , Schedule(std::move(pfor))
  , Tolerance(tolerance)
{
  // Exact copies first, so that the local spacing that scales the tolerance is not shrunk by them.
  this->Map = ExactDuplicates(points);
  this->Rebuild(GatherPoints(points, this->Map));
  if (this->Cancelled())
  {
    return;
  }
  // Most clouds have no such pair: looked for in parallel before grouping serially.
  const PointMap near =
    HasNearDuplicates(this->Distinct->GetGraph(), this->Distinct->GetSpacing(), tolerance,
      this->Schedule)
    ? NearDuplicates(this->Distinct->GetGraph(), this->Distinct->GetSpacing(), tolerance)
    : PointMap();
  if (near.Size() > 0 && !near.IsIdentity())
  {
    this->Map = Compose(this->Map, near);
    this->Rebuild(GatherPoints(points, this->Map));
  }
  for (Index i = 0; i < this->Map.InputSize(); ++i)
  {
    if (this->Map.Source[this->Map.Target[i]] != i)
    {
      ++this->Summary.Coincident;
      if (this->Summary.FirstCoincident < 0)
      {
        this->Summary.FirstCoincident = i;
      }
    }
  }
  if (detachOutliers)
  {
    const KnnGraph& graph = this->Distinct->GetGraph();
    const std::vector<Index> isolated = IsolatedOutliers(graph, this->Schedule);
    const std::vector<Index> background =
      BackgroundOutliers(graph, this->GetNeighborhoods(), this->Schedule);
    std::vector<Index> outliers;
    std::set_union(isolated.begin(), isolated.end(), background.begin(), background.end(),
      std::back_inserter(outliers));
    if (2 * static_cast<Index>(outliers.size()) <= this->Map.Size())
    {
      // Counted as isolated when both tests catch a point; first indices are input indices.
      const Index before = this->Summary.Outliers;
      std::vector<Index> only;
      std::set_difference(background.begin(), background.end(), isolated.begin(), isolated.end(),
        std::back_inserter(only));
      for (const Index j : only)
      {
        const Index input = this->Map.Source[j];
        this->Summary.FirstBackground =
          this->Summary.FirstBackground < 0 ? input : std::min(this->Summary.FirstBackground, input);
      }
      for (const Index j : isolated)
      {
        const Index input = this->Map.Source[j];
        this->Summary.FirstOutlier =
          this->Summary.FirstOutlier < 0 ? input : std::min(this->Summary.FirstOutlier, input);
      }
      Index unused = -1;
      if (this->Detach(outliers, this->Summary.Outliers, unused))
      {
        this->Summary.Background = static_cast<Index>(only.size());
        this->Summary.Outliers = before + static_cast<Index>(isolated.size());
        if (!only.empty())
        {
          this->DetachNearBackground();
        }
      }
      else
      {
        this->Summary.FirstBackground = this->Summary.FirstOutlier = -1;
      }
    }
  }
}

void MergedCloud::DetachNearBackground()
{
  // Background points within about two reaches of the surface have neighbours that mix surface
  // and background, whose plane tilts towards them. Once the farther background is gone, their
  // neighbours are the surface's and the same test finds them; again while a round finds some.
  // A cloud whose first round found no background (clean or noisy surfaces) never gets here.
  for (int round = 1; round < BackgroundRounds && !this->Cancelled(); ++round)
  {
    const std::vector<Index> more =
      BackgroundOutliers(this->Distinct->GetGraph(), this->GetNeighborhoods(), this->Schedule,
        NearBackgroundOffPlaneFactor, &this->DistinctPoints);
    const Index detached = this->Summary.Outliers + this->Summary.Background;
    if (more.empty() || 2 * (detached + static_cast<Index>(more.size())) > this->Map.InputSize() ||
      !this->Detach(more, this->Summary.Background, this->Summary.FirstBackground))
    {
      return;
    }
  }
}

MergedCloud::~MergedCloud() = default;

bool MergedCloud::Cancelled() const
{
  // The schedule reports a cancellation by returning false, even for an empty kernel.
  return !this->Schedule(1, [](Index, Index) {});
}

bool MergedCloud::DetachDegenerate(const std::vector<Index>& points)
{
  return this->Detach(points, this->Summary.Degenerate, this->Summary.FirstDegenerate);
}

bool MergedCloud::Detach(const std::vector<Index>& points, Index& count, Index& first)
{
  const Index m = this->Map.Size();
  const Index detached = static_cast<Index>(points.size());
  if (detached == 0 || m - detached < 4)
  {
    return false;
  }
  std::vector<unsigned char> gone(static_cast<std::size_t>(m), 0);
  for (const Index j : points)
  {
    gone[j] = 1;
  }
  // The map from the current distinct points to the kept ones; the detached take the nearest.
  PointMap step;
  step.Target.assign(static_cast<std::size_t>(m), -1);
  step.Share.assign(static_cast<std::size_t>(m), 0.0);
  for (Index j = 0; j < m; ++j)
  {
    if (!gone[j])
    {
      step.Target[j] = step.Size();
      step.Share[j] = 1.0;
      step.Source.push_back(j);
    }
  }
  const Points lost = [&]
  {
    Points p(3, detached);
    for (Index k = 0; k < detached; ++k)
    {
      p.col(k) = this->DistinctPoints.col(points[k]);
    }
    return p;
  }();
  this->Rebuild(GatherPoints(this->DistinctPoints, step));
  std::vector<Index> ids;
  std::vector<double> d2;
  for (Index k = 0; k < detached; ++k)
  {
    this->Distinct->GetSearch().Nearest(lost.col(k), 1, ids, d2);
    step.Target[points[k]] = ids.at(0);
  }
  for (Index k = 0; k < detached; ++k)
  {
    const Index input = this->Map.Source[points[k]];
    first = first < 0 ? input : std::min(first, input);
  }
  count += detached;
  this->Map = Compose(this->Map, step);
  return true;
}

const std::vector<Neighborhood>& MergedCloud::GetNeighborhoods()
{
  if (this->Shapes.empty())
  {
    this->Shapes = Neighborhoods(this->DistinctPoints, this->Distinct->GetGraph(), this->Schedule);
  }
  return this->Shapes;
}

void MergedCloud::Rebuild(Points points)
{
  this->Shapes.clear();
  this->Distinct.reset();
  this->DistinctPoints = std::move(points);
  this->Distinct =
    std::make_unique<Cloud>(this->DistinctPoints, this->NumberOfNeighbors, this->Schedule);
}
}
