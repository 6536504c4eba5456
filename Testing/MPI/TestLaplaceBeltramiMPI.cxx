// SPDX-License-Identifier: BSD-3-Clause
// The filters on a cloud distributed over the MPI ranks (run by mpiexec with 1, 2 and 3 ranks):
// on every rank's owned points the distributed results must equal those of the serial run on
// the whole cloud. Round-off is all that differs (the pieces centre their coordinates on their
// own middle and sum in their own order), so the bounds are round-off bounds: 1e-12 relative for
// the point arrays (the target; the sums behind them have at most a few hundred terms of
// the array's magnitude, each rounded at 1.1e-16) and 1e-9 for the eigenvalues (the eigensolvers'
// residual tolerance 1e-10 bounds the Ritz values' error by its square times the spectrum's
// scale; 1e-9 relative is the target). Eigenvectors are compared as subspaces of each
// eigenvalue cluster (degenerate on the sphere: any basis of the subspace is right) and, for
// simple eigenvalues, as vectors with the serial sign convention; their error is bounded by the
// residual tolerance over the relative gap to the rest of the spectrum, here 1e-10 / 1e-3 = 1e-7.
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiDistribute.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"

#include "../Cxx/TestLaplaceBeltramiCloud.h"

#include "vtkDataObject.h"
#include "vtkDummyController.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkMPIController.h"
#include "vtkTable.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace
{
vtkMPIController* Controller = nullptr;

double AllMax(double v)
{
  double r = v;
  Controller->AllReduce(&v, &r, 1, vtkCommunicator::MAX_OP);
  return r;
}

double AllSum(double v)
{
  double r = v;
  Controller->AllReduce(&v, &r, 1, vtkCommunicator::SUM_OP);
  return r;
}

// z = 0.3 sin(2x) cos(2y) over [-1, 1]^2, n jittered grid points: a surface with a boundary.
vtkSmartPointer<vtkPolyData> MakeOpenSurface(int side)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < side; ++i)
  {
    for (int j = 0; j < side; ++j)
    {
      const double x = -1.0 + 2.0 * (i + 0.5 + jitter(rng)) / side;
      const double y = -1.0 + 2.0 * (j + 0.5 + jitter(rng)) / side;
      points->InsertNextPoint(x, y, 0.3 * std::sin(2.0 * x) * std::cos(2.0 * y));
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

// n random points on the unit sphere, four times denser around the north pole than the south:
// the density 1 + 1.5 (1 + z) by rejection.
vtkSmartPointer<vtkPolyData> MakeNonUniform(vtkIdType n)
{
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  while (points->GetNumberOfPoints() < n)
  {
    double x = normal(rng), y = normal(rng), z = normal(rng);
    const double r = std::sqrt(x * x + y * y + z * z);
    x /= r;
    y /= r;
    z /= r;
    if (uniform(rng) * 4.0 < 1.0 + 1.5 * (1.0 + z))
    {
      points->InsertNextPoint(x, y, z);
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}

// Adds the scalar "F" = x y + z^2 for the operator.
void AddFunction(vtkPolyData* cloud)
{
  vtkNew<vtkDoubleArray> f;
  f->SetName("F");
  f->SetNumberOfTuples(cloud->GetNumberOfPoints());
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    double x[3];
    cloud->GetPoint(i, x);
    f->SetValue(i, x[0] * x[1] + x[2] * x[2]);
  }
  cloud->GetPointData()->AddArray(f);
}

struct Results
{
  vtkSmartPointer<vtkPointSet> Normals, Areas, Operator, Eigen;
};

Results RunAll(vtkDataObject* cloud, int pairs)
{
  Results r;
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetInputData(cloud);
  normals->Update();
  r.Normals = vtkPointSet::SafeDownCast(normals->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputData(cloud);
  areas->Update();
  r.Areas = vtkPointSet::SafeDownCast(areas->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiOperator> op;
  op->SetInputData(cloud);
  op->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  op->Update();
  r.Operator = vtkPointSet::SafeDownCast(op->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(cloud);
  eigen->SetNumberOfEigenpairs(pairs);
  eigen->Update();
  r.Eigen = vtkPointSet::SafeDownCast(eigen->GetOutputDataObject(0));
  return r;
}

// max over owned points |distributed - serial| / max |serial| of the array (all components).
double ArrayDifference(vtkPointSet* serial, vtkPointSet* piece, const char* name, bool& missing)
{
  vtkDataArray* s = serial->GetPointData()->GetArray(name);
  vtkDataArray* d = piece->GetPointData()->GetArray(name);
  auto* ids = vtkIdTypeArray::SafeDownCast(piece->GetPointData()->GetGlobalIds());
  int bad = !s || (piece->GetNumberOfPoints() > 0 && (!d || !ids));
  bad = static_cast<int>(AllMax(bad));
  if (bad)
  {
    missing = true;
    return 1.0;
  }
  double scale = 0.0, diff = 0.0;
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < s->GetNumberOfComponents(); ++c)
    {
      scale = std::max(scale, std::abs(s->GetComponent(i, c)));
    }
  }
  for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
  {
    const vtkIdType g = ids->GetValue(i);
    for (int c = 0; c < s->GetNumberOfComponents(); ++c)
    {
      diff = std::max(diff, std::abs(d->GetComponent(i, c) - s->GetComponent(g, c)));
    }
  }
  return AllMax(diff) / (scale > 0.0 ? scale : 1.0);
}

bool CheckShape(const char* shape, vtkSmartPointer<vtkPolyData> cloud, int pairs)
{
  const int rank = Controller->GetLocalProcessId();
  AddFunction(cloud);
  // Serial reference on every rank: the filters see a one-process controller.
  vtkNew<vtkDummyController> dummy;
  vtkMultiProcessController::SetGlobalController(dummy);
  const Results serial = RunAll(cloud, pairs);
  vtkMultiProcessController::SetGlobalController(Controller);

  // The cloud on rank 0 only (as a serial reader gives it), spread over the ranks.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkLaplaceBeltramiDistribute> distribute;
  distribute->SetInputData(rank == 0 ? cloud.Get() : empty.Get());
  distribute->Update();
  vtkPolyData* piece = distribute->GetOutput();
  const double total = AllSum(piece->GetNumberOfPoints());
  bool ok = total == cloud->GetNumberOfPoints();
  const Results distributed = RunAll(piece, pairs);

  bool missing = false;
  const double normals = ArrayDifference(serial.Normals, distributed.Normals, "Normals", missing);
  const double areas = ArrayDifference(serial.Areas, distributed.Areas, "AreaElement", missing);
  const double boundary =
    ArrayDifference(serial.Areas, distributed.Areas, "BoundaryPoints", missing);
  const double laplacian =
    ArrayDifference(serial.Operator, distributed.Operator, "F_Laplacian", missing);
  const double curvature =
    ArrayDifference(serial.Operator, distributed.Operator, "MeanCurvature", missing);
  const double eigenAreas =
    ArrayDifference(serial.Eigen, distributed.Eigen, "AreaElement", missing);

#if !defined(LAPLACEBELTRAMI_HAVE_SLEPC)
  // A build without PETSc/SLEPc: the distributed eigensolve is refused (an error, empty output).
  if (Controller->GetNumberOfProcesses() > 1)
  {
    const bool refused = AllMax(distributed.Eigen->GetNumberOfPoints()) == 0.0;
    if (rank == 0)
    {
      std::printf("%-12s ranks %d: Normals %.2e, AreaElement %.2e, BoundaryPoints %.2e, "
                  "F_Laplacian %.2e, MeanCurvature %.2e; eigensolve refused: %s\n",
        shape, Controller->GetNumberOfProcesses(), normals, areas, boundary, laplacian, curvature,
        refused ? "yes" : "NO");
    }
    return ok && refused && !missing && normals <= 1e-12 && areas <= 1e-12 && boundary == 0.0 &&
           laplacian <= 1e-12 && curvature <= 1e-12;
  }
#endif
  // Eigenvalues: the same on every rank, equal to serial.
  auto* sv = vtkDataArray::SafeDownCast(serial.Eigen->GetFieldData()->GetArray("Eigenvalues"));
  auto* dv = vtkDataArray::SafeDownCast(distributed.Eigen->GetFieldData()->GetArray("Eigenvalues"));
  double values = 1.0;
  if (sv && dv && sv->GetNumberOfTuples() == pairs && dv->GetNumberOfTuples() == pairs)
  {
    const double top = sv->GetComponent(pairs - 1, 0);
    values = 0.0;
    for (int j = 0; j < pairs; ++j)
    {
      const double s = sv->GetComponent(j, 0);
      values =
        std::max(values, std::abs(dv->GetComponent(j, 0) - s) / std::max(std::abs(s), 1e-3 * top));
    }
  }
  values = AllMax(values);
  // Eigenvectors: clusters of eigenvalues within 1e-3 relative; per cluster the A-weighted
  // overlaps G = V_serial^T A V_distributed (over the owned points, summed over the ranks) must
  // be orthogonal, |G^T G - I| small; a simple eigenvalue's G is 1 with the sign convention.
  auto* ids = vtkIdTypeArray::SafeDownCast(distributed.Eigen->GetPointData()->GetGlobalIds());
  vtkDataArray* area = distributed.Eigen->GetPointData()->GetArray("AreaElement");
  double vectors = 0.0, signs = 0.0;
  for (int j = 0; sv && j < pairs;)
  {
    int end = j + 1;
    while (end < pairs && sv->GetComponent(end, 0) - sv->GetComponent(end - 1, 0) <
                            1e-3 * std::max(1.0, sv->GetComponent(end, 0)))
    {
      ++end;
    }
    const int m = end - j;
    std::vector<double> overlap(m * m, 0.0), all(m * m, 0.0);
    for (int a = 0; a < m; ++a)
    {
      char sname[32];
      std::snprintf(sname, sizeof(sname), "Eigenvector_%03d", j + a);
      vtkDataArray* s = serial.Eigen->GetPointData()->GetArray(sname);
      for (int b = 0; b < m; ++b)
      {
        char dname[32];
        std::snprintf(dname, sizeof(dname), "Eigenvector_%03d", j + b);
        vtkDataArray* d = distributed.Eigen->GetPointData()->GetArray(dname);
        for (vtkIdType i = 0; s && d && ids && area && i < piece->GetNumberOfPoints(); ++i)
        {
          overlap[a * m + b] +=
            area->GetComponent(i, 0) * s->GetComponent(ids->GetValue(i), 0) * d->GetComponent(i, 0);
        }
      }
    }
    Controller->AllReduce(overlap.data(), all.data(), m * m, vtkCommunicator::SUM_OP);
    for (int a = 0; a < m; ++a)
    {
      for (int b = 0; b < m; ++b)
      {
        double gtg = 0.0;
        for (int c = 0; c < m; ++c)
        {
          gtg += all[c * m + a] * all[c * m + b];
        }
        vectors = std::max(vectors, std::abs(gtg - (a == b ? 1.0 : 0.0)));
      }
    }
    if (m == 1)
    {
      signs = std::max(signs, std::abs(all[0] - 1.0));
    }
    j = end;
  }
  if (rank == 0)
  {
    std::printf("%-12s ranks %d, %d points: relative differences to serial: Normals %.2e, "
                "AreaElement %.2e, BoundaryPoints %.2e, F_Laplacian %.2e, MeanCurvature %.2e, "
                "eigen AreaElement %.2e, Eigenvalues %.2e, eigenspaces %.2e, simple vectors %.2e\n",
      shape, Controller->GetNumberOfProcesses(), static_cast<int>(total), normals, areas, boundary,
      laplacian, curvature, eigenAreas, values, vectors, signs);
  }
  ok = ok && !missing && normals <= 1e-12 && areas <= 1e-12 && boundary == 0.0 &&
       laplacian <= 1e-12 && curvature <= 1e-12 && eigenAreas <= 1e-12 && values <= 1e-9 &&
       vectors <= 1e-7 && signs <= 1e-7;
  if (!ok && rank == 0)
  {
    std::printf("%s: FAILED\n", shape);
  }
  return ok;
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv, 0);
  vtkMultiProcessController::SetGlobalController(controller);
  Controller = controller;
  bool ok = CheckShape("sphere", MakeSphereCloud(2000), 16);
  ok = CheckShape("open surface", MakeOpenSurface(40), 12) && ok;
  ok = CheckShape("non-uniform", MakeNonUniform(2000), 12) && ok;
  int failed = ok ? 0 : 1, any = 0;
  controller->AllReduce(&failed, &any, 1, vtkCommunicator::MAX_OP);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return any;
}
