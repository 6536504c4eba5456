// SPDX-License-Identifier: BSD-3-Clause
// The ghost reach per region (vtkLaplaceBeltramiMPI.h, "Ghost reach"): each owned point's k-th
// neighbour distance bound, the far points that take their own reach, the coarse grid of the
// largest r_k per cell over all ranks (MapReach, MapCells), the fixed point that gives a cell its
// width (CellWidth), the requests those make and the exchange of the points inside them
// (Exchange), and the check that a far point's piece held what its reach assumed (FarPointsHeld).
#include "vtkLaplaceBeltramiPiece.h"

#include "vtkLaplaceBeltramiSchedule.h"

#include "lboMerge.h"
#include "lboNeighbors.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtkLaplaceBeltramiMPI
{
namespace detail
{
namespace
{
// Cells per axis at most: keys i + S (j + S k) stay below 2^51, exact in a double, so that the
// cells travel with the other values.
constexpr long long Span = 1LL << 17;
constexpr int ExchangeTag = 73901;
// A request: low x y z, high x y z, radius (0: the box; > 0: the ball of that radius about the
// box's centre, the box holding it).
constexpr int RequestSize = 7;

long long KeyOf(const int index[3])
{
  return index[0] + Span * (index[1] + Span * static_cast<long long>(index[2]));
}

void IndexOf(long long key, int index[3])
{
  index[0] = static_cast<int>(key % Span);
  index[1] = static_cast<int>((key / Span) % Span);
  index[2] = static_cast<int>(key / (Span * Span));
}

long long CellOf(const GhostRegions& g, const double x[3], int index[3])
{
  for (int d = 0; d < 3; ++d)
  {
    const double at = std::floor((x[d] - g.Origin[d]) / g.Side);
    index[d] = static_cast<int>(std::min(std::max(at, 0.0), static_cast<double>(Span - 1)));
  }
  return KeyOf(index);
}

void AddRequest(std::vector<double>& requests, const double low[3], const double high[3],
  double grow, double radius)
{
  for (int d = 0; d < 3; ++d)
  {
    requests.push_back(low[d] - grow);
  }
  for (int d = 0; d < 3; ++d)
  {
    requests.push_back(high[d] + grow);
  }
  requests.push_back(radius);
}

bool Inside(const double* request, const double x[3])
{
  double d2 = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    if (x[d] < request[d] || x[d] > request[3 + d])
    {
      return false;
    }
    const double c = 0.5 * (request[d] + request[3 + d]);
    d2 += (x[d] - c) * (x[d] - c);
  }
  return request[6] <= 0.0 || d2 <= request[6] * request[6];
}

// The points of `source` at `ids`, with all its arrays.
vtkSmartPointer<vtkPolyData> Subset(vtkPolyData* source, const std::vector<vtkIdType>& ids)
{
  auto subset = vtkSmartPointer<vtkPolyData>::New();
  const vtkIdType n = static_cast<vtkIdType>(ids.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType j = 0; j < n; ++j)
  {
    points->SetPoint(j, source->GetPoint(ids[j]));
  }
  subset->SetPoints(points);
  vtkPointData* from = source->GetPointData();
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = from->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> to = vtk::TakeSmartPointer(array->NewInstance());
    to->SetName(array->GetName());
    to->SetNumberOfComponents(array->GetNumberOfComponents());
    to->SetNumberOfTuples(n);
    for (vtkIdType j = 0; j < n; ++j)
    {
      to->SetTuple(j, ids[j], array);
    }
    subset->GetPointData()->AddArray(to);
  }
  return subset;
}

// The pieces appended, the arrays matched by name to the first piece's.
vtkSmartPointer<vtkPolyData> Append(const std::vector<vtkSmartPointer<vtkPolyData>>& parts)
{
  auto all = vtkSmartPointer<vtkPolyData>::New();
  vtkIdType total = 0;
  vtkPolyData* first = nullptr;
  for (const auto& part : parts)
  {
    total += part->GetNumberOfPoints();
    first = first || part->GetNumberOfPoints() == 0 ? first : part.Get();
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(total);
  all->SetPoints(points);
  if (!first)
  {
    return all;
  }
  vtkPointData* to = all->GetPointData();
  for (int a = 0; a < first->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = first->GetPointData()->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> joined = vtk::TakeSmartPointer(array->NewInstance());
    joined->SetName(array->GetName());
    joined->SetNumberOfComponents(array->GetNumberOfComponents());
    joined->SetNumberOfTuples(total);
    to->AddArray(joined);
  }
  vtkIdType at = 0;
  for (const auto& part : parts)
  {
    const vtkIdType n = part->GetNumberOfPoints();
    for (vtkIdType j = 0; j < n; ++j)
    {
      points->SetPoint(at + j, part->GetPoint(j));
    }
    for (int a = 0; a < to->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* joined = to->GetAbstractArray(a);
      vtkAbstractArray* from = part->GetPointData()->GetAbstractArray(joined->GetName());
      if (from && n > 0)
      {
        joined->InsertTuples(at, n, 0, from);
      }
    }
    at += n;
  }
  return all;
}

// Every other rank's points of its `source` inside this rank's `requests` (collective): the
// requests gathered, each rank selects its points inside each other rank's (through the grid's
// cells of its points), and the ranks exchange pairwise in one order of the pairs, (0, 1),
// (0, 2) ... (1, 2) ..., the lower rank sending first: the first pair not yet done always has
// both its ranks ready, so no exchange waits for ever.
vtkSmartPointer<vtkPolyData> SendRequested(
  const Piece& piece, vtkPolyData* source, const std::vector<double>& requests)
{
  const GhostRegions& g = piece.Regions;
  const std::vector<double> all = GatherAll(piece.Controller, requests);
  std::vector<vtkIdType> counts(piece.Size);
  vtkIdType mine = static_cast<vtkIdType>(requests.size() / RequestSize);
  piece.Controller->AllGather(&mine, counts.data(), 1);
  // This rank's points by cell, with each cell's box.
  std::unordered_map<long long, std::vector<vtkIdType>> byCell;
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    double x[3];
    OwnedPoint(piece, i, x);
    int index[3];
    byCell[CellOf(g, x, index)].push_back(i);
  }
  std::vector<vtkSmartPointer<vtkPolyData>> outgoing(piece.Size);
  std::vector<char> chosen(piece.Owned);
  vtkIdType first = 0;
  for (int q = 0; q < piece.Size; ++q)
  {
    std::vector<vtkIdType> ids;
    std::fill(chosen.begin(), chosen.end(), 0);
    for (vtkIdType r = 0; q != piece.Rank && r < counts[q]; ++r)
    {
      const double* request = all.data() + (first + r) * RequestSize;
      for (const auto& cell : byCell)
      {
        int index[3];
        IndexOf(cell.first, index);
        bool meets = true;
        for (int d = 0; meets && d < 3; ++d)
        {
          const double low = g.Origin[d] + index[d] * g.Side;
          meets = low <= request[3 + d] && low + g.Side >= request[d];
        }
        for (std::size_t j = 0; meets && j < cell.second.size(); ++j)
        {
          const vtkIdType i = cell.second[j];
          double x[3];
          OwnedPoint(piece, i, x);
          if (!chosen[i] && Inside(request, x))
          {
            chosen[i] = 1;
            ids.push_back(i);
          }
        }
      }
    }
    first += counts[q];
    std::sort(ids.begin(), ids.end());
    outgoing[q] = Subset(source, ids);
  }
  std::vector<vtkSmartPointer<vtkPolyData>> incoming;
  for (int i = 0; i < piece.Size; ++i)
  {
    for (int j = i + 1; j < piece.Size; ++j)
    {
      if (piece.Rank != i && piece.Rank != j)
      {
        continue;
      }
      const int other = piece.Rank == i ? j : i;
      auto received = vtkSmartPointer<vtkPolyData>::New();
      if (piece.Rank == i)
      {
        piece.Controller->Send(outgoing[other], other, ExchangeTag);
        piece.Controller->Receive(received, other, ExchangeTag);
      }
      else
      {
        piece.Controller->Receive(received, other, ExchangeTag);
        piece.Controller->Send(outgoing[other], other, ExchangeTag);
      }
      incoming.push_back(received);
    }
  }
  return Append(incoming);
}

// The largest r_k of the cells that meet the cell `index`'s box grown by w.
double LargestNear(const GhostRegions& g, const int index[3], double w)
{
  const double reach = std::ceil(w / g.Side);
  const double side = 2.0 * reach + 1.0;
  double largest = 0.0;
  if (side * side * side > static_cast<double>(g.Cells.size()))
  {
    for (const auto& cell : g.Cells)
    {
      int other[3];
      IndexOf(cell.first, other);
      bool meets = true;
      for (int d = 0; meets && d < 3; ++d)
      {
        meets = std::abs(other[d] - index[d]) <= reach;
      }
      largest = meets ? std::max(largest, cell.second.first) : largest;
    }
    return largest;
  }
  const int m = static_cast<int>(reach);
  int at[3];
  for (at[2] = std::max(index[2] - m, 0); at[2] <= index[2] + m; ++at[2])
  {
    for (at[1] = std::max(index[1] - m, 0); at[1] <= index[1] + m; ++at[1])
    {
      for (at[0] = std::max(index[0] - m, 0); at[0] <= index[0] + m; ++at[0])
      {
        const auto found = g.Cells.find(KeyOf(at));
        largest = found != g.Cells.end() ? std::max(largest, found->second.first) : largest;
      }
    }
  }
  return largest;
}
// piece.Regions' grid: cells of three to six median r_k over the whole cloud's box. Collective.
void Grid(Piece& piece)
{
  GhostRegions& g = piece.Regions;
  double mineBox[6] = { -piece.Bounds[0], -piece.Bounds[2], -piece.Bounds[4], piece.Bounds[1],
    piece.Bounds[3], piece.Bounds[5] };
  if (piece.Owned == 0)
  {
    std::fill(mineBox, mineBox + 6, -VTK_DOUBLE_MAX);
  }
  double box[6];
  piece.Controller->AllReduce(mineBox, box, 6, vtkCommunicator::MAX_OP);
  // A power of two, and the origin on its multiples: the same lattice of cells whatever the
  // box (a few far points) and small changes of the median.
  double extent = 0.0;
  for (int d = 0; d < 3; ++d)
  {
    extent = std::max(extent, box[3 + d] + box[d]);
  }
  g.Side = std::max(3.0 * g.Median, extent / static_cast<double>(Span - 4));
  g.Side = g.Side > 0.0 && std::isfinite(g.Side) ? std::exp2(std::ceil(std::log2(g.Side))) : 1.0;
  for (int d = 0; d < 3; ++d)
  {
    g.Origin[d] = std::floor(-box[d] / g.Side) * g.Side;
  }
}
}

