// SPDX-License-Identifier: BSD-3-Clause
// Ghost reach per region (vtkLaplaceBeltramiMPI.h, "Ghost reach"): a 200 000-point unit sphere
// with 10 far stray points (at radius 10, so their k-th neighbour distance is about 9, some 450
// times the sphere's 0.02) on the ranks of vtkLaplaceBeltramiDistribute. Checked:
// - every rank's ghost count (vtkLaplaceBeltramiMPIDistribution::GetLastGhostCount) within 2 %
//   of its count for the same sphere without the strays: the strays take their own reach and
//   widen no piece's band (with one global width every piece would hold nearly the whole
//   sphere);
// - the results equal serial: the Operator's Normals, AreaElement, MeanCurvature and F_Laplacian,
//   and the AreaElements' Normals, AreaElement and BoundaryPoints (the filter of one piece), of
//   every rank's points against rank 0's serial run, by global id (the bounds are those of
//   TestLaplaceBeltramiMPI, 1e-12 relative: the owned points' arrays are the serial run's to
//   round-off, the pieces seeing their points in the serial order);
// - no wide ghost band warning (none of the ghosts outnumber the owned points).
// Prints the ghost counts per rank, for both filters.
#include "vtkLaplaceBeltramiMPIDistribution.h"
#include "vtkLaplaceBeltramiDistribute.h"
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiOperator.h"

#include "../Cxx/TestLaplaceBeltramiCloud.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkDummyController.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
constexpr vtkIdType SpherePoints = 200000;
constexpr int Strays = 10;
// The Operator's arrays (its default smoothing: a narrow piece for the normals, then the wide
// one), then the AreaElements' (one piece for the normals and the cells).
const char* const Compared[] = { "Normals", "AreaElement", "MeanCurvature", "F_Laplacian",
  "Normals", "AreaElement", "BoundaryPoints" };
constexpr int NumberCompared = 7;

struct WarningCatcher : public vtkCommand
{
  static WarningCatcher* New() { return new WarningCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Text += static_cast<const char*>(data);
  }
  std::string Text;
};

// The sphere, with `strays` points at radius 10 along spread directions (a Fibonacci spiral),
// and F = x y + z^2 for the operator.
vtkSmartPointer<vtkPolyData> MakeCloud(int strays)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphereCloud(SpherePoints);
  vtkPoints* points = sphere->GetPoints();
  vtkDataArray* tag = sphere->GetPointData()->GetArray("Tag");
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int s = 0; s < strays; ++s)
  {
    const double z = 1.0 - (2.0 * s + 1.0) / strays;
    const double r = std::sqrt(1.0 - z * z);
    points->InsertNextPoint(10.0 * r * std::cos(golden * s), 10.0 * r * std::sin(golden * s),
      10.0 * z);
    tag->InsertNextTuple1(static_cast<double>(SpherePoints + s));
  }
  vtkNew<vtkDoubleArray> f;
  f->SetName("F");
  f->SetNumberOfTuples(points->GetNumberOfPoints());
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    f->SetValue(i, x[0] * x[1] + x[2] * x[2]);
  }
  sphere->GetPointData()->AddArray(f);
  return sphere;
}

// The Operator on `input`, or with `areas` the AreaElements.
vtkSmartPointer<vtkPolyData> RunOperator(vtkPolyData* input, std::string* warnings, bool areas = false)
{
  vtkSmartPointer<vtkLaplaceBeltramiFilter> op;
  if (areas)
  {
    op = vtkSmartPointer<vtkLaplaceBeltramiAreaElements>::New();
  }
  else
  {
    op = vtkSmartPointer<vtkLaplaceBeltramiOperator>::New();
  }
  vtkNew<WarningCatcher> catcher;
  op->AddObserver(vtkCommand::WarningEvent, catcher);
  op->SetInputData(input);
  if (!areas)
  {
    op->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  }
  op->Update();
  if (warnings)
  {
    *warnings = catcher->Text;
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(op->GetOutput());
  return output;
}

// The cloud from rank 0 over the ranks (vtkLaplaceBeltramiDistribute).
vtkSmartPointer<vtkPolyData> Distribute(vtkMPIController* controller, vtkPolyData* cloud)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkLaplaceBeltramiDistribute> distribute;
  distribute->SetInputData(controller->GetLocalProcessId() == 0 ? cloud : empty.Get());
  distribute->Update();
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  piece->ShallowCopy(distribute->GetOutput());
  return piece;
}

