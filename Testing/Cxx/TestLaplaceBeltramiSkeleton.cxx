// SPDX-License-Identifier: BSD-3-Clause
// vtkLaplaceBeltramiSkeleton: a torus cloud gives one loop round its core circle on port 1, the
// arrays ContractedPoints and SkeletonNode on port 0 with the input passed through, coincident
// points share their node, empty input gives empty outputs. The capsule and the Y are checked in
// Core.Skeleton.*.
#include "vtkLaplaceBeltramiSkeleton.h"

#include "TestLaplaceBeltramiInputs.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <random>

namespace
{
constexpr double Major = 1.0, Minor = 0.3;

// n points i.i.d. uniform by area on the torus of radii Major and Minor around z, seeded, with the
// point array "Tag" (the index), as a vtkPolyData without cells.
vtkSmartPointer<vtkPolyData> MakeTorusCloud(vtkIdType n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), u(0.0, Major + Minor);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> tag;
  tag->SetName("Tag");
  while (points->GetNumberOfPoints() < n)
  {
    const double a = angle(rng), b = angle(rng);
    if (u(rng) < Major + Minor * std::cos(b))
    {
      const double ring = Major + Minor * std::cos(b);
      tag->InsertNextValue(static_cast<double>(points->GetNumberOfPoints()));
      points->InsertNextPoint(ring * std::cos(a), ring * std::sin(a), Minor * std::sin(b));
    }
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(tag);
  return cloud;
}

double Field(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = fd->GetArray(name);
  return a ? a->GetComponent(0, 0) : -1.0;
}

// The torus of Core.Skeleton.TorusCoreCircle (4000 points): one loop, no branch; every node within
// r^2 / (2R) + rho^2 / (6R) of the core circle (the derivation is in that test), rho the sample
// radius 3 h with h bounded above by the spacing of a square grid of the same area,
// sqrt(4 pi^2 R r / N) = 0.054; and the contracted points (each a cluster member, not a mean)
// within the tube radius of the circle.
bool TestTorus()
{
  auto cloud = MakeTorusCloud(4000, 7);
  vtkNew<vtkLaplaceBeltramiSkeleton> filter;
  LB_CHECK(filter->GetContractionWeight() == 0.2 && filter->GetContractionGrowth() == 3.0 &&
    filter->GetAttractionWeight() == 1.0 && filter->GetAreaRatio() == 0.01 &&
    filter->GetMaximumIterations() == 20 && filter->GetSampleRadiusFactor() == 3.0 &&
    filter->GetLoopLength() == 8.0);
  filter->SetInputData(cloud);
  filter->Update();
  vtkPointSet* out = filter->GetOutput();
  LB_CHECK(PassesThrough(cloud, out));
  vtkDataArray* contracted = out->GetPointData()->GetArray("ContractedPoints");
  vtkDataArray* node = out->GetPointData()->GetArray("SkeletonNode");
  LB_CHECK(contracted && contracted->GetNumberOfComponents() == 3 &&
    contracted->GetNumberOfTuples() == 4000);
  LB_CHECK(node && node->GetNumberOfTuples() == 4000);
  auto* lines = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(1));
  LB_CHECK(lines && lines->GetNumberOfPoints() > 6 && lines->GetNumberOfLines() > 6);
  vtkFieldData* fd = lines->GetFieldData();
  std::cout << lines->GetNumberOfPoints() << " nodes, " << lines->GetNumberOfLines()
            << " lines, loops " << Field(fd, "NumberOfLoops") << ", branches "
            << Field(fd, "NumberOfBranches") << ", contraction steps "
            << Field(out->GetFieldData(), "ContractionIterations") << "\n";
  LB_CHECK(Field(fd, "NumberOfLoops") == 1.0 && Field(fd, "NumberOfBranches") == 0.0);
  LB_CHECK(Field(out->GetFieldData(), "ContractionIterations") >= 1.0);
  const double rho = 3.0 * std::sqrt(4.0 * M_PI * M_PI * Major * Minor / 4000.0);
  const double bound = Minor * Minor / (2.0 * Major) + rho * rho / (6.0 * Major);
  double worst = 0.0;
  for (vtkIdType k = 0; k < lines->GetNumberOfPoints(); ++k)
  {
    double p[3];
    lines->GetPoint(k, p);
    worst = std::max(worst, std::hypot(std::hypot(p[0], p[1]) - Major, p[2]));
  }
  std::cout << "node distance to the core circle at most " << worst << " (bound " << bound << ")\n";
  LB_CHECK(worst < bound);
  for (vtkIdType i = 0; i < 4000; ++i)
  {
    double q[3];
    contracted->GetTuple(i, q);
    LB_CHECK(std::hypot(std::hypot(q[0], q[1]) - Major, q[2]) < Minor);
    const vtkIdType k = static_cast<vtkIdType>(node->GetComponent(i, 0));
    LB_CHECK(k >= 0 && k < lines->GetNumberOfPoints());
  }
  return true;
}

// A copy of every tenth point: the copies take their original's node and contracted position.
bool TestCoincidentPoints()
{
  auto cloud = MakeTorusCloud(2000, 3);
  vtkPoints* points = cloud->GetPoints();
  vtkDataArray* tag = cloud->GetPointData()->GetArray("Tag");
  for (vtkIdType i = 0; i < 2000; i += 10)
  {
    double p[3];
    points->GetPoint(i, p);
    points->InsertNextPoint(p);
    tag->InsertNextTuple1(static_cast<double>(i));
  }
  vtkNew<vtkLaplaceBeltramiSkeleton> filter;
  filter->SetInputData(cloud);
  filter->Update();
  vtkPointData* pd = filter->GetOutput()->GetPointData();
  vtkDataArray* node = pd->GetArray("SkeletonNode");
  vtkDataArray* contracted = pd->GetArray("ContractedPoints");
  LB_CHECK(node && node->GetNumberOfTuples() == 2200);
  for (vtkIdType j = 2000; j < 2200; ++j)
  {
    const vtkIdType i = (j - 2000) * 10;
    LB_CHECK(node->GetComponent(j, 0) == node->GetComponent(i, 0));
    for (int c = 0; c < 3; ++c)
    {
      LB_CHECK(contracted->GetComponent(j, c) == contracted->GetComponent(i, c));
    }
  }
  return true;
}

bool TestEmptyInput()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkLaplaceBeltramiSkeleton> filter;
  vtkNew<vtkPolyData> empty;
  RunObserved(filter, empty, observer);
  LB_CHECK(!observer->GetError() && !observer->GetWarning());
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  LB_CHECK(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(1))->GetNumberOfPoints() == 0);
  return true;
}
}

int TestLaplaceBeltramiSkeleton(int, char*[])
{
  const bool ok = TestTorus() && TestCoincidentPoints() && TestEmptyInput();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