void MapReach(vtkAlgorithm* self, Piece& piece)
{
  GhostRegions& g = piece.Regions;
  const int k = piece.K;
  g.Reach.assign(piece.Owned, piece.Diagonal);
  // r_k among the owned points: the k-th of a subset's neighbours is at least as far as the
  // whole cloud's, so an upper bound (a rank with k points or fewer cannot tell: the diagonal).
  lbo::Points points(3, piece.Owned);
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    double x[3];
    OwnedPoint(piece, i, x);
    points.col(i) =
      Eigen::Vector3d(x[0] - piece.Bounds[0], x[1] - piece.Bounds[2], x[2] - piece.Bounds[4]);
  }
  std::unique_ptr<lbo::NeighborSearch> search;
  if (piece.Owned > 0)
  {
    search.reset(new lbo::NeighborSearch(points));
  }
  // The grid from the median of every 16th point's r_k among its rank's points.
  std::vector<double> sample;
  std::vector<lbo::Index> ids;
  std::vector<double> d2;
  for (vtkIdType i = 0; piece.Owned > k && i < piece.Owned; i += 16)
  {
    search->Nearest(points.col(i), k + 1, ids, d2);
    sample.push_back(std::sqrt(d2.back()));
  }
  g.Median = GlobalMedian(piece.Controller, sample);
  Grid(piece);
  if (piece.Owned > k)
  {
    // Per cell, a point with k others closer than the cell's largest r_k so far is only
    // counted (its bound that largest), else searched: the cells' largest are exact.
    std::vector<std::pair<long long, vtkIdType>> byCell(piece.Owned);
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      double x[3];
      OwnedPoint(piece, i, x);
      int index[3];
      byCell[i] = { CellOf(g, x, index), i };
    }
    std::sort(byCell.begin(), byCell.end());
    std::vector<vtkIdType> starts;
    for (vtkIdType j = 0; j < piece.Owned; ++j)
    {
      if (j == 0 || byCell[j].first != byCell[j - 1].first)
      {
        starts.push_back(j);
      }
    }
    starts.push_back(piece.Owned);
    const lbo::ParallelFor pfor = internals::MakeSchedule(self);
    pfor(static_cast<lbo::Index>(starts.size()) - 1, [&](lbo::Index begin, lbo::Index end) {
      std::vector<lbo::Index> near;
      std::vector<double> near2;
      for (lbo::Index c = begin; c < end; ++c)
      {
        double largest = 0.0;
        for (vtkIdType j = starts[c]; j < starts[c + 1]; ++j)
        {
          const vtkIdType i = byCell[j].second;
          if (largest > 0.0 && search->CountCloser(points.col(i), largest, k + 1) > k)
          {
            g.Reach[i] = std::sqrt(largest);
            continue;
          }
          search->Nearest(points.col(i), k + 1, near, near2);
          largest = std::max(largest, near2.back());
          g.Reach[i] = std::sqrt(near2.back());
        }
      }
      return true;
    });
  }
  // The candidates (bound beyond twice the outlier factor times the median) get their exact r_k:
  // every rank's k nearest owned points to each, merged.
  const double far = 2.0 * lbo::OutlierFactor(k) * g.Median;
  std::vector<vtkIdType> candidates;
  std::vector<double> where;
  for (vtkIdType i = 0; g.Median > 0.0 && i < piece.Owned; ++i)
  {
    if (g.Reach[i] > far)
    {
      candidates.push_back(i);
      for (int d = 0; d < 3; ++d)
      {
        where.push_back(points(d, i) + piece.Bounds[2 * d]);
      }
    }
  }
  const std::vector<double> queries = GatherAll(piece.Controller, where);
  const vtkIdType nq = static_cast<vtkIdType>(queries.size() / 3);
  // Twice k from each rank: enough for k distinct points among coincident copies.
  const int m = 2 * k;
  std::vector<double> nearest(nq * m, std::numeric_limits<double>::max());
  vtkIdType firstMine = 0;
  {
    vtkIdType count = static_cast<vtkIdType>(candidates.size());
    std::vector<vtkIdType> counts(piece.Size);
    piece.Controller->AllGather(&count, counts.data(), 1);
    for (int r = 0; r < piece.Rank; ++r)
    {
      firstMine += counts[r];
    }
  }
  for (vtkIdType q = 0; search && q < nq; ++q)
  {
    const Eigen::Vector3d at(queries[3 * q] - piece.Bounds[0],
      queries[3 * q + 1] - piece.Bounds[2], queries[3 * q + 2] - piece.Bounds[4]);
    std::vector<lbo::Index> ids;
    std::vector<double> d2;
    search->Nearest(at, m + 1, ids, d2);
    const bool own = q >= firstMine && q < firstMine + static_cast<vtkIdType>(candidates.size());
    int taken = 0;
    for (std::size_t j = 0; j < ids.size() && taken < m; ++j)
    {
      if (!(own && ids[j] == candidates[q - firstMine]))
      {
        nearest[q * m + taken++] = std::sqrt(d2[j]);
      }
    }
  }
  const std::vector<double> everyone = GatherAll(piece.Controller, nearest);
  g.Far.assign(piece.Owned, 0);
  std::vector<double> farPoints;
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    const vtkIdType q = firstMine + static_cast<vtkIdType>(c);
    std::vector<double> merged;
    for (int r = 0; r < piece.Size; ++r)
    {
      merged.insert(merged.end(), everyone.begin() + (r * nq + q) * m,
        everyone.begin() + (r * nq + q + 1) * m);
    }
    // The k-th distinct distance: a distance within 1e-6 of itself of the last one counted is a
    // copy's (coincident points are closer than 1e-6 times their spacing). Counting too few
    // only widens the ball; too many, the piece's check (FarPointsHeld) finds.
    std::sort(merged.begin(), merged.end());
    double exact = std::numeric_limits<double>::max(), last = -1.0;
    for (std::size_t j = 0, distinct = 0; j < merged.size() && distinct < std::size_t(k); ++j)
    {
      if (merged[j] < std::numeric_limits<double>::max() && merged[j] - last > 1e-6 * merged[j])
      {
        last = merged[j];
        exact = ++distinct == std::size_t(k) ? merged[j] : exact;
      }
    }
    // (Raised by 1e-9 of itself, over the round-off of the distances from shifted coordinates, so
    // that its ball holds its k-th neighbour.)
    const vtkIdType i = candidates[c];
    g.Reach[i] =
      (exact < std::numeric_limits<double>::max() ? exact : g.Reach[i]) * (1.0 + 1e-9);
    if (g.Reach[i] > far)
    {
      g.Far[i] = 1;
      farPoints.insert(farPoints.end(), { where[3 * c], where[3 * c + 1], where[3 * c + 2],
                                          g.Reach[i], static_cast<double>(piece.Gid[i]) });
    }
  }
  // A far point with another within its r_k takes its cell's width (a cluster reaches on).
  const std::vector<double> allFar = GatherAll(piece.Controller, farPoints);
  for (std::size_t c = 0; c < farPoints.size(); c += 5)
  {
    for (std::size_t o = 0; o < allFar.size(); o += 5)
    {
      double d2 = 0.0;
      for (int d = 0; d < 3; ++d)
      {
        d2 += (farPoints[c + d] - allFar[o + d]) * (farPoints[c + d] - allFar[o + d]);
      }
      if (allFar[o + 4] != farPoints[c + 4] && d2 <= farPoints[c + 3] * farPoints[c + 3])
      {
        const vtkIdType gid = static_cast<vtkIdType>(farPoints[c + 4]);
        for (const vtkIdType i : candidates)
        {
          g.Far[i] = piece.Gid[i] == gid ? 0 : g.Far[i];
        }
      }
    }
  }
  MapCells(piece);
}