// The piece without its strays (Tag >= SpherePoints), its arrays and global ids kept: the same
// partition of the sphere's points.
vtkSmartPointer<vtkPolyData> WithoutStrays(vtkPolyData* piece)
{
  vtkDataArray* tag = piece->GetPointData()->GetArray("Tag");
  std::vector<vtkIdType> kept;
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    if (tag->GetComponent(i, 0) < SpherePoints)
    {
      kept.push_back(i);
    }
  }
  auto plain = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(piece->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(kept.size()));
  vtkPointData* from = piece->GetPointData();
  for (std::size_t j = 0; j < kept.size(); ++j)
  {
    points->SetPoint(static_cast<vtkIdType>(j), piece->GetPoint(kept[j]));
  }
  plain->SetPoints(points);
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = from->GetAbstractArray(a);
    vtkSmartPointer<vtkAbstractArray> to = vtk::TakeSmartPointer(array->NewInstance());
    to->SetName(array->GetName());
    to->SetNumberOfComponents(array->GetNumberOfComponents());
    to->SetNumberOfTuples(static_cast<vtkIdType>(kept.size()));
    for (std::size_t j = 0; j < kept.size(); ++j)
    {
      to->SetTuple(static_cast<vtkIdType>(j), kept[j], array);
    }
    plain->GetPointData()->AddArray(to);
  }
  if (from->GetGlobalIds())
  {
    plain->GetPointData()->SetActiveGlobalIds(from->GetGlobalIds()->GetName());
  }
  return plain;
}

