// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiNormals.h"

#include "TestLaplaceBeltramiCloud.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkAbstractArray.h"
#include "vtkMathUtilities.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>

namespace
{
double Total(vtkDataArray* a)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    sum += a->GetComponent(i, 0);
  }
  return sum;
}

// Unit sphere, 8000 points: total area within 1 % of 4 pi (see Core.AreaElements).
bool TestSphereArea()
{
  vtkNew<vtkLaplaceBeltramiAreaElements> filter;
  LB_CHECK(filter->GetNumberOfNeighbors() == vtkLaplaceBeltramiAreaElements::FromInput &&
    filter->GetRadius() == vtkLaplaceBeltramiAreaElements::FromInput);
  LB_CHECK(filter->GetRadiusFactor() == vtkLaplaceBeltramiAreaElements::FromInput);
  filter->SetInputData(MakeSphereCloud(8000));
  filter->Update();
  // Nothing recorded on the input: k = 20 and Radius 0 (RadiusFactor, 3, times the spacing).
  LB_CHECK(filter->GetNumberOfNeighborsInUse() == 20 && filter->GetRadiusInUse() == 0.0);
  LB_CHECK(filter->GetRadiusFactorInUse() == 3.0);
  vtkPointSet* out = filter->GetOutput();
  vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
  LB_CHECK(area && area->GetNumberOfTuples() == 8000);
  LB_CHECK(vtkMathUtilities::FuzzyCompare(Total(area), 4.0 * M_PI, 0.01 * 4.0 * M_PI));
  LB_CHECK(out->GetPointData()->GetNormals());
  LB_CHECK(out->GetPointData()->GetArray("Tag"));
  vtkDataArray* boundary = out->GetPointData()->GetArray("BoundaryPoints");
  LB_CHECK(boundary && boundary->GetRange()[1] == 0.0); // a sphere has no boundary
  LB_CHECK(out->GetFieldData()->GetAbstractArray("AreaMethod"));
  return true;
}

// PBMH on the same sphere: also within 1 % (see Core.Cells.PbmhSphereArea), and recorded.
bool TestPbmh()
{
  vtkNew<vtkLaplaceBeltramiAreaElements> filter;
  filter->SetAreaMethodToPBMH();
  filter->SetInputData(MakeSphereCloud(8000));
  filter->Update();
  vtkPointSet* out = filter->GetOutput();
  LB_CHECK(vtkMathUtilities::FuzzyCompare(Total(out->GetPointData()->GetArray("AreaElement")), 4.0 * M_PI, 0.01 * 4.0 * M_PI));
  LB_CHECK(out->GetFieldData()->GetAbstractArray("AreaMethod")->GetVariantValue(0).ToString() == "PBMH");
  return true;
}

// Geodesic on the same sphere: the chord placement is within 1e-4 of 4 pi (see
// Core.Cells.GeodesicSphereArea), and recorded.
bool TestGeodesic()
{
  vtkNew<vtkLaplaceBeltramiAreaElements> filter;
  filter->SetAreaMethodToGeodesic();
  filter->SetInputData(MakeSphereCloud(8000));
  filter->Update();
  vtkPointSet* out = filter->GetOutput();
  LB_CHECK(vtkMathUtilities::FuzzyCompare(
    Total(out->GetPointData()->GetArray("AreaElement")), 4.0 * M_PI, 1e-4 * 4.0 * M_PI));
  LB_CHECK(
    out->GetFieldData()->GetAbstractArray("AreaMethod")->GetVariantValue(0).ToString() == "Geodesic");
  return true;
}

