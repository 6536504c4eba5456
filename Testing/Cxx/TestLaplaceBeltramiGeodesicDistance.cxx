// SPDX-License-Identifier: BSD-3-Clause
// vtkLaplaceBeltramiGeodesicDistance: great-circle distance on the unit sphere, reuse of the
// factorizations when only the sources change, bad source arrays. Convergence and the folded
// squares are checked in Core.Geodesic.*.
#include "vtkLaplaceBeltramiGeodesicDistance.h"

#include "TestLaplaceBeltramiInputs.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace
{
// Mean |phi - d| / pi from the sources marked in `source` (exact: the nearest great circle).
double MeanError(vtkPointSet* out, vtkDataArray* source)
{
  vtkDataArray* phi = out->GetPointData()->GetArray("GeodesicDistance");
  double sum = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    double exact = M_PI;
    for (vtkIdType s = 0; s < out->GetNumberOfPoints(); ++s)
    {
      if (source->GetComponent(s, 0) != 0.0)
      {
        double q[3];
        out->GetPoint(s, q);
        const double dot = p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
        exact = std::min(exact, std::acos(std::max(-1.0, std::min(1.0, dot))));
      }
    }
    sum += std::abs(phi->GetComponent(i, 0) - exact);
  }
  return sum / (M_PI * out->GetNumberOfPoints());
}

// 4000 Fibonacci points: Core.Geodesic.SphereGreatCircleDistanceConverges measures 1.5 % at 2000
// points and first-order convergence, so the error must stay below that.
bool TestSphereAndReuse()
{
  auto cloud = MakeSphereCloud(4000);
  vtkNew<vtkDoubleArray> source;
  source->SetName("Source");
  source->SetNumberOfTuples(4000);
  source->Fill(0.0);
  source->SetValue(0, 1.0);
  cloud->GetPointData()->AddArray(source);
  vtkNew<vtkLaplaceBeltramiGeodesicDistance> filter;
  LB_CHECK(filter->GetTimeFactor() == 1.0 && filter->GetNumberOfFactorizations() == 0);
  filter->SetInputData(cloud);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Source");
  filter->Update();
  const double one = MeanError(filter->GetOutput(), source);
  std::cout << "one source: mean error " << 100.0 * one << " % of pi\n";
  LB_CHECK(one < 0.015);
  LB_CHECK(PassesThrough(cloud, filter->GetOutput()));
  LB_CHECK(filter->GetOutput()->GetFieldData()->GetArray("HeatTime"));

  // New sources (the south pole too): no new factorization, and the distance to the nearer one.
  source->SetValue(3999, 1.0);
  source->Modified();
  filter->Update();
  LB_CHECK(filter->GetNumberOfFactorizations() == 1);
  const double two = MeanError(filter->GetOutput(), source);
  std::cout << "two sources: mean error " << 100.0 * two << " % of pi\n";
  LB_CHECK(two < 0.015);
  // A new setting rebuilds.
  filter->SetTimeFactor(2.0);
  filter->Update();
  LB_CHECK(filter->GetNumberOfFactorizations() == 2);
  return true;
}

// Issue 25's target through the filter at its defaults: 8000 i.i.d. random points on the unit
// sphere from the highest one, mean |phi - d| / d over the points more than 0.3 rad away at most
// 1 % (Core.Geodesic.IrregularSpheresWithinTarget checks the same on the core's operator).
bool TestRandomSphereTarget()
{
  const vtkIdType n = 8000;
  auto cloud = MakeRandomSphereCloud(n, 7);
  vtkIdType top = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    top = cloud->GetPoint(i)[2] > cloud->GetPoint(top)[2] ? i : top;
  }
  vtkNew<vtkDoubleArray> source;
  source->SetName("Source");
  source->SetNumberOfTuples(n);
  source->Fill(0.0);
  source->SetValue(top, 1.0);
  cloud->GetPointData()->AddArray(source);
  vtkNew<vtkLaplaceBeltramiGeodesicDistance> filter;
  filter->SetInputData(cloud);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Source");
  filter->Update();
  vtkDataArray* phi = filter->GetOutput()->GetPointData()->GetArray("GeodesicDistance");
  LB_CHECK(phi && phi->GetNumberOfTuples() == n);
  double q[3], sum = 0.0;
  cloud->GetPoint(top, q);
  vtkIdType count = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    const double d =
      std::acos(std::max(-1.0, std::min(1.0, p[0] * q[0] + p[1] * q[1] + p[2] * q[2])));
    if (d > 0.3)
    {
      sum += std::abs(phi->GetComponent(i, 0) - d) / d;
      ++count;
    }
  }
  const double error = sum / static_cast<double>(count);
  std::cout << "random sphere 8000: mean relative error " << 100.0 * error << " %\n";
  LB_CHECK(error <= 0.01);
  return true;
}

bool TestBadSources()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkLaplaceBeltramiGeodesicDistance> filter;
  RunObserved(filter, MakeSphereCloud(500), observer);
  LB_CHECK(observer->GetError() &&
           observer->GetErrorMessage().find("no source array") != std::string::npos);
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  auto cloud = MakeSphereCloud(500);
  vtkNew<vtkDoubleArray> zero;
  zero->SetName("Zero");
  zero->SetNumberOfTuples(500);
  zero->Fill(0.0);
  cloud->GetPointData()->AddArray(zero);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Zero");
  RunObserved(filter, cloud, observer);
  LB_CHECK(observer->GetError() &&
           observer->GetErrorMessage().find("zero at every point") != std::string::npos);
  vtkNew<vtkPolyData> empty;
  RunObserved(filter, empty, observer);
  LB_CHECK(!observer->GetError() && !observer->GetWarning());
  return true;
}
}

int TestLaplaceBeltramiGeodesicDistance(int, char*[])
{
  const bool ok = TestSphereAndReuse() && TestRandomSphereTarget() && TestBadSources();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