void MapCells(Piece& piece)
{
  GhostRegions& g = piece.Regions;
  std::unordered_map<long long, std::pair<double, bool>> mine;
  g.FarPoints.clear();
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    double x[3];
    OwnedPoint(piece, i, x);
    int index[3];
    auto& cell = mine[CellOf(g, x, index)];
    cell.first = std::max(cell.first, g.Reach[i]);
    cell.second = cell.second || !g.Far[i];
    if (g.Far[i])
    {
      g.FarPoints.insert(g.FarPoints.end(), { x[0], x[1], x[2], g.Reach[i] });
    }
  }
  std::vector<double> flat;
  for (const auto& cell : mine)
  {
    flat.insert(flat.end(),
      { static_cast<double>(cell.first), cell.second.first, cell.second.second ? 1.0 : 0.0 });
  }
  const std::vector<double> all = GatherAll(piece.Controller, flat);
  g.Cells.clear();
  for (std::size_t c = 0; c < all.size(); c += 3)
  {
    auto& cell = g.Cells[static_cast<long long>(all[c])];
    cell.first = std::max(cell.first, all[c + 1]);
    cell.second = cell.second || all[c + 2] != 0.0;
  }
  g.Mapped = true;
}

double CellWidth(const GhostRegions& g, const double x[3], const Width& width, double& rho)
{
  int index[3];
  const long long key = CellOf(g, x, index);
  const auto found = g.Cells.find(key);
  rho = found != g.Cells.end() ? found->second.first : g.Median;
  for (;;)
  {
    const double w = width(rho);
    const double largest = LargestNear(g, index, w);
    if (!(largest > rho))
    {
      return w;
    }
    rho = largest;
  }
}

