// SPDX-License-Identifier: BSD-3-Clause
#include "lboOrdering.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lbo
{
namespace
{
// The symmetric graph of the off-diagonal entries of the lower triangle, in compressed rows.
struct Graph
{
  std::vector<Index> Start;
  std::vector<int> Adjacent;
};

Graph LowerGraph(const SparseMatrix& m)
{
  const Index n = m.cols();
  Graph g;
  g.Start.assign(static_cast<size_t>(n) + 1, 0);
  for (Index j = 0; j < n; ++j)
  {
    for (SparseMatrix::InnerIterator it(m, j); it; ++it)
    {
      if (it.row() > j)
      {
        ++g.Start[it.row() + 1];
        ++g.Start[j + 1];
      }
    }
  }
  for (Index i = 0; i < n; ++i)
  {
    g.Start[i + 1] += g.Start[i];
  }
  std::vector<Index> at(g.Start.begin(), g.Start.end() - 1);
  g.Adjacent.resize(static_cast<size_t>(g.Start[n]));
  for (Index j = 0; j < n; ++j)
  {
    for (SparseMatrix::InnerIterator it(m, j); it; ++it)
    {
      if (it.row() > j)
      {
        g.Adjacent[at[it.row()]++] = static_cast<int>(j);
        g.Adjacent[at[j]++] = static_cast<int>(it.row());
      }
    }
  }
  return g;
}

class Dissector
{
public:
  Dissector(const Points& points, const Graph& graph, Index leafSize, Dissection& out)
    : G(graph)
    , Leaf(std::max<Index>(1, leafSize))
    , Out(out)
  {
    const Index n = points.cols();
    this->Tag.assign(static_cast<size_t>(n), -1);
    this->Local.assign(static_cast<size_t>(n), -1);
    this->Work.resize(static_cast<size_t>(n));
    for (Index i = 0; i < n; ++i)
    {
      // The longest edge of every row (a little more, against rounding): a row farther than it
      // from a cutting plane has no edge across the plane.
      Item& item = this->Work[i];
      item.X[0] = points(0, i);
      item.X[1] = points(1, i);
      item.X[2] = points(2, i);
      double longest = 0.0;
      for (Index e = graph.Start[i]; e < graph.Start[i + 1]; ++e)
      {
        longest = std::max(longest, (points.col(graph.Adjacent[e]) - points.col(i)).norm());
      }
      item.Reach = longest * (1.0 + 1e-9);
      item.Row = static_cast<int>(i);
    }
    out.Part.assign(static_cast<size_t>(n), -1);
    out.Permutation.clear();
    out.Permutation.reserve(static_cast<size_t>(n));
  }

  void Run() { this->Split(0, static_cast<Index>(this->Work.size())); }

private:
  const Graph& G;
  const Index Leaf;
  Dissection& Out;
  std::vector<int> Tag; // the side of a row in the current split
  int Stamp = 0;
  // The rows being split, with their coordinates and reach, so that the passes over a set read
  // memory in order.
  struct Item
  {
    double X[3];
    double Reach;
    int Row;
  };
  std::vector<Item> Work;
  std::vector<int> Local; // a boundary row's number among the boundary rows

  // The rows as one part, ascending.
  void Emit(std::vector<int>& rows, bool separator)
  {
    if (rows.empty())
    {
      return;
    }
    std::sort(rows.begin(), rows.end());
    const int part = static_cast<int>(this->Out.Parts++);
    this->Out.IsSeparator.push_back(separator ? 1 : 0);
    for (const int r : rows)
    {
      this->Out.Part[r] = part;
      this->Out.Permutation.push_back(r);
    }
    if (separator)
    {
      this->Out.Separators += static_cast<Index>(rows.size());
    }
  }

  void EmitRange(Index begin, Index end)
  {
    this->Out.LargestLeaf = std::max(this->Out.LargestLeaf, end - begin);
    std::vector<int> rows(static_cast<size_t>(end - begin));
    for (Index k = begin; k < end; ++k)
    {
      rows[k - begin] = this->Work[k].Row;
    }
    this->Emit(rows, false);
  }

  // The rows of Work[begin, end) with an edge to a row tagged `other`; `ahead` is +1 when the
  // other side lies at larger coordinates along `axis`, -1 when at smaller ones.
  std::vector<int> Boundary(
    Index begin, Index end, int other, int axis, double cut, double ahead) const
  {
    std::vector<int> rows;
    for (Index k = begin; k < end; ++k)
    {
      const Item& item = this->Work[k];
      const int v = item.Row;
      if (ahead * (cut - item.X[axis]) > item.Reach)
      {
        continue;
      }
      for (Index e = this->G.Start[v]; e < this->G.Start[v + 1]; ++e)
      {
        if (this->Tag[this->G.Adjacent[e]] == other)
        {
          rows.push_back(v);
          break;
        }
      }
    }
    return rows;
  }

  // A minimum vertex cover of the edges between the boundary rows `a` (tagged `left`) and `b`
  // (tagged `right`), by Koenig's theorem from a maximum matching (augmenting paths, Kuhn): the
  // rows of `a` not reached by alternating paths from unmatched rows of `a`, and the rows of `b`
  // reached. Never larger than the smaller of `a` and `b`.
  std::vector<int> MinimumCover(const std::vector<int>& a, const std::vector<int>& b, int right)
  {
    for (size_t k = 0; k < b.size(); ++k)
    {
      this->Local[b[k]] = static_cast<int>(k);
    }
    // The edges from every row of `a` to rows of `b`, as local numbers.
    std::vector<Index> start(a.size() + 1, 0);
    std::vector<int> to;
    for (size_t k = 0; k < a.size(); ++k)
    {
      const int v = a[k];
      for (Index e = this->G.Start[v]; e < this->G.Start[v + 1]; ++e)
      {
        const int u = this->G.Adjacent[e];
        if (this->Tag[u] == right)
        {
          to.push_back(this->Local[u]);
        }
      }
      start[k + 1] = static_cast<Index>(to.size());
    }
    std::vector<int> mateA(a.size(), -1);
    std::vector<int> mateB(b.size(), -1);
    std::vector<int> seen(b.size(), -1);
    // Iterative depth-first search for an augmenting path from row `root` of `a`.
    std::vector<std::pair<int, Index>> stack;
    const auto augment = [&](int root)
    {
      stack.assign(1, { root, start[root] });
      while (!stack.empty())
      {
        auto& [x, e] = stack.back();
        if (e == start[x + 1])
        {
          stack.pop_back();
          continue;
        }
        const int y = to[e++];
        if (seen[y] == root)
        {
          continue;
        }
        seen[y] = root;
        if (mateB[y] < 0)
        {
          // Flip the path: every row of `a` on the stack takes the row of `b` it reached.
          int free = y;
          for (auto it = stack.rbegin(); it != stack.rend(); ++it)
          {
            const int previous = mateA[it->first];
            mateA[it->first] = free;
            mateB[free] = it->first;
            free = previous;
          }
          return;
        }
        stack.push_back({ mateB[y], start[mateB[y]] });
      }
    };
    for (size_t k = 0; k < a.size(); ++k)
    {
      augment(static_cast<int>(k));
    }
    // Alternating paths from the unmatched rows of `a`.
    std::vector<char> reachedA(a.size(), 0);
    std::vector<char> reachedB(b.size(), 0);
    std::vector<int> queue;
    for (size_t k = 0; k < a.size(); ++k)
    {
      if (mateA[k] < 0)
      {
        reachedA[k] = 1;
        queue.push_back(static_cast<int>(k));
      }
    }
    for (size_t q = 0; q < queue.size(); ++q)
    {
      const int x = queue[q];
      for (Index e = start[x]; e < start[x + 1]; ++e)
      {
        const int y = to[e];
        if (!reachedB[y] && mateA[x] != y)
        {
          reachedB[y] = 1;
          if (mateB[y] >= 0 && !reachedA[mateB[y]])
          {
            reachedA[mateB[y]] = 1;
            queue.push_back(mateB[y]);
          }
        }
      }
    }
    std::vector<int> cover;
    for (size_t k = 0; k < a.size(); ++k)
    {
      if (!reachedA[k])
      {
        cover.push_back(a[k]);
      }
    }
    for (size_t k = 0; k < b.size(); ++k)
    {
      if (reachedB[k])
      {
        cover.push_back(b[k]);
      }
    }
    return cover;
  }

  void Split(Index begin, Index end)
  {
    const Index size = end - begin;
    if (size <= this->Leaf)
    {
      this->EmitRange(begin, end);
      return;
    }
    Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d high = -low;
    for (Index k = begin; k < end; ++k)
    {
      const Eigen::Map<const Eigen::Vector3d> x(this->Work[k].X);
      low = low.cwiseMin(x);
      high = high.cwiseMax(x);
    }
    int axis = 0;
    (high - low).maxCoeff(&axis);
    const auto before = [axis](const Item& a, const Item& b)
    { return a.X[axis] < b.X[axis] || (a.X[axis] == b.X[axis] && a.Row < b.Row); };
    const Index mid = begin + size / 2;
    std::nth_element(
      this->Work.begin() + begin, this->Work.begin() + mid, this->Work.begin() + end, before);
    const double cut = this->Work[mid].X[axis]; // every left row is at or below it, right above
    const int left = this->Stamp;
    const int right = this->Stamp + 1;
    this->Stamp += 2;
    for (Index k = begin; k < end; ++k)
    {
      this->Tag[this->Work[k].Row] = k < mid ? left : right;
    }
    std::vector<int> leftEnds = this->Boundary(begin, mid, right, axis, cut, 1.0);
    std::vector<int> rightEnds = this->Boundary(mid, end, left, axis, cut, -1.0);
    std::vector<int> separator = this->MinimumCover(leftEnds, rightEnds, right);
    if (2 * static_cast<Index>(separator.size()) >= size)
    {
      this->EmitRange(begin, end); // a plane does not separate these rows
      return;
    }
    for (const int v : separator)
    {
      this->Tag[v] = -1;
    }
    // Both halves without the separator, compacted to the front of their ranges.
    const auto compact = [this](Index from, Index to)
    {
      Index at = from;
      for (Index k = from; k < to; ++k)
      {
        if (this->Tag[this->Work[k].Row] != -1)
        {
          this->Work[at++] = this->Work[k];
        }
      }
      return at;
    };
    const Index leftEnd = compact(begin, mid);
    const Index rightEnd = compact(mid, end);
    std::vector<int> kept;
    kept.swap(separator);
    this->Split(begin, leftEnd);
    this->Split(mid, rightEnd);
    this->Emit(kept, true);
  }
};
}

Dissection CoordinateDissection(const Points& points, const SparseMatrix& matrix, Index leafSize)
{
  Dissection out;
  const Index n = matrix.cols();
  if (matrix.rows() != n || points.cols() != n || n == 0 || !points.allFinite())
  {
    return out;
  }
  const Graph graph = LowerGraph(matrix);
  Dissector(points, graph, leafSize, out).Run();
  return out;
}

bool IsPermutation(const std::vector<int>& perm, Index n)
{
  if (static_cast<Index>(perm.size()) != n)
  {
    return false;
  }
  std::vector<char> seen(static_cast<size_t>(n), 0);
  for (const int i : perm)
  {
    if (i < 0 || i >= n || seen[i])
    {
      return false;
    }
    seen[i] = 1;
  }
  return true;
}
}