// Adaptive through the filter: on the clean sphere it is Geodesic's chord up to the curvature
// correction, which vanishes on a sphere but for the quadric fit's own error (Core.Placement.
// CleanSphereIsTheChord: the same cells to 1e-6), so the same areas to that bound, and recorded.
bool TestAdaptive()
{
  vtkNew<vtkLaplaceBeltramiAreaElements> geodesic, adaptive;
  geodesic->SetAreaMethodToGeodesic();
  adaptive->SetAreaMethodToAdaptive();
  vtkSmartPointer<vtkPolyData> cloud = MakeSphereCloud(8000);
  geodesic->SetInputData(cloud);
  adaptive->SetInputData(cloud);
  geodesic->Update();
  adaptive->Update();
  vtkDataArray* g = geodesic->GetOutput()->GetPointData()->GetArray("AreaElement");
  vtkDataArray* a = adaptive->GetOutput()->GetPointData()->GetArray("AreaElement");
  LB_CHECK(g && a && a->GetNumberOfTuples() == g->GetNumberOfTuples());
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    LB_CHECK(std::abs(a->GetComponent(i, 0) - g->GetComponent(i, 0)) <= 1e-6 * g->GetComponent(i, 0));
  }
  LB_CHECK(adaptive->GetOutput()->GetFieldData()->GetAbstractArray("AreaMethod")->GetVariantValue(0).ToString() ==
    "Adaptive");
  return true;
}

// Scaling the cloud by s scales the areas by s^2.
bool TestScale()
{
  vtkNew<vtkLaplaceBeltramiAreaElements> a, b;
  a->SetInputData(MakeSphereCloud(2000, 1.0));
  b->SetInputData(MakeSphereCloud(2000, 250.0));
  a->Update();
  b->Update();
  const double ta = Total(a->GetOutput()->GetPointData()->GetArray("AreaElement"));
  const double tb = Total(b->GetOutput()->GetPointData()->GetArray("AreaElement"));
  LB_CHECK(vtkMathUtilities::FuzzyCompare(tb, 250.0 * 250.0 * ta, 1e-9 * tb));
  return true;
}

// Input normals are used: the normals filter's output gives the same areas (up to the round-off
// of normalising the input normals again).
bool TestUsesInputNormals()
{
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetInputData(MakeSphereCloud(2000));
  vtkNew<vtkLaplaceBeltramiAreaElements> chained, direct;
  chained->SetInputConnection(normals->GetOutputPort());
  direct->SetInputData(MakeSphereCloud(2000));
  chained->Update();
  direct->Update();
  vtkDataArray* x = chained->GetOutput()->GetPointData()->GetArray("AreaElement");
  vtkDataArray* y = direct->GetOutput()->GetPointData()->GetArray("AreaElement");
  for (vtkIdType i = 0; i < 2000; ++i)
  {
    LB_CHECK(vtkMathUtilities::FuzzyCompare(x->GetComponent(i, 0), y->GetComponent(i, 0), 1e-12 * y->GetComponent(i, 0)));
  }
  return true;
}

// A mesh input keeps its cells; only its points are used.
bool TestMeshInput()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(40);
  vtkNew<vtkLaplaceBeltramiAreaElements> filter;
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->Update();
  sphere->Update();
  LB_CHECK(filter->GetOutput()->GetNumberOfCells() == sphere->GetOutput()->GetNumberOfCells());
  LB_CHECK(filter->GetOutput()->GetPointData()->GetArray("AreaElement"));
  return true;
}

bool TestNonFinitePoint()
{
  auto cloud = MakeSphereCloud(100);
  cloud->GetPoints()->SetPoint(7, std::nan(""), 0.0, 0.0);
  vtkNew<vtkLaplaceBeltramiAreaElements> filter;
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->SetInputData(cloud);
  filter->Update();
  LB_CHECK(observer->GetError());
  LB_CHECK(observer->GetErrorMessage().find("non-finite") != std::string::npos);
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}
}

int TestLaplaceBeltramiAreaElements(int, char*[])
{
  const bool ok = TestSphereArea() && TestPbmh() && TestGeodesic() && TestAdaptive() && TestScale() && TestUsesInputNormals() && TestMeshInput() &&
    TestNonFinitePoint();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
