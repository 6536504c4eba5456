// SPDX-License-Identifier: BSD-3-Clause
// Cancelling (SetAbortExecute from a ProgressEvent observer, as ParaView's Cancel does) at every
// stage of every filter: the filter stops promptly, reports no error, leaves a valid (empty)
// output, and runs normally again afterwards.
#include "TestLaplaceBeltramiInputs.h"

#include <chrono>
#include <iostream>
#include <set>

namespace
{
using Clock = std::chrono::steady_clock;

// Records the progress values; aborts at the first one at or above `At` (when At <= 1).
class Canceller : public vtkCommand
{
public:
  static Canceller* New() { return new Canceller; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    const double progress = *static_cast<double*>(data);
    this->Seen.insert(progress);
    if (!this->Fired && progress >= this->At)
    {
      vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
      this->Fired = true;
      this->FiredTime = Clock::now();
    }
  }
  double At = 2.0;
  bool Fired = false;
  Clock::time_point FiredTime;
  std::set<double> Seen;
};

double Seconds(Clock::time_point from, Clock::time_point to)
{
  return std::chrono::duration<double>(to - from).count();
}

// The eigenvector filters get enough pairs that their solve spans many progress events.
void Configure(vtkAlgorithm* filter)
{
  if (auto* eigen = vtkLaplaceBeltramiEigenvectors::SafeDownCast(filter))
  {
    eigen->SetNumberOfEigenpairs(40);
  }
  if (auto* reconstruction = vtkLaplaceBeltramiReconstruction::SafeDownCast(filter))
  {
    reconstruction->SetNumberOfBases(40);
  }
  if (auto* spectral = vtkLaplaceBeltramiSpectralFilter::SafeDownCast(filter))
  {
    spectral->SetNumberOfBases(40);
  }
  if (auto* signatures = vtkLaplaceBeltramiSignatures::SafeDownCast(filter))
  {
    signatures->SetNumberOfEigenpairs(40);
  }
}

// For each filter on 20 000 points: a full run records the progress values and the time; then a
// run is cancelled at each of those values below 1. After the abort the filter must return within
// a fifth of the full run's time (the remaining work is at most one block of 1024 points per
// parallel loop, or one solve of the eigensolver), with no error and no points in the output;
// then a rerun gives the full result.
bool TestCancelEveryStage()
{
  auto cloud = MakeRandomSphereCloud(20000, 41);
  for (const auto& filter : AllFilters())
  {
    Configure(filter);
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
    filter->SetInputData(cloud);
    vtkNew<Canceller> full;
    filter->AddObserver(vtkCommand::ProgressEvent, full);
    const Clock::time_point start = Clock::now();
    filter->Update();
    const double fullTime = Seconds(start, Clock::now());
    filter->RemoveObserver(full);
    const vtkIdType arrays = filter->GetOutput()->GetPointData()->GetNumberOfArrays();
    LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 20000);
    for (const double at : full->Seen)
    {
      if (at >= 1.0)
      {
        continue;
      }
      vtkNew<Canceller> cancel;
      cancel->At = at;
      vtkNew<vtkTest::ErrorObserver> errors;
      filter->AddObserver(vtkCommand::ProgressEvent, cancel);
      filter->AddObserver(vtkCommand::ErrorEvent, errors);
      filter->Modified();
      filter->Update();
      const double latency = Seconds(cancel->FiredTime, Clock::now());
      filter->RemoveObserver(cancel);
      filter->RemoveObserver(errors);
      LB_CHECK(cancel->Fired && !errors->GetError());
      // Nothing, or (cancelled after the last stage, 0.9) everything: never a partial result.
      const vtkIdType points = filter->GetOutput()->GetNumberOfPoints();
      const bool complete = points == 20000 &&
        filter->GetOutput()->GetPointData()->GetNumberOfArrays() == arrays && at >= 0.9;
      if (latency > 0.2 * fullTime || (points != 0 && !complete))
      {
        std::cerr << filter->GetClassName() << " cancelled at " << at << ": returned after "
                  << latency << " s (full run " << fullTime << " s) with "
                  << filter->GetOutput()->GetNumberOfPoints() << " points\n";
        return false;
      }
    }
    // A valid state: the next run is complete.
    filter->SetAbortExecute(0);
    filter->Modified();
    filter->Update();
    LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 20000);
    LB_CHECK(filter->GetOutput()->GetPointData()->GetNumberOfArrays() == arrays);
    // The eigensolve reports progress while it runs (0.7), so it can be cancelled midway.
    if (filter->IsA("vtkLaplaceBeltramiEigenvectors") ||
      filter->IsA("vtkLaplaceBeltramiReconstruction"))
    {
      LB_CHECK(full->Seen.count(0.7) == 1);
    }
  }
  return true;
}
}

int TestLaplaceBeltramiCancel(int, char*[])
{
  return TestCancelEveryStage() ? EXIT_SUCCESS : EXIT_FAILURE;
}
