// SPDX-License-Identifier: BSD-3-Clause
#include "lboSkeleton.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <set>

namespace lbo
{
namespace
{
// The smallest area ratio a point keeps (W_H stays below 1e4 W_H0).
constexpr double SmallestRatio = 1e-8;
// A step that shrinks the area ratio by less than 5 % after an earlier one shrank it more ends
// the contraction (kept): what is left has settled.
constexpr double ConvergedFactor = 0.95;

double Diagonal(const Points& p)
{
  if (p.cols() == 0)
  {
    return 0.0;
  }
  return (p.rowwise().maxCoeff() - p.rowwise().minCoeff()).norm();
}

// The graph of the nodes under simplification: clusters merged by union, positions the means of
// their contracted points.
class NodeGraph
{
public:
  NodeGraph(const Points& contracted, const std::vector<Index>& owner, Index count)
    : Sum(Eigen::Matrix3Xd::Zero(3, count))
    , Count(static_cast<std::size_t>(count), 0.0)
    , Adjacent(static_cast<std::size_t>(count))
    , Parent(static_cast<std::size_t>(count))
    , Alive(static_cast<std::size_t>(count), 1)
  {
    std::iota(this->Parent.begin(), this->Parent.end(), Index(0));
    for (Index p = 0; p < contracted.cols(); ++p)
    {
      const std::size_t o = static_cast<std::size_t>(owner[static_cast<std::size_t>(p)]);
      this->Sum.col(static_cast<Index>(o)) += contracted.col(p);
      this->Count[o] += 1.0;
    }
  }

  Index Size() const { return static_cast<Index>(this->Adjacent.size()); }
  bool IsAlive(Index u) const { return this->Alive[static_cast<std::size_t>(u)] != 0; }
  const std::set<Index>& Neighbors(Index u) const
  {
    return this->Adjacent[static_cast<std::size_t>(u)];
  }
  Eigen::Vector3d Position(Index u) const
  {
    return this->Sum.col(u) / this->Count[static_cast<std::size_t>(u)];
  }
  double Length(Index u, Index v) const { return (this->Position(u) - this->Position(v)).norm(); }

  void Link(Index u, Index v)
  {
    if (u != v)
    {
      this->Adjacent[static_cast<std::size_t>(u)].insert(v);
      this->Adjacent[static_cast<std::size_t>(v)].insert(u);
    }
  }

  Index Find(Index u) const
  {
    while (this->Parent[static_cast<std::size_t>(u)] != u)
    {
      u = this->Parent[static_cast<std::size_t>(u)];
    }
    return u;
  }

  /// Merges v into u.
  void Collapse(Index u, Index v)
  {
    const std::size_t a = static_cast<std::size_t>(u), b = static_cast<std::size_t>(v);
    this->Sum.col(u) += this->Sum.col(v);
    this->Count[a] += this->Count[b];
    for (const Index w : this->Adjacent[b])
    {
      auto& other = this->Adjacent[static_cast<std::size_t>(w)];
      other.erase(v);
      if (w != u)
      {
        other.insert(u);
        this->Adjacent[a].insert(w);
      }
    }
    this->Adjacent[a].erase(v);
    this->Adjacent[b].clear();
    this->Alive[b] = 0;
    this->Parent[b] = u;
  }

  /// The shortest edge that lies on a triangle, or false.
  bool ShortestTriangleEdge(Index& bestU, Index& bestV) const
  {
    double best = std::numeric_limits<double>::infinity();
    for (Index u = 0; u < this->Size(); ++u)
    {
      const auto& nu = this->Neighbors(u);
      for (const Index v : nu)
      {
        if (v <= u)
        {
          continue;
        }
        const auto& nv = this->Neighbors(v);
        const bool triangle =
          std::any_of(nu.begin(), nu.end(), [&nv](Index w) { return nv.count(w) != 0; });
        const double length = triangle ? this->Length(u, v) : best;
        if (length < best)
        {
          best = length;
          bestU = u;
          bestV = v;
        }
      }
    }
    return best < std::numeric_limits<double>::infinity();
  }

