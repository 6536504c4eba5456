// SPDX-License-Identifier: BSD-3-Clause
// The clouds of TestLaplaceBeltramiMPI (an open surface, a non-uniform sphere, a scan-like sphere
// with copies and outliers), the pieces the test deals them into beside those of
// vtkLaplaceBeltramiDistribute (Interleaved, CopiesApart), the arrays the filters read (F,
// Source), and every filter run once on a cloud (RunAll), serially or distributed alike.
#include "TestLaplaceBeltramiMPI.h"

#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiGeodesicDistance.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#include "vtkLaplaceBeltramiReconstruction.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "../Cxx/TestLaplaceBeltramiCloud.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <cmath>
#include <functional>
#include <numeric>
#include <random>

namespace lboMPITest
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

vtkSmartPointer<vtkPolyData> MakeScanLike()
{
  vtkSmartPointer<vtkPolyData> cloud = MakeSphereCloud(2000);
  vtkPoints* points = cloud->GetPoints();
  vtkDataArray* tag = cloud->GetPointData()->GetArray("Tag");
  auto copy = [&](vtkIdType i, double offset)
  {
    double x[3];
    points->GetPoint(i, x);
    x[0] += offset;
    points->InsertNextPoint(x);
    tag->InsertNextTuple1(tag->GetTuple1(i));
  };
  for (vtkIdType i = 0; i < 60; ++i)
  {
    copy(7 + 33 * i, 0.0);
  }
  for (vtkIdType i = 0; i < 10; ++i)
  {
    copy(7 + 33 * i, 0.0);
  }
  for (vtkIdType i = 0; i < 20; ++i)
  {
    copy(20 + 97 * i, 1e-9);
  }
  points->InsertNextPoint(3.0, 0.0, 0.0);
  points->InsertNextPoint(0.0, -3.0, 0.0);
  tag->InsertNextTuple1(-1.0);
  tag->InsertNextTuple1(-1.0);
  return cloud;
}