vtkSmartPointer<vtkPolyData> Exchange(Piece& piece, vtkPolyData* source, const Width& width)
{
  GhostRegions& g = piece.Regions;
  // Round 1: each cell with an owned point that is not far, its box grown by its width; each far
  // point, the ball of its r_k.
  std::vector<double> requests;
  std::unordered_map<long long, bool> done;
  g.Widest = 0.0;
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    double x[3];
    OwnedPoint(piece, i, x);
    int index[3];
    const long long key = CellOf(g, x, index);
    if (g.Far[i])
    {
      AddRequest(requests, x, x, g.Reach[i], g.Reach[i]);
    }
    else if (!done[key])
    {
      done[key] = true;
      double rho = 0.0;
      const double w = CellWidth(g, x, width, rho);
      g.Widest = std::max(g.Widest, rho);
      double low[3], high[3];
      for (int d = 0; d < 3; ++d)
      {
        low[d] = g.Origin[d] + index[d] * g.Side;
        high[d] = low[d] + g.Side;
      }
      AddRequest(requests, low, high, w, 0.0);
    }
  }
  vtkSmartPointer<vtkPolyData> received = SendRequested(piece, source, requests);
  if (!piece.AllMax(g.FarPoints.empty() ? 0.0 : 1.0))
  {
    return received;
  }
  // Round 2: about each point received within a far point's r_k, the ball of its cell's width,
  // for what its values and decisions reach.
  requests.clear();
  auto* xyz = vtkDoubleArray::SafeDownCast(
    received->GetPointData()->GetAbstractArray("vtkLaplaceBeltramiCoordinates"));
  for (std::size_t f = 0; xyz && f < g.FarPoints.size(); f += 4)
  {
    const double* p = g.FarPoints.data() + f;
    for (vtkIdType j = 0; j < xyz->GetNumberOfTuples(); ++j)
    {
      double x[3];
      xyz->GetTuple(j, x);
      const double d2 =
        (x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2]);
      if (d2 <= p[3] * p[3])
      {
        double rho = 0.0;
        const double w = CellWidth(g, x, width, rho);
        AddRequest(requests, x, x, w, w);
      }
    }
  }
  return Append({ received, SendRequested(piece, source, requests) });
}