  /// The shortest edge of some cycle shorter than `limit`, or false: for every edge (u, v), the
  /// shortest path from u to v without it (Dijkstra, cut at the limit).
  bool ShortLoopEdge(double limit, Index& bestU, Index& bestV) const
  {
    std::vector<double> distance(
      static_cast<std::size_t>(this->Size()), std::numeric_limits<double>::infinity());
    std::vector<Index> previous(static_cast<std::size_t>(this->Size()), -1);
    std::vector<Index> touched;
    for (Index u = 0; u < this->Size(); ++u)
    {
      for (const Index v : this->Neighbors(u))
      {
        if (v <= u)
        {
          continue;
        }
        const double direct = this->Length(u, v);
        const double bound = limit - direct;
        for (const Index t : touched)
        {
          distance[static_cast<std::size_t>(t)] = std::numeric_limits<double>::infinity();
          previous[static_cast<std::size_t>(t)] = -1;
        }
        touched.clear();
        using Item = std::pair<double, Index>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
        distance[static_cast<std::size_t>(u)] = 0.0;
        touched.push_back(u);
        queue.emplace(0.0, u);
        bool found = false;
        while (!queue.empty())
        {
          const auto [d, w] = queue.top();
          queue.pop();
          if (d > distance[static_cast<std::size_t>(w)])
          {
            continue;
          }
          if (w == v)
          {
            found = true;
            break;
          }
          for (const Index x : this->Neighbors(w))
          {
            if (w == u && x == v)
            {
              continue; // the edge itself
            }
            const double e = d + this->Length(w, x);
            if (e < bound && e < distance[static_cast<std::size_t>(x)])
            {
              if (distance[static_cast<std::size_t>(x)] == std::numeric_limits<double>::infinity())
              {
                touched.push_back(x);
              }
              distance[static_cast<std::size_t>(x)] = e;
              previous[static_cast<std::size_t>(x)] = w;
              queue.emplace(e, x);
            }
          }
        }
        if (!found)
        {
          continue;
        }
        double best = direct;
        bestU = u;
        bestV = v;
        for (Index w = v; w != u; w = previous[static_cast<std::size_t>(w)])
        {
          const Index p = previous[static_cast<std::size_t>(w)];
          const double length = this->Length(p, w);
          if (length < best)
          {
            best = length;
            bestU = p;
            bestV = w;
          }
        }
        return true;
      }
    }
    return false;
  }

private:
  Eigen::Matrix3Xd Sum;
  std::vector<double> Count;
  std::vector<std::set<Index>> Adjacent;
  std::vector<Index> Parent;
  std::vector<unsigned char> Alive;
};
}

namespace
{
// The local area of the file comment and the thinness sqrt(l_2 / l_1) of the same covariance
// (l_1 >= l_2 its two largest eigenvalues), per column of `points`.
void LocalShape(const Points& points, const SparseMatrix& stiffness, std::vector<double>& area,
  std::vector<double>* thinness)
{
  area.assign(static_cast<std::size_t>(points.cols()), 0.0);
  if (thinness)
  {
    thinness->assign(static_cast<std::size_t>(points.cols()), 1.0);
  }
  for (Index p = 0; p < points.cols(); ++p)
  {
    Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
    int count = 0;
    for (SparseMatrix::InnerIterator it(stiffness, p); it; ++it)
    {
      if (it.row() != p)
      {
        const Eigen::Vector3d d = points.col(it.row()) - points.col(p);
        moment += d * d.transpose();
        ++count;
      }
    }
    if (count > 0)
    {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
      eigen.computeDirect(moment / count, Eigen::EigenvaluesOnly);
      const Eigen::Vector3d values = eigen.eigenvalues(); // ascending
      area[static_cast<std::size_t>(p)] = std::sqrt(std::max(0.0, values[1] * values[2]));
      if (thinness && values[2] > 0.0)
      {
        (*thinness)[static_cast<std::size_t>(p)] = std::sqrt(std::max(0.0, values[1] / values[2]));
      }
    }
  }
}
}

std::vector<double> LocalArea(const Points& points, const SparseMatrix& stiffness)
{
  std::vector<double> area;
  LocalShape(points, stiffness, area, nullptr);
  return area;
}

Status Contract(const Points& points, const SparseMatrix& stiffness,
  const std::vector<double>& area, const ContractionOptions& options, ContractionResult& result,
  const StepFunction& step)
{
  const Index n = points.cols();
  result = ContractionResult();
  result.Contracted = points;
  if (n == 0)
  {
    return Status::Success();
  }
  double meanArea = 0.0;
  for (const double a : area)
  {
    meanArea += a;
  }
  const double totalArea = meanArea;
  meanArea /= static_cast<double>(n);
  if (!(meanArea > 0.0) || !std::isfinite(meanArea))
  {
    return Status::Failure(
      "the area elements sum to " + std::to_string(totalArea) + ", not a positive number");
  }
  const SparseMatrix s2 = SparseMatrix(stiffness * stiffness).pruned();
  double wl = options.ContractionWeight * Diagonal(points) / std::sqrt(meanArea);
  const std::vector<double> initial = LocalArea(points, stiffness);
  std::vector<double> attraction2(
    static_cast<std::size_t>(n), options.AttractionWeight * options.AttractionWeight);
  Eigen::MatrixXd x = points.transpose();
  // Per point, W_H^2 / (W_H0^2 a^0 / a^t): 1 until its neighbourhood is thin, then s_L^2 more at
  // every step, so that W_L / W_H stays where it was when the point reached the curve.
  std::vector<double> held(static_cast<std::size_t>(n), 1.0);
  const double growth2 = options.ContractionGrowth * options.ContractionGrowth;
  bool spedUp = false; // whether a step shrank the area ratio by StallRatio or more
  bool shrinking = false; // whether a step shrank it by more than ConvergedFactor
  for (int iteration = 0; iteration < options.MaximumIterations; ++iteration)
  {
    SpdSolver solver;
    solver.Coordinates = &points; // the graph stays, so the first positions order it
    const Status factored = solver.Compute(MassPlusStiffness(s2, attraction2, 1.0, wl * wl));
    if (!factored.Ok)
    {
      return Status::Failure(
        "contraction step " + std::to_string(iteration + 1) + ": " + factored.Message);
    }
    const Eigen::Map<const Eigen::VectorXd> w2(attraction2.data(), n);
    x = solver.Solve(w2.asDiagonal() * x);
    if (!x.allFinite())
    {
      return Status::Failure(
        "contraction step " + std::to_string(iteration + 1) + " gave non-finite positions");
    }
    const Points moved = x.transpose();
    std::vector<double> now, thinness;
    LocalShape(moved, stiffness, now, &thinness);
    double shrunk = 0.0;
    std::vector<double> next(attraction2.size()), nextHeld = held;
    for (Index p = 0; p < n; ++p)
    {
      const std::size_t i = static_cast<std::size_t>(p);
      const double ratio = initial[i] > 0.0 ? std::max(SmallestRatio, now[i] / initial[i]) : 1.0;
      shrunk += area[i] * ratio;
      if (nextHeld[i] > 1.0 || thinness[i] < options.ThinRatio)
      {
        nextHeld[i] *= growth2;
      }
      next[i] = options.AttractionWeight * options.AttractionWeight / ratio * nextHeld[i];
    }
    shrunk /= totalArea;
    // The factor of this step: a stall slows down after the shrinking sped up.
    const double factor = shrunk / (result.AreaRatio.empty() ? 1.0 : result.AreaRatio.back());
    if (spedUp && factor > options.StallRatio)
    {
      result.Stalled = true; // this step only shortens the curve: undone
      break;
    }
    spedUp = spedUp || factor <= options.StallRatio;
    const bool converged = shrinking && factor > ConvergedFactor;
    shrinking = shrinking || factor <= ConvergedFactor;
    result.Contracted = moved;
    ++result.Iterations;
    result.AreaRatio.push_back(shrunk);
    attraction2.swap(next);
    held.swap(nextHeld);
    if (shrunk < options.AreaRatio || converged || (step && !step(result.Iterations)))
    {
      result.Converged = converged;
      break;
    }
    wl *= options.ContractionGrowth;
  }
  return Status::Success();
}

CurveSkeleton BuildCurveSkeleton(
  const Points& contracted, const SparseMatrix& stiffness, const SkeletonOptions& options)
{
  CurveSkeleton skeleton;
  const Index n = contracted.cols();
  if (n == 0)
  {
    skeleton.Nodes.resize(3, 0);
    return skeleton;
  }
  // Farthest-point cover.
  std::vector<double> distance(
    static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<Index> owner(static_cast<std::size_t>(n), 0);
  Index count = 0;
  for (Index centre = 0;;)
  {
    const Eigen::Vector3d c = contracted.col(centre);
    for (Index p = 0; p < n; ++p)
    {
      const double d = (contracted.col(p) - c).norm();
      if (d < distance[static_cast<std::size_t>(p)])
      {
        distance[static_cast<std::size_t>(p)] = d;
        owner[static_cast<std::size_t>(p)] = count;
      }
    }
    ++count;
    const auto farthest = std::max_element(distance.begin(), distance.end());
    if (!(*farthest > options.SampleRadius))
    {
      break;
    }
    centre = static_cast<Index>(farthest - distance.begin());
  }
  NodeGraph graph(contracted, owner, count);
  for (Index p = 0; p < n; ++p)
  {
    for (SparseMatrix::InnerIterator it(stiffness, p); it; ++it)
    {
      graph.Link(owner[static_cast<std::size_t>(p)], owner[static_cast<std::size_t>(it.row())]);
    }
  }
  // Simplification: triangles first, then the short loops (each collapse may make triangles).
  const double loopLimit = options.LoopLength * options.SampleRadius;
  for (;;)
  {
    Index u = -1, v = -1;
    if (graph.ShortestTriangleEdge(u, v) ||
      (loopLimit > 0.0 && graph.ShortLoopEdge(loopLimit, u, v)))
    {
      graph.Collapse(u, v);
      continue;
    }
    break;
  }
  std::vector<Index> number(static_cast<std::size_t>(count), -1);
  Index nodes = 0;
  for (Index u = 0; u < count; ++u)
  {
    if (graph.IsAlive(u))
    {
      number[static_cast<std::size_t>(u)] = nodes++;
    }
  }
  skeleton.Nodes.resize(3, nodes);
  for (Index u = 0; u < count; ++u)
  {
    if (graph.IsAlive(u))
    {
      const Index a = number[static_cast<std::size_t>(u)];
      skeleton.Nodes.col(a) = graph.Position(u);
      for (const Index v : graph.Neighbors(u))
      {
        const Index b = number[static_cast<std::size_t>(v)];
        if (a < b)
        {
          skeleton.Edges.emplace_back(a, b);
        }
      }
    }
  }
  std::sort(skeleton.Edges.begin(), skeleton.Edges.end());
  skeleton.NodeOfPoint.resize(static_cast<std::size_t>(n));
  for (Index p = 0; p < n; ++p)
  {
    skeleton.NodeOfPoint[static_cast<std::size_t>(p)] =
      number[static_cast<std::size_t>(graph.Find(owner[static_cast<std::size_t>(p)]))];
  }
  return skeleton;
}

SkeletonTopology Topology(const CurveSkeleton& skeleton)
{
  SkeletonTopology t;
  const Index v = skeleton.Nodes.cols();
  std::vector<std::vector<Index>> adjacent(static_cast<std::size_t>(v));
  for (const auto& [a, b] : skeleton.Edges)
  {
    adjacent[static_cast<std::size_t>(a)].push_back(b);
    adjacent[static_cast<std::size_t>(b)].push_back(a);
  }
  std::vector<unsigned char> seen(static_cast<std::size_t>(v), 0);
  Index ends = 0;
  for (Index u = 0; u < v; ++u)
  {
    const Index degree = static_cast<Index>(adjacent[static_cast<std::size_t>(u)].size());
    t.Endpoints += degree == 1;
    t.Junctions += degree >= 3;
    ends += degree != 2 ? degree : 0;
    if (!seen[static_cast<std::size_t>(u)])
    {
      ++t.Components;
      std::vector<Index> stack{ u };
      seen[static_cast<std::size_t>(u)] = 1;
      while (!stack.empty())
      {
        const Index w = stack.back();
        stack.pop_back();
        for (const Index x : adjacent[static_cast<std::size_t>(w)])
        {
          if (!seen[static_cast<std::size_t>(x)])
          {
            seen[static_cast<std::size_t>(x)] = 1;
            stack.push_back(x);
          }
        }
      }
    }
  }
  t.Loops = static_cast<Index>(skeleton.Edges.size()) - v + t.Components;
  t.Branches = ends / 2;
  return t;
}
}