namespace
{
// This rank's points of `cloud` with their arrays, global ids i: the points i with
// rankOf(i) = rank.
vtkSmartPointer<vtkPolyData> Pieces(vtkPolyData* cloud, const std::function<int(vtkIdType)>& rankOf)
{
  const int rank = Controller->GetLocalProcessId();
  vtkNew<vtkIdList> mine;
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    if (rankOf(i) == rank)
    {
      mine->InsertNextId(i);
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  cloud->GetPoints()->GetPoints(mine, points);
  auto piece = vtkSmartPointer<vtkPolyData>::New();
  piece->SetPoints(points);
  piece->GetPointData()->CopyAllocate(cloud->GetPointData(), mine->GetNumberOfIds());
  vtkNew<vtkIdList> to;
  to->SetNumberOfIds(mine->GetNumberOfIds());
  std::iota(to->begin(), to->end(), vtkIdType(0));
  piece->GetPointData()->CopyData(cloud->GetPointData(), mine, to);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("GlobalPointIds");
  for (vtkIdType k = 0; k < mine->GetNumberOfIds(); ++k)
  {
    ids->InsertNextValue(mine->GetId(k));
  }
  piece->GetPointData()->SetGlobalIds(ids);
  return piece;
}
}

vtkSmartPointer<vtkPolyData> Interleaved(vtkPolyData* cloud)
{
  const int ranks = Controller->GetNumberOfProcesses();
  return Pieces(cloud, [ranks](vtkIdType i) { return static_cast<int>(i % ranks); });
}

vtkSmartPointer<vtkPolyData> CopiesApart(vtkPolyData* cloud)
{
  const int ranks = Controller->GetNumberOfProcesses();
  return Pieces(cloud, [ranks](vtkIdType i)
    { return ranks == 1 ? 0 : i >= 2000 ? ranks - 1 : static_cast<int>(i % (ranks - 1)); });
}

void AddSources(vtkPolyData* cloud)
{
  vtkNew<vtkDoubleArray> source;
  source->SetName("Source");
  source->SetNumberOfTuples(cloud->GetNumberOfPoints());
  source->Fill(0.0);
  source->SetValue(0, 1.0);
  source->SetValue(cloud->GetNumberOfPoints() / 2, 1.0);
  cloud->GetPointData()->AddArray(source);
}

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

namespace
{
vtkSmartPointer<vtkPointSet> Filter(vtkDataObject* input, int bases, int transfer)
{
  vtkNew<vtkLaplaceBeltramiSpectralFilter> filter;
  filter->SetInputData(input);
  filter->SetNumberOfBases(bases);
  filter->SetTransfer(transfer);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  filter->Update();
  return vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
}

vtkSmartPointer<vtkPointSet> Implicit(vtkDataObject* input, int steps)
{
  vtkNew<vtkLaplaceBeltramiSpectralFilter> filter;
  filter->SetInputData(input);
  filter->SetMethodToImplicit();
  filter->SetTransferToHeat();
  filter->SetImplicitSteps(steps);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  filter->Update();
  return vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
}

vtkSmartPointer<vtkPointSet> Geodesic(vtkDataObject* input)
{
  vtkNew<vtkLaplaceBeltramiGeodesicDistance> filter;
  filter->SetInputData(input);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Source");
  filter->Update();
  return vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
}

vtkSmartPointer<vtkPointSet> Signatures(vtkDataObject* input, int pairs)
{
  vtkNew<vtkLaplaceBeltramiSignatures> signatures;
  signatures->SetInputData(input);
  signatures->SetNumberOfEigenpairs(pairs);
  signatures->SetNumberOfTimes(8);
  signatures->SetNumberOfEnergies(8);
  signatures->SetNumberOfGPSComponents(pairs);
  signatures->Update();
  return vtkPointSet::SafeDownCast(signatures->GetOutputDataObject(0));
}

// Reconstruction of the points and of "F" from `bases` eigenvectors of `input` (computed, or
// the input's Eigenvector_ arrays when it has them).
vtkSmartPointer<vtkPointSet> Reconstruct(vtkDataObject* input, int bases)
{
  vtkNew<vtkLaplaceBeltramiReconstruction> reconstruction;
  reconstruction->SetInputData(input);
  reconstruction->SetNumberOfBases(bases);
  reconstruction->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  reconstruction->Update();
  return vtkPointSet::SafeDownCast(reconstruction->GetOutputDataObject(0));
}
}

Results RunAll(vtkDataObject* cloud, int pairs)
{
  Results r;
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetInputData(cloud);
  normals->Update();
  r.Normals = vtkPointSet::SafeDownCast(normals->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiNormals> centroid;
  centroid->SetInputData(cloud);
  centroid->SetOrientationToCentroid();
  centroid->Update();
  r.CentroidNormals = vtkPointSet::SafeDownCast(centroid->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputData(cloud);
  areas->Update();
  r.Areas = vtkPointSet::SafeDownCast(areas->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiAreaElements> onNormals;
  onNormals->SetInputData(r.Normals);
  onNormals->Update();
  r.AreasOnNormals = vtkPointSet::SafeDownCast(onNormals->GetOutputDataObject(0));
  vtkNew<vtkLaplaceBeltramiOperator> unsmoothed;
  unsmoothed->SetInputData(cloud);
  unsmoothed->SetSmoothing(false);
  unsmoothed->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "F");
  unsmoothed->Update();
  r.Unsmoothed = vtkPointSet::SafeDownCast(unsmoothed->GetOutputDataObject(0));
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
  r.Reconstruction = Reconstruct(cloud, pairs);
  r.FromEigen = Reconstruct(r.Eigen, pairs);
  r.LowPass = Filter(cloud, pairs, vtkLaplaceBeltramiSpectralFilter::LowPass);
  r.Heat = Filter(r.Eigen, pairs, vtkLaplaceBeltramiSpectralFilter::Heat);
  r.Band = Filter(r.Eigen, pairs, vtkLaplaceBeltramiSpectralFilter::BandGain);
  r.Signatures = Signatures(cloud, pairs);
  r.SignaturesFromEigen = Signatures(r.Eigen, pairs);
  r.Implicit = Implicit(cloud, 1);
  r.Implicit3 = Implicit(cloud, 3);
  r.Geodesic = Geodesic(cloud);
  return r;
}
}
