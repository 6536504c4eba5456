// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiOperator.h"

#include "TestLaplaceBeltramiCloud.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace
{
// Mean curvature of the unit sphere (8000 points) is 1 everywhere with outward normals. The
// smoothed finite-volume Delta x is within 7/6 lambda h^2 = 0.37 % in L2 (see
// Core.Apply.SmoothedFiniteVolumeOnUniformSphere); pointwise 1 % is required.
bool TestSphereMeanCurvature()
{
  vtkNew<vtkLaplaceBeltramiOperator> filter;
  LB_CHECK(filter->GetComputeMeanCurvature() && filter->GetSmoothing());
  filter->SetInputData(MakeSphereCloud(8000));
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
  filter->Update();
  vtkPointData* pd = filter->GetOutput()->GetPointData();
  vtkDataArray* h = pd->GetArray("MeanCurvature");
  vtkDataArray* hn = pd->GetArray("MeanCurvatureNormal");
  LB_CHECK(h && hn && hn->GetNumberOfComponents() == 3);
  LB_CHECK(pd->GetArray("Tag_Laplacian") && pd->GetArray("Tag"));
  for (vtkIdType i = 0; i < h->GetNumberOfTuples(); ++i)
  {
    LB_CHECK(std::abs(h->GetComponent(i, 0) - 1.0) < 0.01);
  }
  return true;
}

// Scaling the sphere by s divides the mean curvature by s. At 2000 points the smoothing bias
// bound 7/6 lambda h^2 (lambda = 2, h^2 = 4 pi / 2000) is 1.5 %.
bool TestScale()
{
  vtkNew<vtkLaplaceBeltramiOperator> filter;
  filter->SetInputData(MakeSphereCloud(2000, 20.0));
  filter->Update();
  vtkDataArray* h = filter->GetOutput()->GetPointData()->GetArray("MeanCurvature");
  double mean = 0.0;
  for (vtkIdType i = 0; i < h->GetNumberOfTuples(); ++i)
  {
    mean += h->GetComponent(i, 0) / h->GetNumberOfTuples();
  }
  LB_CHECK(std::abs(mean * 20.0 - 1.0) < 7.0 / 6.0 * 2.0 * 4.0 * M_PI / 2000.0);
  return true;
}

// The exported matrix: symmetric CSR with zero row sums, and A^-1 S x reproduces -Delta x, with
// A = diag(StiffnessMass) on the rows' points StiffnessPointIds. With `copies` exact copies of
// points appended, the rows are the 500 distinct points and a row's mass is the sum of its
// copies' AreaElement.
bool TestExport(int copies)
{
  vtkSmartPointer<vtkPolyData> cloud = MakeSphereCloud(500);
  for (int c = 0; c < copies; ++c)
  {
    double x[3];
    cloud->GetPoints()->GetPoint(7 + 40 * c, x);
    cloud->GetPoints()->InsertNextPoint(x);
    cloud->GetPointData()->GetArray("Tag")->InsertNextTuple1(-1.0);
  }
  vtkNew<vtkLaplaceBeltramiOperator> filter;
  filter->ExportOperatorOn();
  filter->SmoothingOff();
  filter->SetInputData(cloud);
  vtkObject::GlobalWarningDisplayOff(); // the coincident points' warning
  filter->Update();
  vtkObject::GlobalWarningDisplayOn();
  vtkPointSet* out = filter->GetOutput();
  vtkDataArray* offsets = out->GetFieldData()->GetArray("StiffnessRowOffsets");
  vtkDataArray* columns = out->GetFieldData()->GetArray("StiffnessColumns");
  vtkDataArray* values = out->GetFieldData()->GetArray("StiffnessValues");
  vtkDataArray* ids = out->GetFieldData()->GetArray("StiffnessPointIds");
  vtkDataArray* mass = out->GetFieldData()->GetArray("StiffnessMass");
  vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
  vtkDataArray* hn = out->GetPointData()->GetArray("MeanCurvatureNormal");
  LB_CHECK(offsets && columns && values && ids && mass && area && hn);
  LB_CHECK(offsets->GetNumberOfTuples() == 501 && ids->GetNumberOfTuples() == 500 &&
    mass->GetNumberOfTuples() == 500);
  for (vtkIdType i = 0; i < 500; ++i)
  {
    // The copies come after the sphere: the rows are its points, in order.
    LB_CHECK(ids->GetComponent(i, 0) == i);
    double copiesArea = area->GetComponent(i, 0);
    for (int c = 0; c < copies; ++c)
    {
      copiesArea += i == 7 + 40 * c ? area->GetComponent(500 + c, 0) : 0.0;
    }
    // Shares of 1 or 1/2 (a power of two) of the mass, added back: exact.
    LB_CHECK(mass->GetComponent(i, 0) == copiesArea);
    double rowSum = 0.0, diagonal = 0.0, sx = 0.0;
    for (vtkIdType k = static_cast<vtkIdType>(offsets->GetComponent(i, 0));
         k < static_cast<vtkIdType>(offsets->GetComponent(i + 1, 0)); ++k)
    {
      const vtkIdType j = static_cast<vtkIdType>(columns->GetComponent(k, 0));
      rowSum += values->GetComponent(k, 0);
      diagonal = j == i ? values->GetComponent(k, 0) : diagonal;
      sx += values->GetComponent(k, 0) *
        out->GetPoint(static_cast<vtkIdType>(ids->GetComponent(j, 0)))[0];
    }
    LB_CHECK(std::abs(rowSum) < 1e-12 * diagonal);
    // MeanCurvatureNormal = -Delta x / 2 = A^-1 S x / 2 without smoothing.
    LB_CHECK(std::abs(sx / mass->GetComponent(i, 0) / 2.0 - hn->GetComponent(i, 0)) < 1e-9 * (1.0 + std::abs(hn->GetComponent(i, 0))));
  }
  return true;
}

bool TestNothingToDo()
{
  vtkNew<vtkLaplaceBeltramiOperator> filter;
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->ComputeMeanCurvatureOff();
  filter->SetInputData(MakeSphereCloud(100));
  filter->Update();
  LB_CHECK(observer->GetError());
  return true;
}

// MeanCurvatureColorRange is [-m, m], m the 98th percentile of |MeanCurvature| over the points
// with area: on a unit sphere with a bump of 20 points pushed out by 0.05 (about one spacing: H there far from 1),
// m stays near the sphere's H = 1 while the data range reaches out to the bump.
bool TestColorRange()
{
  vtkSmartPointer<vtkPolyData> cloud = MakeSphereCloud(4000);
  for (vtkIdType i = 0; i < 20; ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    cloud->GetPoints()->SetPoint(i, 1.05 * p[0], 1.05 * p[1], 1.05 * p[2]);
  }
  vtkNew<vtkLaplaceBeltramiOperator> filter;
  filter->SetInputData(cloud);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  vtkDataArray* range = out->GetFieldData()->GetArray("MeanCurvatureColorRange");
  vtkDataArray* h = out->GetPointData()->GetArray("MeanCurvature");
  vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
  LB_CHECK(range && h && area && range->GetNumberOfTuples() == 2);
  std::vector<double> magnitude;
  double largest = 0.0;
  for (vtkIdType i = 0; i < h->GetNumberOfTuples(); ++i)
  {
    largest = std::max(largest, std::abs(h->GetComponent(i, 0)));
    if (area->GetComponent(i, 0) > 0.0)
    {
      magnitude.push_back(std::abs(h->GetComponent(i, 0)));
    }
  }
  std::sort(magnitude.begin(), magnitude.end());
  const double m = magnitude[static_cast<std::size_t>(0.98 * (magnitude.size() - 1))];
  LB_CHECK(range->GetComponent(0, 0) == -m && range->GetComponent(1, 0) == m);
  // The sphere's H = 1 within the operator's error at 4000 points (a few percent), and the
  // bump's extreme values beyond it: the robust range leaves them out.
  LB_CHECK(std::abs(m - 1.0) < 0.1 && largest > 1.5 * m);
  return true;
}
}

int TestLaplaceBeltramiOperator(int, char*[])
{
  const bool ok = TestSphereMeanCurvature() && TestScale() && TestExport(0) && TestExport(10) && TestNothingToDo() &&
    TestColorRange();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
