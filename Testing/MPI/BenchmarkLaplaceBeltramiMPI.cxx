// SPDX-License-Identifier: BSD-3-Clause
// Strong scaling of the filters under MPI (not a test; prints figures):
//   mpiexec -n P BenchmarkLaplaceBeltramiMPI [points] [pairs]
// A seeded random cloud on the unit sphere (default 1M points) is made on rank 0, spread by
// vtkLaplaceBeltramiDistribute, and run through vtkLaplaceBeltramiAreaElements (the build: k-NN,
// normals, cells) and vtkLaplaceBeltramiEigenvectors (default 36 pairs: operator and eigensolve;
// on one rank the serial block solver with CHOLMOD, on several the same block solver on a PETSc
// factorization, vtkLaplaceBeltramiSlepc.h). Prints the wall times and the largest resident
// memory of any rank. PETSC_OPTIONS selects the distributed factorization (and
// -lbo_eigensolver_view prints its time and the iteration's).
//   mpiexec -n P BenchmarkLaplaceBeltramiMPI [points] [pairs] stages
// measures the build alone, stage by stage (the filter's progress texts), in CPU seconds of each
// rank, after the serial build of the whole cloud on rank 0 in the same run: CPU times and their
// ratios hold up better than wall times on a machine that other jobs load.
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiDistribute.h"
#include "vtkLaplaceBeltramiEigenvectors.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDummyController.h"
#include "vtkFieldData.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

namespace
{
double Now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// CPU seconds of this process (all its threads).
double Cpu()
{
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// The CPU seconds a filter spends in each of its stages (the progress texts, in order).
struct Stages
{
  std::vector<std::string> Names;
  std::vector<double> Seconds;
  double Mark = 0.0;
  double Total = 0.0; // the whole Update, also before the first stage

  static void Progress(vtkObject* caller, unsigned long, void* data, void*)
  {
    auto* self = static_cast<Stages*>(data);
    const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
    const std::string name = text ? text : "";
    if (self->Names.empty() || self->Names.back() != name)
    {
      self->Close();
      self->Names.push_back(name);
      self->Seconds.push_back(0.0);
    }
  }
  void Close()
  {
    const double now = Cpu();
    if (!this->Seconds.empty())
    {
      this->Seconds.back() += now - this->Mark;
    }
    this->Mark = now;
  }
  void Watch(vtkAlgorithm* filter)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&Stages::Progress);
    command->SetClientData(this);
    filter->AddObserver(vtkCommand::ProgressEvent, command);
    this->Mark = Cpu();
  }
};

// The wall clock time at which a filter's eigensolve starts, factorization included: its progress
// text "factorization" serially, "distributed eigensolve" on several ranks.
struct EigensolveStart
{
  double At = -1.0;
  static void Progress(vtkObject* caller, unsigned long, void* data, void*)
  {
    auto* self = static_cast<EigensolveStart*>(data);
    const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
    if (self->At < 0.0 && text &&
      (std::strcmp(text, "factorization") == 0 || std::strstr(text, "eigensolve")))
    {
      self->At = Now();
    }
  }
  void Watch(vtkAlgorithm* filter)
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(&EigensolveStart::Progress);
    command->SetClientData(this);
    filter->AddObserver(vtkCommand::ProgressEvent, command);
  }
};

// The build (vtkLaplaceBeltramiAreaElements) of `input`, stage by stage in CPU seconds.
Stages Build(vtkDataObject* input)
{
  Stages stages;
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  const double start = Cpu();
  stages.Watch(areas);
  areas->SetInputData(input);
  areas->Update();
  stages.Close();
  stages.Total = Cpu() - start;
  return stages;
}

// Every rank's `mine`, one after the other; `offsets` where each rank's begin, `counts` (when
// given) how many each sent.
template <typename T>
std::vector<T> Gather(vtkMPIController* controller, const std::vector<T>& mine,
  std::vector<vtkIdType>& offsets, std::vector<vtkIdType>* counts = nullptr)
{
  const int ranks = controller->GetNumberOfProcesses();
  const vtkIdType count = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> sizes(ranks);
  controller->AllGather(&count, sizes.data(), 1);
  offsets.assign(ranks, 0);
  vtkIdType total = 0;
  for (int r = 0; r < ranks; ++r)
  {
    offsets[r] = total;
    total += sizes[r];
  }
  std::vector<T> all(total);
  controller->AllGatherV(mine.data(), all.data(), count, sizes.data(), offsets.data());
  if (counts)
  {
    *counts = sizes;
  }
  return all;
}

