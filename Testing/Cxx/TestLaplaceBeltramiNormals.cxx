// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiNormals.h"

#include "TestLaplaceBeltramiCloud.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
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
  LB_CHECK(filter->GetNumberOfNeighbors() == 20);
  filter->SetInputData(MakeSphereCloud(2000, 3.0));
  filter->Update();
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

bool TestClamp()
{
  vtkNew<vtkLaplaceBeltramiNormals> filter;
  filter->SetNumberOfNeighbors(1);
  LB_CHECK(filter->GetNumberOfNeighbors() == 3);
  return true;
}
}

int TestLaplaceBeltramiNormals(int, char*[])
{
  const bool ok = TestSphere() && TestEmptyInput() && TestTooFewPoints() && TestClamp();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
