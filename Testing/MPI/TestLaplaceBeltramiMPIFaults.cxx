// SPDX-License-Identifier: BSD-3-Clause
// Every rank ends together (issue 29): a failure on one rank of a distributed request ends it on
// every rank with empty outputs, never a hang, and exactly one error is printed, by rank 0,
// naming the rank that failed. Run on 2 and 3 ranks (label MPI; a ctest TIMEOUT catches a hang).
//
// Each case runs one filter on a 3000-point sphere cut into one slab per rank, with a fault on
// one rank:
// - injected through the parallel module's test-only hook LAPLACEBELTRAMI_TEST_FAULT=<rank>:<stage>
//   (vtkLaplaceBeltramiCommunicator.h) at each stage the ranks decide at: settings, arrays,
//   piece, memory, rows, factorization, eigensolve (the Eigenvectors filter) and run (the serial
//   run on the piece, AreaElements), and an exception (std::bad_alloc) in a rank's own step;
// - real: NaN coordinates in one piece, a point array that one rank's piece has and the others'
//   not, a NumberOfNeighbors or a NumberOfEigenpairs that differs on one rank, a memory limit
//   (LAPLACEBELTRAMI_MEMORY_LIMIT) that only one rank's piece exceeds; and settings that no rank
//   can run distributed (the heat-kernel operator; more eigenpairs than the distributed block
//   solver has room for, 2999 of 3000 points), one error saying so for all ranks.
// Every error any rank prints goes through a counting output window (VTK's generic "returned
// failure" lines included). The test prints, per case, the errors per rank, the time from the
// fault's message (printed by rank 0 at the decision) until the last rank ended, and the whole
// request's time; times are printed, not checked (the target, 10 s from the fault, is reported).
// A clean run after the faults checks that none left a state behind.
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiDistribute.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkTimerLog.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
vtkMPIController* Controller = nullptr;

// Counts the errors displayed on this rank, keeps the first and the time it came.
class CountingWindow : public vtkOutputWindow
{
public:
  static CountingWindow* New();
  vtkTypeMacro(CountingWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override
  {
    if (this->Errors++ == 0)
    {
      this->First = text ? text : "";
      this->FirstTime = vtkTimerLog::GetUniversalTime();
    }
    this->Superclass::DisplayErrorText(text);
  }
  void Reset()
  {
    this->Errors = 0;
    this->First.clear();
    this->FirstTime = 0.0;
  }
  int Errors = 0;
  std::string First;
  double FirstTime = 0.0;
};
vtkStandardNewMacro(CountingWindow);

// This rank's slab of a Fibonacci sphere of n points (slab r: the points with
// floor((z + 1) / 2 * ranks) = r), global ids the sphere's indices.
vtkSmartPointer<vtkPolyData> MakePiece(vtkIdType n)
{
  const int rank = Controller->GetLocalProcessId();
  const int ranks = Controller->GetNumberOfProcesses();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalPointIds");
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / static_cast<double>(n);
    const double r = std::sqrt(1.0 - z * z);
    const int slab = std::min(ranks - 1, static_cast<int>((z + 1.0) / 2.0 * ranks));
    if (slab == rank)
    {
      points->InsertNextPoint(r * std::cos(golden * i), r * std::sin(golden * i), z);
      ids->InsertNextValue(i);
    }
  }
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  piece->SetPoints(points);
  piece->GetPointData()->SetGlobalIds(ids);
  return piece;
}

struct Case
{
  const char* Name;
  bool Areas;        // AreaElements (else Eigenvectors)
  const char* Stage; // the injected fault's stage, or null for a real fault
  int Faulty;        // the faulty rank (-1: the last; -2: every rank, the same fault)
  // A real fault, made on the faulty rank (piece, filter), before the run; undone after.
  std::function<void(vtkPolyData*, vtkLaplaceBeltramiFilter*)> Make;
  const char* Expected; // a text rank 0's message must hold
};

void SetVariable(const char* name, const std::string& value)
{
  if (value.empty())
  {
    unsetenv(name);
  }
  else
  {
    setenv(name, value.c_str(), 1);
  }
}

