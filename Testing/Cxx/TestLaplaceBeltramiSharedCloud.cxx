// SPDX-License-Identifier: BSD-3-Clause
// The neighbour structures a filter leaves with its points for the filters downstream
// (Filters/vtkLaplaceBeltramiSharedCloud.h): a chain Normals -> AreaElements -> Operator gives,
// bit for bit, the arrays of each filter run alone on a copy of its input (new points, so built
// anew); the structures are offered only for the same, unchanged points and NumberOfNeighbors;
// after the points change, the chain gives the arrays of a computation on the changed points;
// sharing leaves the points' MTime alone, so the pipeline does not run again; the cells are
// offered for the same settings and normals only.
#include "TestLaplaceBeltramiCloud.h"
#include "TestLaplaceBeltramiInputs.h"

#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#include "vtkLaplaceBeltramiSharedCloud.h"
#include "vtkLaplaceBeltramiStages.h"

#include "vtkDataArray.h"

#include <array>
#include <cstring>
#include <iostream>
#include <random>
#include <string>

namespace
{
// Whether every numeric point array of `a` is in `b` with the same bytes, and the counts match.
bool SameArrays(vtkPolyData* a, vtkPolyData* b)
{
  vtkPointData* pa = a->GetPointData();
  vtkPointData* pb = b->GetPointData();
  LB_CHECK(pa->GetNumberOfArrays() == pb->GetNumberOfArrays());
  for (int k = 0; k < pa->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = pa->GetArray(k);
    vtkDataArray* y = x ? pb->GetArray(x->GetName()) : nullptr;
    LB_CHECK(x && y);
    LB_CHECK(x->GetDataType() == y->GetDataType());
    LB_CHECK(x->GetNumberOfValues() == y->GetNumberOfValues());
    const bool same = std::memcmp(x->GetVoidPointer(0), y->GetVoidPointer(0),
                        x->GetNumberOfValues() * x->GetDataTypeSize()) == 0;
    if (!same)
    {
      std::cerr << "array " << x->GetName() << " differs" << std::endl;
    }
    LB_CHECK(same);
  }
  return true;
}

// The Operator's setting in the chain.
void Curvature(vtkLaplaceBeltramiOperator* op)
{
  op->ComputeMeanCurvatureOn();
}
template <class Filter>
void Defaults(Filter*)
{
}

// A filter alone on a deep copy of `input` (its own points): the recomputation.
template <class Filter>
vtkSmartPointer<vtkPolyData> Alone(vtkPolyData* input, void (*setup)(Filter*) = Defaults<Filter>)
{
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(input);
  vtkNew<Filter> filter;
  setup(filter);
  filter->SetInputData(copy);
  filter->Update();
  return filter->GetOutput();
}

// A jittered sphere with a few coincident points (merged, so the map is not the identity).
vtkSmartPointer<vtkPolyData> MakeJitteredCloud()
{
  auto cloud = MakeSphereCloud(3000);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  vtkPoints* points = cloud->GetPoints();
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    points->SetPoint(i, p[0] + jitter(rng), p[1] + jitter(rng), p[2] + jitter(rng));
  }
  for (vtkIdType i = 0; i < 5; ++i)
  {
    double p[3];
    points->GetPoint(100 * i, p);
    points->SetPoint(100 * i + 1, p);
  }
  points->Modified();
  return cloud;
}

bool Offered(vtkAlgorithm* self, vtkPolyData* data, int neighbors)
{
  vtkLaplaceBeltramiInternals::Geometry g;
  return vtkLaplaceBeltramiInternals::TakeSharedCloud(self, data, neighbors, g) && g.Cloud;
}