std::vector<char> NearOwnedCells(const Piece& piece)
{
  const GhostRegions& g = piece.Regions;
  const Width normals = [](double rk) { return 3.0 * rk; };
  // The owned points' cells (not far) with their widths.
  std::unordered_map<long long, double> owned;
  double widest = 0.0;
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    double x[3];
    OwnedPoint(piece, i, x);
    int index[3];
    const long long key = CellOf(g, x, index);
    if (!g.Far[i] && !owned.count(key))
    {
      double rho = 0.0;
      owned[key] = CellWidth(g, x, normals, rho);
      widest = std::max(widest, owned[key]);
    }
  }
  const vtkIdType m = static_cast<vtkIdType>(piece.ExtendedGid.size());
  std::vector<char> near(m, 0);
  const double reach = std::ceil(widest / g.Side);
  const bool scan = std::pow(2.0 * reach + 1.0, 3) > static_cast<double>(owned.size());
  for (vtkIdType e = 0; e < m; ++e)
  {
    double x[3];
    piece.Extended->GetPoint(e, x);
    int index[3];
    CellOf(g, x, index);
    auto meets = [&](long long key, double w)
    {
      int at[3];
      IndexOf(key, at);
      for (int d = 0; d < 3; ++d)
      {
        const double low = g.Origin[d] + at[d] * g.Side;
        if (x[d] < low - w || x[d] > low + g.Side + w)
        {
          return false;
        }
      }
      return true;
    };
    if (scan)
    {
      for (const auto& cell : owned)
      {
        near[e] = near[e] || meets(cell.first, cell.second);
      }
      continue;
    }
    const int r = static_cast<int>(reach);
    int at[3];
    for (at[2] = std::max(index[2] - r, 0); !near[e] && at[2] <= index[2] + r; ++at[2])
    {
      for (at[1] = std::max(index[1] - r, 0); !near[e] && at[1] <= index[1] + r; ++at[1])
      {
        for (at[0] = std::max(index[0] - r, 0); !near[e] && at[0] <= index[0] + r; ++at[0])
        {
          const auto found = owned.find(KeyOf(at));
          near[e] = found != owned.end() && meets(found->first, found->second);
        }
      }
    }
  }
  return near;
}

