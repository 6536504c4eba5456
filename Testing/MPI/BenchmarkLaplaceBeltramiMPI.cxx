// SPDX-License-Identifier: BSD-3-Clause
// Strong scaling of the filters under MPI (not a test; prints figures):
//   mpiexec -n P BenchmarkLaplaceBeltramiMPI [points] [pairs]
// A seeded random cloud on the unit sphere (default 1M points) is made on rank 0, spread by
// vtkLaplaceBeltramiDistribute, and run through vtkLaplaceBeltramiAreaElements (the build: k-NN,
// normals, cells) and vtkLaplaceBeltramiEigenvectors (default 36 pairs: operator and eigensolve;
// on one rank the serial block solver, on several SLEPc). Prints the wall times and the largest
// resident memory of any rank. PETSC_OPTIONS selects the distributed factorization.
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiDistribute.h"
#include "vtkLaplaceBeltramiEigenvectors.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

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
  eigen->Update();
  controller->Barrier();
  const double tEigen = Now() - t0;

  double peak = PeakMegabytes(), maxPeak = 0.0;
  controller->Reduce(&peak, &maxPeak, 1, vtkCommunicator::MAX_OP, 0);
  vtkDataArray* values =
    vtkDataArray::SafeDownCast(eigen->GetOutput()->GetFieldData()->GetArray("Eigenvalues"));
  if (rank == 0)
  {
    std::printf("ranks %d, %lld points, %d pairs: distribute %.2f s, area elements (build) %.2f s, "
                "eigenvectors (operator + eigensolve) %.2f s, peak memory of a rank %.0f MB, "
                "eigenvalue %d = %.6f\n",
      controller->GetNumberOfProcesses(), static_cast<long long>(n), pairs, tDistribute, tBuild,
      tEigen, maxPeak, pairs - 1, values ? values->GetComponent(pairs - 1, 0) : -1.0);
  }
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return 0;
}
