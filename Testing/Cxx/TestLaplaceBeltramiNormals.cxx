// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiNormals.h"

#include "TestLaplaceBeltramiCloud.h"
#include "lboTestOrientationScan.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkPoints.h"
#include "vtkExecutive.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <iostream>

namespace
{
bool TestSphere()
{
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  LB_CHECK(filter->GetNumberOfNeighbors() == vtkLaplaceBeltramiNormals::FromInput);
  filter->SetInputData(MakeSphereCloud(2000, 3.0));
  filter->Update();
  LB_CHECK(filter->GetNumberOfNeighborsInUse() == 20); // nothing recorded on the input
  vtkPolyData* out = vtkPolyData::SafeDownCast(filter->GetOutput());
  LB_CHECK(out && out->GetNumberOfPoints() == 2000);
  LB_CHECK(out->GetNumberOfVerts() == 2000);
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  LB_CHECK(normals && std::string(normals->GetName()) == "Normals");
  LB_CHECK(normals->GetNumberOfComponents() == 3);
  LB_CHECK(out->GetPointData()->GetArray("Tag"));
  for (vtkIdType i = 0; i < 2000; ++i)
  {
    double n[3], p[3];
    normals->GetTuple(i, n);
    out->GetPoint(i, p);
    // Outward, and radial within half a spacing over the radius (see
    // Core.Normals.SphereNormalsAreRadial).
    const double c = (n[0] * p[0] + n[1] * p[1] + n[2] * p[2]) / 3.0;
    LB_CHECK(c > std::cos(0.5 * std::sqrt(4.0 * M_PI / 2000.0)));
  }
  return true;
}

bool TestEmptyInput()
{
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  vtkNew<vtkPolyData> empty;
  filter->SetInputData(empty);
  filter->Update();
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}

bool TestTooFewPoints()
{
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->SetInputData(MakeSphereCloud(3));
  filter->Update();
  LB_CHECK(observer->GetError());
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}

// The scan of Core.Orientation.* as a vtkPolyData, with the sensor of every point in "Sensor".
vtkSmartPointer<vtkPolyData> ScanCloud(const lbo::shapes::Scan& scan)
{
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> sensor;
  sensor->SetName("Sensor");
  sensor->SetNumberOfComponents(3);
  for (lbo::Index i = 0; i < scan.P.cols(); ++i)
  {
    points->InsertNextPoint(scan.P.col(i).data());
    sensor->InsertNextTuple(scan.Sensors.col(i).data());
  }
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(sensor);
  return cloud;
}

double Flipped(vtkPolyData* out, const lbo::shapes::Scan& scan)
{
  vtkDataArray* normals = out->GetPointData()->GetNormals();
  if (!normals || normals->GetNumberOfTuples() != scan.P.cols())
  {
    return 1.0;
  }
  lbo::Normals n(3, scan.P.cols());
  for (lbo::Index i = 0; i < scan.P.cols(); ++i)
  {
    normals->GetTuple(i, n.col(i).data());
  }
  return lbo::shapes::FlippedFraction(n, scan.True);
}

// Issue 25's target through the filter: at most 0.5 % flipped on the one-sided bumpy scans of
// Core.Orientation.* (range noise of a third of the spacing, a fifth of the points grazing), from
// the Viewpoint position and from a per-point sensor array of two scan positions.
bool TestViewpoint()
{
  const Eigen::Vector3d sensor(-1.0, 0.5, 0.3);
  const lbo::shapes::Scan one = lbo::shapes::BumpyScan(30000, { sensor }, 0.003, 5);
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  filter->SetOrientationToViewpoint();
  filter->SetViewpoint(sensor.data());
  filter->SetInputData(ScanCloud(one));
  filter->Update();
  const double fromPosition = Flipped(filter->GetOutput(), one);
  std::cout << "viewpoint: " << 100.0 * fromPosition << " % flipped\n";
  LB_CHECK(fromPosition <= 0.005);

  const lbo::shapes::Scan two = lbo::shapes::BumpyScan(
    30000, { Eigen::Vector3d(-1.0, 0.3, 0.3), Eigen::Vector3d(2.0, 0.7, 0.25) }, 0.003, 5);
  filter->SetInputData(ScanCloud(two));
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Sensor");
  filter->Update();
  const double fromArray = Flipped(filter->GetOutput(), two);
  std::cout << "sensor array: " << 100.0 * fromArray << " % flipped\n";
  LB_CHECK(fromArray <= 0.005);
  LB_CHECK(filter->GetOutput()->GetPointData()->GetArray("Sensor")); // passed through
  return true;
}

// A sensor array that is not 3 positions: one error, empty output.
bool TestBadSensorArray()
{
  auto cloud = MakeSphereCloud(500);
  vtkNew<vtkDoubleArray> scalar;
  scalar->SetName("Scalar");
  scalar->SetNumberOfTuples(500);
  scalar->Fill(1.0);
  cloud->GetPointData()->AddArray(scalar);
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->SetOrientationToViewpoint();
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Scalar");
  filter->SetInputData(cloud);
  filter->Update();
  LB_CHECK(observer->GetError() &&
    observer->GetErrorMessage().find("3-component") != std::string::npos);
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}

// Input Normals with KeepInputNormals off (default) and Consistent orientation (default): the
// estimated normals take the input's sign point by point. The input is radial with every third
// normal turned inwards; the propagation alone would turn all of them outwards (TestSphere).
bool TestInputNormalSigns()
{
  const vtkIdType n = 2000;
  auto cloud = MakeSphereCloud(n, 3.0);
  vtkNew<vtkDoubleArray> given;
  given->SetName("Normals");
  given->SetNumberOfComponents(3);
  given->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    const double s = (i % 3 == 0 ? -1.0 : 1.0) / 3.0;
    given->SetTuple3(i, s * p[0], s * p[1], s * p[2]);
  }
  cloud->GetPointData()->SetNormals(given);
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  filter->SetInputData(cloud);
  filter->Update();
  vtkDataArray* normals = filter->GetOutput()->GetPointData()->GetNormals();
  LB_CHECK(normals && normals->GetNumberOfTuples() == n);
  bool recomputed = false;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3], b[3];
    normals->GetTuple(i, a);
    given->GetTuple(i, b);
    const double c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    LB_CHECK(c > 0.0);
    recomputed = recomputed || c < 1.0 - 1e-9; // PCA is not exactly radial
  }
  LB_CHECK(recomputed);
  return true;
}

bool TestClamp()
{
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  filter->SetNumberOfNeighbors(1);
  LB_CHECK(filter->GetNumberOfNeighbors() == 3);
  filter->SetOrientation(7);
  LB_CHECK(filter->GetOrientation() == vtkLaplaceBeltramiNormals::TowardsViewpoint);
  return true;
}
}

int TestLaplaceBeltramiNormals(int, char*[])
{
  const bool ok = TestSphere() && TestEmptyInput() && TestTooFewPoints() && TestClamp() &&
    TestViewpoint() && TestBadSensorArray() && TestInputNormalSigns();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