std::vector<double> FarPointsHeld(const Piece& piece)
{
  std::vector<double> failed;
  const GhostRegions& g = piece.Regions;
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    if (!g.Far[i])
    {
      continue;
    }
    // Detached, and k distinct points within its r_k besides it, one of them kept: then its k
    // nearest distinct points and its nearest kept point are within the ball, which holds all
    // the whole cloud's points there, each with all that its decisions reach. Distinct: the
    // kept points by their group (Target), the detached ones unless within 1e-6 r_k of another
    // (coincident points are closer than 1e-6 times their spacing, below r_k here).
    const lbo::PointMap& map = piece.Cloud.Map();
    const vtkIdType e = piece.OwnedAt[i];
    double x[3];
    OwnedPoint(piece, i, x);
    const double r2 = g.Reach[i] * g.Reach[i];
    const double close2 = 1e-12 * r2;
    std::vector<lbo::Index> groups;
    std::vector<Eigen::Vector3d> detached;
    for (vtkIdType y = 0; map.Share[e] == 0.0 && y < piece.Extended->GetNumberOfPoints(); ++y)
    {
      Eigen::Vector3d p;
      piece.Extended->GetPoint(y, p.data());
      if (y == e || (p - Eigen::Vector3d(x[0], x[1], x[2])).squaredNorm() > r2)
      {
        continue;
      }
      if (map.Share[y] > 0.0)
      {
        groups.push_back(map.Target[y]);
        continue;
      }
      bool apart = true;
      for (const Eigen::Vector3d& q : detached)
      {
        apart = apart && (p - q).squaredNorm() > close2;
      }
      if (apart)
      {
        detached.push_back(p);
      }
    }
    std::sort(groups.begin(), groups.end());
    groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
    if (groups.empty() || groups.size() + detached.size() < static_cast<std::size_t>(piece.K))
    {
      failed.push_back(static_cast<double>(piece.Gid[i]));
    }
  }
  return GatherAll(piece.Controller, failed);
}
}
}
