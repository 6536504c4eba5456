// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSharedCloud.h"

#include "vtkLaplaceBeltramiSchedule.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <vector>

namespace vtkLaplaceBeltramiInternals
{
namespace
{
// The structures left with one points array, and for what.
struct Shared
{
  vtkDataArray* Array = nullptr; // observed: the entry goes when the array is deleted or modified
  unsigned long DeleteTag = 0, ModifiedTag = 0;
  vtkMTimeType PointsTime = 0;
  vtkIdType NumberOfPoints = 0;
  int DataType = 0;
  int NumberOfNeighbors = 0;
  lbo::Points InputPoints; // as PrepareCloud left them in its Geometry
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  std::shared_ptr<lbo::MergedCloud> Merged;
  std::shared_ptr<vtkWeakPointer<vtkAlgorithm>> Owner;
  // The cells computed on Merged, with these options and normals (ShareCells).
  std::shared_ptr<const lbo::Cells> Cells;
  lbo::CellOptions CellOptions;
  lbo::Normals CellNormals;
};

// Oldest first. Never destroyed: an array deleted during the program's exit still finds it.
struct Registry
{
  std::mutex Lock;
  std::vector<Shared> Entries;
};
Registry& TheRegistry()
{
  static Registry* registry = new Registry;
  return *registry;
}

// The array the structures of the input's points live with, or null (no points).
vtkDataArray* PointsArray(vtkPointSet* input)
{
  vtkPoints* points = input ? input->GetPoints() : nullptr;
  return points ? points->GetData() : nullptr;
}

// Drops the entry of `array` (the caller holds the lock); with `observed` the array still lives
// and its observers are removed. The structures are released after the lock, by the caller.
std::vector<Shared>::iterator Drop(Registry& r, vtkDataArray* array, bool observed)
{
  auto entry = std::find_if(
    r.Entries.begin(), r.Entries.end(), [array](const Shared& e) { return e.Array == array; });
  if (entry == r.Entries.end())
  {
    return entry;
  }
  if (observed)
  {
    array->RemoveObserver(entry->DeleteTag);
    array->RemoveObserver(entry->ModifiedTag);
  }
  return entry;
}

// The observers' callback: the array is going (DeleteEvent) or has changed (ModifiedEvent).
void Release(vtkObject* caller, unsigned long event, void*, void*)
{
  auto* array = static_cast<vtkDataArray*>(caller);
  Shared released;
  {
    Registry& r = TheRegistry();
    std::lock_guard<std::mutex> guard(r.Lock);
    auto entry = Drop(r, array, event != vtkCommand::DeleteEvent);
    if (entry == r.Entries.end())
    {
      return;
    }
    released = std::move(*entry);
    r.Entries.erase(entry);
  }
}
}

// The entry of the input's points whose merged cloud is g's (the caller holds the lock), or null.
Shared* EntryOf(Registry& r, vtkPointSet* input, const Geometry& g)
{
  vtkDataArray* array = PointsArray(input);
  for (Shared& e : r.Entries)
  {
    if (array && e.Array == array && g.Merged && e.Merged == g.Merged &&
      e.PointsTime == array->GetMTime())
    {
      return &e;
    }
  }
  return nullptr;
}

bool TakeSharedCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g)
{
  vtkDataArray* array = PointsArray(input);
  if (!array || InPiece.Depth != 0)
  {
    return false;
  }
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> guard(r.Lock);
  const auto entry = std::find_if(
    r.Entries.begin(), r.Entries.end(), [array](const Shared& e) { return e.Array == array; });
  if (entry == r.Entries.end() || entry->PointsTime != array->GetMTime() ||
    entry->NumberOfPoints != array->GetNumberOfTuples() ||
    entry->DataType != array->GetDataType() || entry->NumberOfNeighbors != numberOfNeighbors)
  {
    return false;
  }
  *entry->Owner = self; // its loops now poll this filter for abort
  g.InputPoints = entry->InputPoints;
  g.Center = entry->Center;
  g.Merged = entry->Merged;
  g.Owner = entry->Owner;
  g.Cloud = &g.Merged->GetCloud();
  return true;
}