bool Run()
{
  auto cloud = MakeJitteredCloud();
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkLaplaceBeltramiOperator> op;
  op->SetInputConnection(areas->GetOutputPort());
  Curvature(op);
  const vtkMTimeType before = cloud->GetMTime();
  op->Update();
  LB_CHECK(op->GetOutput()->GetPointData()->GetArray("MeanCurvature"));

  // Reuse against recomputation, filter by filter.
  LB_CHECK(SameArrays(normals->GetOutput(), Alone<vtkLaplaceBeltramiNormals>(cloud)));
  LB_CHECK(SameArrays(
    areas->GetOutput(), Alone<vtkLaplaceBeltramiAreaElements>(normals->GetOutput())));
  LB_CHECK(SameArrays(op->GetOutput(), Alone(areas->GetOutput(), Curvature)));

  // Offered for the chain's points and NumberOfNeighbors only.
  LB_CHECK(Offered(op, op->GetOutput(), op->GetNumberOfNeighborsInUse()));
  LB_CHECK(Offered(op, cloud, op->GetNumberOfNeighborsInUse()));
  LB_CHECK(!Offered(op, op->GetOutput(), op->GetNumberOfNeighborsInUse() + 1));
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(cloud);
  LB_CHECK(!Offered(op, copy, op->GetNumberOfNeighborsInUse()));

  // AreaElements' cells, with their couplings, offered for the Operator's settings and normals
  // only.
  {
    namespace internals = vtkLaplaceBeltramiInternals;
    internals::Geometry g;
    LB_CHECK(internals::TakeSharedCloud(op, op->GetOutput(), op->GetNumberOfNeighborsInUse(), g));
    internals::EnsureNormals(op, op->GetOutput(), g); // the input's, as the Operator took them
    lbo::CellOptions options = internals::CellOptionsOf(op);
    options.Couplings = true;
    lbo::Cells cells;
    LB_CHECK(internals::TakeSharedCells(op->GetOutput(), g, options, cells));
    LB_CHECK(!cells.Coupling.empty() && cells.Area.size() == static_cast<std::size_t>(g.Size()));
    options.RadiusFactor *= 2.0;
    LB_CHECK(!internals::TakeSharedCells(op->GetOutput(), g, options, cells));
    options = internals::CellOptionsOf(op);
    g.Normals.col(0) = -g.Normals.col(0);
    LB_CHECK(!internals::TakeSharedCells(op->GetOutput(), g, options, cells));
  }

  // Sharing changes nothing the pipeline sees: the points keep their MTime, and a second Update
  // runs nothing.
  LB_CHECK(cloud->GetMTime() == before);
  const vtkMTimeType computed = op->GetOutput()->GetMTime();
  op->Update();
  LB_CHECK(op->GetOutput()->GetMTime() == computed);

  // Changed points: not offered any more, and the chain gives the changed points' arrays.
  vtkDataArray* curvature = op->GetOutput()->GetPointData()->GetArray("MeanCurvature");
  const double h0 = curvature->GetComponent(0, 0);
  double p[3];
  cloud->GetPoints()->GetPoint(0, p);
  cloud->GetPoints()->SetPoint(0, 1.05 * p[0], 1.05 * p[1], 1.05 * p[2]);
  cloud->GetPoints()->Modified();
  LB_CHECK(!Offered(op, cloud, op->GetNumberOfNeighborsInUse()));
  op->Update();
  curvature = op->GetOutput()->GetPointData()->GetArray("MeanCurvature");
  LB_CHECK(curvature->GetComponent(0, 0) != h0);
  LB_CHECK(Offered(op, cloud, op->GetNumberOfNeighborsInUse())); // the chain shared them again
  auto changedNormals = Alone<vtkLaplaceBeltramiNormals>(cloud);
  auto changed = Alone(Alone<vtkLaplaceBeltramiAreaElements>(changedNormals), Curvature);
  LB_CHECK(SameArrays(op->GetOutput(), changed));
  // The three filters alone shared theirs, and only MaxSharedClouds arrays keep them: the
  // oldest, the chain's, went.
  LB_CHECK(!Offered(op, cloud, op->GetNumberOfNeighborsInUse()));
  return true;
}

// A filament (99 points on a line) sticking out of a sphere: AreaElements and the Operator detach
// its points (no two-dimensional cell) on structures of their own (OwnCloud), so the shared ones
// stay as built and the chain still equals the filters alone, bit for bit.
bool RunFilament()
{
  auto sphere = MakeRandomSphereCloud(2000, 8);
  std::vector<std::array<double, 3>> line;
  for (int i = 1; i < 100; ++i)
  {
    line.push_back({ 0.0, 0.0, 1.0 + 0.02 * i });
  }
  auto cloud = AppendCopies(sphere, MakeCloud(line), 0, 99);
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkLaplaceBeltramiOperator> op;
  op->SetInputConnection(areas->GetOutputPort());
  Curvature(op);
  op->Update();
  vtkDataArray* area = areas->GetOutput()->GetPointData()->GetArray("AreaElement");
  LB_CHECK(area && area->GetComponent(2098, 0) == 0.0); // detached
  LB_CHECK(SameArrays(
    areas->GetOutput(), Alone<vtkLaplaceBeltramiAreaElements>(normals->GetOutput())));
  LB_CHECK(SameArrays(op->GetOutput(), Alone(areas->GetOutput(), Curvature)));
  LB_CHECK(SameArrays(normals->GetOutput(), Alone<vtkLaplaceBeltramiNormals>(cloud)));
  return true;
}
}

int TestLaplaceBeltramiSharedCloud(int, char*[])
{
  if (!Run() || !RunFilament())
  {
    return 1;
  }
  std::cout << "shared neighbour structures: chain equals recomputation, changed points rebuilt"
            << std::endl;
  return 0;
}