// Per-stage CPU seconds of the serial build (rank 0, whole cloud) and of each rank's share of
// the distributed one, printed by rank 0.
int MeasureStages(vtkMPIController* controller, vtkPolyData* cloud)
{
  const int rank = controller->GetLocalProcessId();
  const int ranks = controller->GetNumberOfProcesses();
  Stages serial;
  if (rank == 0)
  {
    vtkNew<vtkDummyController> dummy;
    vtkMultiProcessController::SetGlobalController(dummy);
    serial = Build(cloud);
    vtkMultiProcessController::SetGlobalController(controller);
  }
  controller->Barrier();
  vtkNew<vtkLaplaceBeltramiDistribute> distribute;
  distribute->SetInputData(cloud);
  distribute->Update();
  controller->Barrier();
  const Stages mine = Build(distribute->GetOutput());
  const double total = mine.Total;
  controller->Barrier();
  // Every rank's stages (names joined by newlines), then their seconds.
  std::string names;
  for (const std::string& name : mine.Names)
  {
    names += name + "\n";
  }
  const std::vector<char> local(names.c_str(), names.c_str() + names.size() + 1);
  std::vector<vtkIdType> offsets, starts, counts;
  const std::vector<char> joined = Gather(controller, local, offsets);
  const std::vector<double> seconds = Gather(controller, mine.Seconds, starts, &counts);
  std::vector<double> totals(ranks);
  controller->AllGather(&total, totals.data(), 1);
  if (rank == 0)
  {
    const double serialTotal = serial.Total;
    std::printf("build (area elements), %lld points, CPU seconds per stage\nserial, rank 0:",
      static_cast<long long>(cloud->GetNumberOfPoints()));
    for (std::size_t j = 0; j < serial.Names.size(); ++j)
    {
      if (!serial.Names[j].empty()) // the time before the first stage is in the total only
      {
        std::printf(" %s %.2f;", serial.Names[j].c_str(), serial.Seconds[j]);
      }
    }
    std::printf(" total %.2f\n", serialTotal);
    double largest = 0.0, sum = 0.0;
    for (int r = 0; r < ranks; ++r)
    {
      std::printf("distributed, rank %d:", r);
      const char* text = joined.data() + offsets[r];
      for (vtkIdType j = 0; j < counts[r]; ++j)
      {
        const char* end = std::strchr(text, '\n');
        if (end > text)
        {
          std::printf(" %.*s %.2f;", static_cast<int>(end - text), text, seconds[starts[r] + j]);
        }
        text = end + 1;
      }
      std::printf(" total %.2f\n", totals[r]);
      largest = std::max(largest, totals[r]);
      sum += totals[r];
    }
    std::printf("ratios to serial: largest rank %.2f, all ranks together %.2f\n",
      largest / serialTotal, sum / serialTotal);
  }
  return 0;
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv, 0);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId();
  const vtkIdType n = argc > 1 ? std::atoll(argv[1]) : 1000000;
  const int pairs = argc > 2 ? std::atoi(argv[2]) : 36;

  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  if (rank == 0)
  {
    std::mt19937 rng(3);
    std::normal_distribution<double> normal;
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double x = normal(rng), y = normal(rng), z = normal(rng);
      const double r = std::sqrt(x * x + y * y + z * z);
      points->SetPoint(i, x / r, y / r, z / r);
    }
  }
  cloud->SetPoints(points);
  if (argc > 3 && std::string(argv[3]) == "stages")
  {
    MeasureStages(controller, cloud);
    vtkMultiProcessController::SetGlobalController(nullptr);
    controller->Finalize();
    return 0;
  }

  controller->Barrier();
  double t0 = Now();
  vtkNew<vtkLaplaceBeltramiDistribute> distribute;
  distribute->SetInputData(cloud);
  distribute->Update();
  controller->Barrier();
  const double tDistribute = Now() - t0;

  t0 = Now();
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputConnection(distribute->GetOutputPort());
  areas->Update();
  controller->Barrier();
  const double tBuild = Now() - t0;

  t0 = Now();
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputConnection(distribute->GetOutputPort());
  eigen->SetNumberOfEigenpairs(pairs);
  EigensolveStart solveStart;
  solveStart.Watch(eigen);
  eigen->Update();
  const double tEnd = Now();
  controller->Barrier();
  const double tEigen = Now() - t0;
  // The eigensolve alone: from its first progress text to the end of this rank's Update (rank 0
  // reports its own; every rank takes part in the distributed solve to its end).
  const double tSolve = solveStart.At >= 0.0 ? tEnd - solveStart.At : -1.0;

  double peak = PeakMegabytes(), maxPeak = 0.0;
  controller->Reduce(&peak, &maxPeak, 1, vtkCommunicator::MAX_OP, 0);
  vtkDataArray* values =
    vtkDataArray::SafeDownCast(eigen->GetOutput()->GetFieldData()->GetArray("Eigenvalues"));
  if (rank == 0)
  {
    std::printf("ranks %d, %lld points, %d pairs: distribute %.2f s, area elements (build) %.2f s, "
                "eigenvectors (operator + eigensolve) %.2f s (eigensolve %.2f s), peak memory of "
                "a rank %.0f MB, eigenvalue %d = %.6f\n",
      controller->GetNumberOfProcesses(), static_cast<long long>(n), pairs, tDistribute, tBuild,
      tEigen, tSolve, maxPeak, pairs - 1, values ? values->GetComponent(pairs - 1, 0) : -1.0);
  }
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return 0;
}
