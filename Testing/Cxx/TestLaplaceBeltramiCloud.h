// SPDX-License-Identifier: BSD-3-Clause
// Generated clouds for the VTK tests.
#ifndef TestLaplaceBeltramiCloud_h
#define TestLaplaceBeltramiCloud_h

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>

/// n Fibonacci-spiral points on the sphere of the given radius, as a vtkPolyData without cells,
/// with a point array "Tag" (the point index) to check pass-through.
inline vtkSmartPointer<vtkPolyData> MakeSphereCloud(vtkIdType n, double radius = 1.0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> tag;
  tag->SetName("Tag");
  tag->SetNumberOfTuples(n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / static_cast<double>(n);
    const double r = std::sqrt(1.0 - z * z);
    points->SetPoint(i, radius * r * std::cos(golden * i), radius * r * std::sin(golden * i), radius * z);
    tag->SetValue(i, static_cast<double>(i));
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(tag);
  return cloud;
}

#define LB_CHECK(cond)                                                                             \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << std::endl;           \
      return false;                                                                                \
    }                                                                                              \
  } while (false)

#endif