// max over the points of every rank |distributed - serial| / max |serial| per compared array,
// on rank 0 (the pieces sent there; their points found by global id); -1 when one is missing.
std::vector<double> Differences(vtkMPIController* controller, vtkPolyData* serial,
  vtkPolyData* piece, int first, int count)
{
  const int ranks = controller->GetNumberOfProcesses();
  std::vector<double> worst(count, 0.0);
  if (controller->GetLocalProcessId() != 0)
  {
    controller->Send(piece, 0, 4711);
    return worst;
  }
  for (int r = 0; r < ranks; ++r)
  {
    vtkSmartPointer<vtkPolyData> part = piece;
    if (r > 0)
    {
      part = vtkSmartPointer<vtkPolyData>::New();
      controller->Receive(part, r, 4711);
    }
    auto* ids = vtkIdTypeArray::SafeDownCast(part->GetPointData()->GetArray("GlobalPointIds"));
    for (int a = 0; a < count; ++a)
    {
      vtkDataArray* s = serial->GetPointData()->GetArray(Compared[first + a]);
      vtkDataArray* d = part->GetPointData()->GetArray(Compared[first + a]);
      if (!ids || !s || !d)
      {
        worst[a] = part->GetNumberOfPoints() > 0 ? -1.0 : worst[a];
        continue;
      }
      double scale = 0.0;
      for (int c = 0; c < s->GetNumberOfComponents(); ++c)
      {
        const double* range = s->GetRange(c);
        scale = std::max({ scale, std::abs(range[0]), std::abs(range[1]) });
      }
      for (vtkIdType i = 0; worst[a] >= 0.0 && i < part->GetNumberOfPoints(); ++i)
      {
        for (int c = 0; c < s->GetNumberOfComponents(); ++c)
        {
          const double diff =
            std::abs(d->GetComponent(i, c) - s->GetComponent(ids->GetValue(i), c));
          worst[a] = std::max(worst[a], diff / (scale > 0.0 ? scale : 1.0));
        }
      }
    }
  }
  return worst;
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv, 0);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId();
  const int ranks = controller->GetNumberOfProcesses();

  // The cloud with its strays spread over the ranks; the same pieces without the strays.
  vtkSmartPointer<vtkPolyData> stray = MakeCloud(Strays);
  vtkSmartPointer<vtkPolyData> strayPiece = Distribute(controller, stray);
  vtkSmartPointer<vtkPolyData> plainPiece = WithoutStrays(strayPiece);
  vtkIdType owned = strayPiece->GetNumberOfPoints(), strays = 0;
  vtkDataArray* tag = strayPiece->GetPointData()->GetArray("Tag");
  for (vtkIdType i = 0; tag && i < owned; ++i)
  {
    strays += tag->GetComponent(i, 0) >= SpherePoints ? 1 : 0;
  }
  std::vector<vtkIdType> held(2 * ranks);
  vtkIdType pair[2] = { owned, strays };
  controller->AllGather(pair, held.data(), 2);

  int ok = 1;
  for (int areas = 0; areas < 2; ++areas)
  {
    const char* name = areas ? "AreaElements" : "Operator";
    std::string plainWarnings, strayWarnings;
    RunOperator(plainPiece, &plainWarnings, areas);
    const vtkIdType plainGhosts = vtkLaplaceBeltramiMPIDistribution::GetLastGhostCount();
    vtkSmartPointer<vtkPolyData> piece = RunOperator(strayPiece, &strayWarnings, areas);
    const vtkIdType strayGhosts = vtkLaplaceBeltramiMPIDistribution::GetLastGhostCount();
    const bool wide = strayWarnings.find("ghost points per owned point") != std::string::npos ||
      plainWarnings.find("ghost points per owned point") != std::string::npos;
    // The serial run, on rank 0 (a one-process controller).
    vtkSmartPointer<vtkPolyData> serial;
    if (rank == 0)
    {
      vtkNew<vtkDummyController> dummy;
      vtkMultiProcessController::SetGlobalController(dummy);
      serial = RunOperator(stray, nullptr, areas);
      vtkMultiProcessController::SetGlobalController(controller);
    }
    const int first = areas ? 4 : 0, count = areas ? 3 : 4;
    const std::vector<double> worst = Differences(controller, serial, piece, first, count);
    std::vector<vtkIdType> counts(2 * ranks);
    vtkIdType mine[2] = { plainGhosts, strayGhosts };
    controller->AllGather(mine, counts.data(), 2);
    if (rank != 0)
    {
      continue;
    }
    for (int r = 0; r < ranks; ++r)
    {
      const double plainCount = static_cast<double>(counts[2 * r]);
      const double change = plainCount > 0.0
        ? std::abs(static_cast<double>(counts[2 * r + 1]) - plainCount) / plainCount
        : (counts[2 * r + 1] == 0 ? 0.0 : 1.0);
      std::printf("%s rank %d: %lld owned points (%lld strays), ghosts %lld without the strays, "
                  "%lld with them (%.3f %%)\n",
        name, r, static_cast<long long>(held[2 * r]), static_cast<long long>(held[2 * r + 1]),
        static_cast<long long>(counts[2 * r]), static_cast<long long>(counts[2 * r + 1]),
        100.0 * change);
      ok = ok && change <= 0.02;
      // Every rank holds sphere points and ghosts: the check compares bands, not empty pieces.
      ok = ok && (ranks == 1 || (counts[2 * r] > 0 && held[2 * r] > 0));
    }
    std::printf("%s against serial:", name);
    for (int a = 0; a < count; ++a)
    {
      std::printf(" %s %.2e", Compared[first + a], worst[a]);
      ok = ok && worst[a] >= 0.0 && worst[a] <= 1e-12;
    }
    std::printf("; wide ghost band warned: %s\n", wide ? "yes" : "no");
    ok = ok && !wide;
  }
  if (rank == 0)
  {
    std::printf("%s\n", ok ? "passed" : "FAILED");
  }
  controller->Broadcast(&ok, 1, 0);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return ok ? 0 : 1;
}