void ShareCloud(vtkPointSet* input, int numberOfNeighbors, const Geometry& g)
{
  vtkDataArray* array = PointsArray(input);
  if (!array || InPiece.Depth != 0 || !g.Merged || !g.Owner)
  {
    return;
  }
  Shared entry;
  entry.Array = array;
  entry.PointsTime = array->GetMTime();
  entry.NumberOfPoints = array->GetNumberOfTuples();
  entry.DataType = array->GetDataType();
  entry.NumberOfNeighbors = numberOfNeighbors;
  entry.InputPoints = g.InputPoints;
  entry.Center = g.Center;
  entry.Merged = g.Merged;
  entry.Owner = g.Owner;
  vtkNew<vtkCallbackCommand> release;
  release->SetCallback(Release);
  // Observing changes nothing the pipeline sees (AddObserver leaves the MTime as it is).
  entry.DeleteTag = array->AddObserver(vtkCommand::DeleteEvent, release);
  entry.ModifiedTag = array->AddObserver(vtkCommand::ModifiedEvent, release);
  std::vector<Shared> released; // freed after the lock
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> guard(r.Lock);
  auto old = Drop(r, array, true);
  if (old != r.Entries.end())
  {
    released.push_back(std::move(*old));
    r.Entries.erase(old);
  }
  while (static_cast<int>(r.Entries.size()) >= MaxSharedClouds)
  {
    auto oldest = Drop(r, r.Entries.front().Array, true);
    released.push_back(std::move(*oldest));
    r.Entries.erase(oldest);
  }
  r.Entries.push_back(std::move(entry));
}

bool SharesCloud(vtkPointSet* input, const Geometry& g)
{
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> guard(r.Lock);
  return EntryOf(r, input, g) != nullptr;
}

bool TakeSharedCells(
  vtkPointSet* input, const Geometry& g, const lbo::CellOptions& options, lbo::Cells& cells)
{
  std::shared_ptr<const lbo::Cells> shared;
  {
    Registry& r = TheRegistry();
    std::lock_guard<std::mutex> guard(r.Lock);
    const Shared* e = EntryOf(r, input, g);
    if (!e || !e->Cells)
    {
      return false;
    }
    const lbo::CellOptions& o = e->CellOptions;
    // Exact comparisons: the cells are reused only for the very settings and normals.
    if (o.Method != options.Method || o.Radius != options.Radius ||
      o.RadiusFactor != options.RadiusFactor || (options.Couplings && !o.Couplings) ||
      e->CellNormals.cols() != g.Normals.cols() ||
      std::memcmp(e->CellNormals.data(), g.Normals.data(),
        sizeof(double) * static_cast<std::size_t>(g.Normals.size())) != 0)
    {
      return false;
    }
    shared = e->Cells;
  }
  cells.Area = shared->Area;
  cells.Boundary = shared->Boundary;
  if (options.Couplings)
  {
    cells.Offsets = shared->Offsets;
    cells.Neighbor = shared->Neighbor;
    cells.Coupling = shared->Coupling;
  }
  return true;
}

void ShareCells(vtkPointSet* input, const Geometry& g, const lbo::CellOptions& options,
  std::shared_ptr<const lbo::Cells> cells)
{
  std::shared_ptr<const lbo::Cells> released; // freed after the lock
  Registry& r = TheRegistry();
  std::lock_guard<std::mutex> guard(r.Lock);
  if (Shared* e = EntryOf(r, input, g))
  {
    released = std::move(e->Cells);
    e->Cells = std::move(cells);
    e->CellOptions = options;
    e->CellNormals = g.Normals;
  }
}

bool OwnCloud(vtkAlgorithm* self, Geometry& g)
{
  if (g.Merged.use_count() <= 1)
  {
    return true;
  }
  g.Owner = std::make_shared<vtkWeakPointer<vtkAlgorithm>>(self);
  g.Merged = std::make_shared<lbo::MergedCloud>(
    g.InputPoints, g.Merged->GetNumberOfNeighbors(), MakeSchedule(g.Owner));
  g.Cloud = &g.Merged->GetCloud();
  return !self->GetAbortExecute();
}
}