// Runs one case; true when every rank ended with empty outputs and rank 0 alone printed one
// error naming the faulty rank, or saying that all failed (and holding the case's expected text).
bool RunCase(const Case& c, CountingWindow* window)
{
  const int rank = Controller->GetLocalProcessId();
  const int ranks = Controller->GetNumberOfProcesses();
  const bool everyRank = c.Faulty == -2;
  const int faulty = everyRank ? rank : c.Faulty < 0 ? ranks - 1 : c.Faulty;
  vtkSmartPointer<vtkPolyData> piece = MakePiece(3000);
  vtkSmartPointer<vtkLaplaceBeltramiFilter> filter;
  if (c.Areas)
  {
    filter = vtkSmartPointer<vtkLaplaceBeltramiAreaElements>::New();
  }
  else
  {
    auto eigen = vtkSmartPointer<vtkLaplaceBeltramiEigenvectors>::New();
    eigen->SetNumberOfEigenpairs(6);
    filter = eigen;
  }
  filter->SetInputData(piece);
  if (c.Make && rank == faulty)
  {
    c.Make(piece, filter);
  }
  SetVariable("LAPLACEBELTRAMI_TEST_FAULT",
    c.Stage ? std::to_string(faulty) + ":" + c.Stage : std::string());
  window->Reset();
  Controller->Barrier();
  const double start = vtkTimerLog::GetUniversalTime();
  filter->Update();
  const double end = vtkTimerLog::GetUniversalTime();
  SetVariable("LAPLACEBELTRAMI_TEST_FAULT", "");
  SetVariable("LAPLACEBELTRAMI_MEMORY_LIMIT", "");
  auto* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
  vtkIdType left = out ? out->GetNumberOfPoints() : 1;
  if (!c.Areas)
  {
    auto* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
    left += table ? table->GetNumberOfRows() : 1;
  }
  // Per rank: what is left in its outputs, its errors, its end; rank 0's first error's time.
  double mine[3] = { static_cast<double>(left), static_cast<double>(window->Errors), end };
  std::vector<double> all(3 * static_cast<std::size_t>(ranks));
  Controller->AllGather(mine, all.data(), 3);
  double message = window->FirstTime, starts = start;
  Controller->Broadcast(&message, 1, 0);
  Controller->AllReduce(&start, &starts, 1, vtkCommunicator::MIN_OP);
  if (rank != 0)
  {
    return true; // rank 0 decides (and its result is reduced in main)
  }
  bool ok = true;
  double last = 0.0;
  std::string errors;
  for (int r = 0; r < ranks; ++r)
  {
    ok = ok && all[3 * r] == 0.0 && all[3 * r + 1] == (r == 0 ? 1.0 : 0.0);
    last = std::max(last, all[3 * r + 2]);
    errors += (r ? "/" : "") + std::to_string(static_cast<int>(all[3 * r + 1]));
  }
  const std::string named = everyRank
    ? "on all " + std::to_string(ranks) + " processes"
    : "process " + std::to_string(faulty) + " of " + std::to_string(ranks);
  const bool names = window->First.find(named) != std::string::npos &&
    window->First.find(c.Expected) != std::string::npos;
  ok = ok && names;
  double kept = 0.0;
  for (int r = 0; r < ranks; ++r)
  {
    kept += all[3 * r];
  }
  std::printf("fault %-22s ranks %d, on rank %s: errors per rank %s, outputs left %g, "
              "fault to end %.2f s, request %.2f s%s\n",
    c.Name, ranks, everyRank ? "all" : std::to_string(faulty).c_str(), errors.c_str(), kept,
    window->Errors > 0 ? last - message : -1.0,
    last - starts, ok ? "" : "  FAILED");
  if (!names)
  {
    std::printf("  rank 0's message does not name '%s' with '%s': %s\n", named.c_str(),
      c.Expected, window->First.c_str());
  }
  std::fflush(stdout);
  return ok;
}

