// SPDX-License-Identifier: BSD-3-Clause
#include "lboNormals.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace lbo
{
namespace
{
// The least-variance direction of sum_j w_j (q_j - o)(q_j - o)^T over p and its neighbours.
template <class Weight>
Eigen::Vector3d FitNormal(const Points& points, Index i, const Index* row, Index k,
  const Eigen::Vector3d& origin, Weight&& weight, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& solver)
{
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (Index j = -1; j < k; ++j)
  {
    const Eigen::Vector3d d = points.col(j < 0 ? i : row[j]) - origin;
    cov.noalias() += weight(d) * (d * d.transpose());
  }
  solver.compute(cov);
  return solver.eigenvectors().col(0);
}
}

Normals EstimateNormals(const Points& points, const KnnGraph& graph,
  const std::vector<double>& spacing, const NormalOptions& options, const ParallelFor& pfor)
{
  const Index n = points.cols();
  Normals normals(3, n);
  const Eigen::Vector3d center = options.Center ? *options.Center
    : n > 0                                     ? Eigen::Vector3d(points.rowwise().mean())
                                                : Eigen::Vector3d::Zero();
  pfor(n, [&](Index begin, Index end) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    for (Index i = begin; i < end; ++i)
    {
      const Index* row = graph.Row(i);
      // The PCA plane of p and its `count` nearest neighbours, about their centroid.
      const auto plane = [&](Index count) {
        Eigen::Vector3d mean = points.col(i);
        for (Index j = 0; j < count; ++j)
        {
          mean += points.col(row[j]);
        }
        mean /= static_cast<double>(count + 1);
        return FitNormal(points, i, row, count, mean, [](const Eigen::Vector3d&) { return 1.0; }, solver);
      };
      // The refinement starts from the plane of the nearest few neighbours, which lie on p's
      // own side of a nearby crease more often than all k do; plain PCA uses all k, unless they
      // hold two sheets (TwoSheetAngle), where the nearest few lie on p's own sheet.
      const Index few = std::min<Index>(graph.K, NearSheetNeighbors);
      Eigen::Vector3d normal = plane(options.RobustIterations > 0 ? few : graph.K);
      if (options.RobustIterations == 0 && graph.K > NearSheetNeighbors)
      {
        const Eigen::Vector3d nearNormal = plane(NearSheetNeighbors);
        if (std::abs(nearNormal.dot(normal)) < CosTwoSheetAngle)
        {
          normal = nearNormal;
        }
      }
      const double sigma2 = std::pow(options.RobustScale * spacing[i], 2);
      for (int it = 0; it < options.RobustIterations && sigma2 > 0.0; ++it)
      {
        const Eigen::Vector3d previous = normal;
        const auto weight = [&](const Eigen::Vector3d& d) {
          const double r = d.dot(previous);
          return std::exp(-r * r / sigma2);
        };
        // Weights from the distance to p's current plane; the fit through their weighted centroid.
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        double total = 0.0;
        for (Index j = -1; j < graph.K; ++j)
        {
          const Eigen::Vector3d q = points.col(j < 0 ? i : row[j]);
          const double w = weight(q - points.col(i));
          centroid += w * q;
          total += w;
        }
        centroid /= total;
        const Eigen::Vector3d p = points.col(i);
        normal = FitNormal(points, i, row, graph.K, centroid,
          [&](const Eigen::Vector3d& d) { return weight(d + centroid - p); }, solver);
        // Keep the previous normal if the weighted samples have collapsed onto a line (a row
        // of points along a boundary or a crease): no plane is defined by them.
        if (solver.eigenvalues()(1) < 1e-2 * solver.eigenvalues()(2))
        {
          normal = previous;
          break;
        }
        if (normal.dot(previous) < 0.0)
        {
          normal = -normal;
        }
        if ((normal - previous).norm() < 1e-13)
        {
          break;
        }
      }
      if (options.Orientation == NormalOrientation::Centroid && normal.dot(points.col(i) - center) < 0.0)
      {
        normal = -normal;
      }
      normals.col(i) = normal;
    }
  });
  if (options.Orientation == NormalOrientation::Consistent)
  {
    OrientConsistently(points, graph, normals);
  }
  return normals;
}