// The filters after the faults: every rank gets its points, no error anywhere.
bool CleanRun(CountingWindow* window)
{
  vtkSmartPointer<vtkPolyData> piece = MakePiece(3000);
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetNumberOfEigenpairs(6);
  eigen->SetInputData(piece);
  window->Reset();
  eigen->Update();
  auto* out = vtkPointSet::SafeDownCast(eigen->GetOutputDataObject(0));
  const int good = out && out->GetNumberOfPoints() == piece->GetNumberOfPoints() &&
      out->GetPointData()->GetArray("Eigenvector_005") && window->Errors == 0
    ? 1
    : 0;
  int all = 0;
  Controller->AllReduce(&good, &all, 1, vtkCommunicator::MIN_OP);
  if (Controller->GetLocalProcessId() == 0)
  {
    std::printf(
      "clean run after the faults: %s\n", all ? "every rank has its eigenvectors" : "FAILED");
  }
  return all != 0;
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv, 0);
  vtkMultiProcessController::SetGlobalController(controller);
  Controller = controller;
  vtkNew<CountingWindow> window;
  vtkOutputWindow::SetInstance(window);
  using F = vtkLaplaceBeltramiFilter;
  const std::vector<Case> cases = {
    { "settings", false, "settings", -1, nullptr, "injected at stage 'settings'" },
    { "arrays", false, "arrays", -1, nullptr, "injected at stage 'arrays'" },
    { "piece", false, "piece", -1, nullptr, "injected at stage 'piece'" },
    { "memory", false, "memory", -1, nullptr, "injected at stage 'memory'" },
    { "memory on rank 0", false, "memory", 0, nullptr, "injected at stage 'memory'" },
    { "rows", false, "rows", -1, nullptr, "injected at stage 'rows'" },
    { "factorization", false, "factorization", -1, nullptr, "injected at stage 'factorization'" },
    { "eigensolve", false, "eigensolve", -1, nullptr, "injected at stage 'eigensolve'" },
    { "run (AreaElements)", true, "run", -1, nullptr, "injected at stage 'run'" },
    { "out of memory", false, "exception", -1, nullptr, "ran out of memory" },
    { "NaN coordinates", false, nullptr, -1,
      [](vtkPolyData* p, F*) { p->GetPoints()->SetPoint(0, std::nan(""), 0.0, 0.0); },
      "non-finite coordinate" },
    { "an array only here", false, nullptr, -1,
      [](vtkPolyData* p, F*)
      {
        vtkNew<vtkDoubleArray> extra;
        extra->SetName("Extra");
        extra->SetNumberOfTuples(p->GetNumberOfPoints());
        extra->Fill(1.0);
        p->GetPointData()->AddArray(extra);
      },
      "differ from those of process 0" },
    { "other neighbours", false, nullptr, -1,
      [](vtkPolyData*, F* f) { f->SetNumberOfNeighbors(12); },
      "differ from those of process 0" },
    { "other eigenpairs", false, nullptr, -1,
      [](vtkPolyData*, F* f)
      { vtkLaplaceBeltramiEigenvectors::SafeDownCast(f)->SetNumberOfEigenpairs(8); },
      "eigenpairs 8" },
    { "heat kernel everywhere", false, nullptr, -2,
      [](vtkPolyData*, F* f)
      {
        vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(f)->SetOperatorType(
          vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel);
      },
      "heat-kernel operator is not available" },
    { "pairs beyond the block solver's room", false, nullptr, -2,
      [](vtkPolyData*, F* f)
      { vtkLaplaceBeltramiEigenvectors::SafeDownCast(f)->SetNumberOfEigenpairs(2999); },
      "at least 2 more distinct points than eigenpairs" },
    { "memory limit here", false, nullptr, -1,
      [](vtkPolyData*, F*) { setenv("LAPLACEBELTRAMI_MEMORY_LIMIT", "100000", 1); },
      "LAPLACEBELTRAMI_MEMORY_LIMIT" },
  };
  // The parallel module's back-end (its library loaded: a class of it named here).
  vtkNew<vtkLaplaceBeltramiDistribute> loaded;
  vtkNew<vtkLaplaceBeltramiAreaElements> probe;
  bool ok = std::string(probe->GetDistributionClassName()) == "vtkLaplaceBeltramiMPIDistribution";
  if (!ok)
  {
    std::cerr << "the filters use " << probe->GetDistributionClassName()
              << ", not the parallel back-end\n";
  }
  for (const Case& c : cases)
  {
    ok = RunCase(c, window) && ok;
  }
  ok = CleanRun(window) && ok;
  int failed = ok ? 0 : 1, any = 0;
  controller->AllReduce(&failed, &any, 1, vtkCommunicator::MAX_OP);
  vtkOutputWindow::SetInstance(nullptr);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return any;
}