namespace
{
// The normal at q that the circle through p and q tangent to p's plane has: n_p reflected in the
// bisector plane of p and q. It equals n_p on a flat sheet, follows a sharp bend (the rim of a
// thin part, where n turns by 180 degrees within a spacing or two), and says what the normal of
// a point just across a thin part is (the opposite of n_p).
Eigen::Vector3d Transported(const Points& points, const Normals& normals, Index from, Index to)
{
  const Eigen::Vector3d v = points.col(to) - points.col(from);
  const double length2 = v.squaredNorm();
  const Eigen::Vector3d n = normals.col(from);
  return length2 > 0.0 ? Eigen::Vector3d(n - (2.0 * n.dot(v) / length2) * v) : n;
}
}

void OrientConsistently(const Points& points, const KnnGraph& graph, Normals& normals)
{
  const Index n = points.cols();
  const std::vector<double> spacing = LocalSpacing(graph);
  const std::vector<double> tolerance = SheetTolerance(points, graph, normals, spacing);
  // The tree runs over the 10 nearest neighbours of each point (and the reverse edges): enough
  // to connect a sampled surface, and a third of the heap work of all k = 20.
  const Index k = std::min<Index>(graph.K, 10);
  // The symmetrised k-NN graph: the graph's rows plus, by counting sort, its reverse edges.
  std::vector<Index> reverseOffsets(static_cast<std::size_t>(n) + 1, 0);
  for (Index i = 0; i < n; ++i)
  {
    for (Index e = 0; e < k; ++e)
    {
      ++reverseOffsets[graph.Row(i)[e] + 1];
    }
  }
  for (Index i = 0; i < n; ++i)
  {
    reverseOffsets[i + 1] += reverseOffsets[i];
  }
  std::vector<Index> reverse(static_cast<std::size_t>(reverseOffsets[n]));
  {
    std::vector<Index> fill(reverseOffsets.begin(), reverseOffsets.end() - 1);
    for (Index i = 0; i < n; ++i)
    {
      for (Index e = 0; e < k; ++e)
      {
        reverse[fill[graph.Row(i)[e]]++] = i;
      }
    }
  }
  // Seeds: the points in order of decreasing z, so each component starts from its highest point.
  std::vector<Index> order(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
  {
    order[i] = i;
  }
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return points(2, a) > points(2, b); });
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  std::vector<float> best(static_cast<std::size_t>(n), 2.0f); // cheapest known edge into each point
  // Prim's algorithm: (cost, point, parent), cheapest first; ties by index for determinism.
  using Item = std::tuple<float, Index, Index>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (const Index seed : order)
  {
    if (done[seed])
    {
      continue;
    }
    if (normals(2, seed) < 0.0)
    {
      normals.col(seed) = -normals.col(seed);
    }
    heap.emplace(0.0, seed, seed);
    while (!heap.empty())
    {
      // (No structured binding: lambdas below capture i, which C++17 does not allow for bindings.)
      const Index i = std::get<1>(heap.top());
      const Index parent = std::get<2>(heap.top());
      heap.pop();
      if (done[i])
      {
        continue;
      }
      done[i] = 1;
      if (normals.col(i).dot(Transported(points, normals, parent, i)) < 0.0)
      {
        normals.col(i) = -normals.col(i);
      }
      const auto visit = [&](Index j) {
        // An edge to the other side of a thin part or a gap does not carry the orientation.
        const Eigen::Vector3d v = points.col(j) - points.col(i);
        if (!OnSameSheet(v, normals.col(i), normals.col(j), tolerance[i]) ||
          !OnSameSheet(-v, normals.col(j), normals.col(i), tolerance[j]))
        {
          return;
        }
        const float cost =
          static_cast<float>(1.0 - std::abs(normals.col(j).dot(Transported(points, normals, i, j))));
        if (!done[j] && cost < best[j])
        {
          best[j] = cost;
          heap.emplace(cost, j, i);
        }
      };
      for (Index e = 0; e < k; ++e)
      {
        visit(graph.Row(i)[e]);
      }
      for (Index e = reverseOffsets[i]; e < reverseOffsets[i + 1]; ++e)
      {
        visit(reverse[e]);
      }
    }
  }
}
}
