// SPDX-License-Identifier: BSD-3-Clause
// Hard inputs and checks shared by the robustness tests.
#ifndef TestLaplaceBeltramiInputs_h
#define TestLaplaceBeltramiInputs_h

#include "TestLaplaceBeltramiCloud.h"

#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiGeodesicDistance.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#include "vtkLaplaceBeltramiReconstruction.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSkeleton.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

/// Whether `text` (a message) holds `part`; prints both when it does not.
inline bool Contains(const std::string& text, const char* part)
{
  if (text.find(part) == std::string::npos)
  {
    std::cerr << "expected '" << part << "' in: '" << text << "'\n";
    return false;
  }
  return true;
}

/// n i.i.d. uniform points on the sphere of the given radius and centre (seeded), with "Tag".
inline vtkSmartPointer<vtkPolyData> MakeRandomSphereCloud(vtkIdType n, unsigned seed,
  double radius = 1.0, const std::array<double, 3>& centre = { 0.0, 0.0, 0.0 })
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  auto cloud = MakeSphereCloud(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double v[3] = { g(rng), g(rng), g(rng) };
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    cloud->GetPoints()->SetPoint(i, centre[0] + radius * v[0] / norm,
      centre[1] + radius * v[1] / norm, centre[2] + radius * v[2] / norm);
  }
  return cloud;
}

/// A cloud of the given points, with "Tag".
inline vtkSmartPointer<vtkPolyData> MakeCloud(const std::vector<std::array<double, 3>>& points)
{
  auto cloud = MakeSphereCloud(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    cloud->GetPoints()->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  return cloud;
}

/// The cloud's points followed by copies of points [first, first + count) of `from`, each moved
/// by `offset`.
inline vtkSmartPointer<vtkPolyData> AppendCopies(vtkPolyData* cloud, vtkPolyData* from,
  vtkIdType first, vtkIdType count, const std::array<double, 3>& offset = { 0.0, 0.0, 0.0 })
{
  const vtkIdType n = cloud->GetNumberOfPoints();
  auto out = MakeSphereCloud(n + count);
  for (vtkIdType i = 0; i < n; ++i)
  {
    out->GetPoints()->SetPoint(i, cloud->GetPoint(i));
  }
  for (vtkIdType i = 0; i < count; ++i)
  {
    double p[3];
    from->GetPoint(first + i, p);
    out->GetPoints()->SetPoint(n + i, p[0] + offset[0], p[1] + offset[1], p[2] + offset[2]);
  }
  return out;
}

/// One of each filter, with default settings; the geodesic distance takes its sources from
/// "Tag" (nonzero on every point but the first; without a source array it refuses to run).
inline std::vector<vtkSmartPointer<vtkLaplaceBeltramiFilter>> AllFilters()
{
  auto geodesic = vtkSmartPointer<vtkLaplaceBeltramiGeodesicDistance>::New();
  geodesic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
  return { vtkSmartPointer<vtkLaplaceBeltramiNormals>::New(),
    vtkSmartPointer<vtkLaplaceBeltramiAreaElements>::New(),
    vtkSmartPointer<vtkLaplaceBeltramiEigenvectors>::New(),
    vtkSmartPointer<vtkLaplaceBeltramiOperator>::New(),
    vtkSmartPointer<vtkLaplaceBeltramiReconstruction>::New(),
    vtkSmartPointer<vtkLaplaceBeltramiSkeleton>::New(),
    vtkSmartPointer<vtkLaplaceBeltramiSpectralFilter>::New(),
    vtkSmartPointer<vtkLaplaceBeltramiSignatures>::New(), geodesic };
}

/// Whether the filter replaces the points (the reconstruction and the spectral filter).
inline bool MovesPoints(vtkAlgorithm* filter)
{
  return filter->IsA("vtkLaplaceBeltramiReconstruction") ||
    filter->IsA("vtkLaplaceBeltramiSpectralFilter");
}

/// Runs `filter` on `input` with an observer on its errors and warnings.
inline void RunObserved(
  vtkAlgorithm* filter, vtkDataObject* input, vtkTest::ErrorObserver* observer)
{
  observer->Clear();
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->SetInputDataObject(input);
  filter->Update();
  filter->RemoveObserver(observer);
  filter->GetExecutive()->RemoveObserver(observer);
}

/// Whether `output` holds every point of `input` unchanged (unless `pointsMoved`) and every input
/// point array, with the same values, except arrays named in `replaced`.
inline bool PassesThrough(vtkPointSet* input, vtkPointSet* output, bool pointsMoved = false,
  const std::vector<std::string>& replaced = {})
{
  if (output->GetNumberOfPoints() != input->GetNumberOfPoints())
  {
    std::cerr << "points: " << output->GetNumberOfPoints() << " instead of "
              << input->GetNumberOfPoints() << "\n";
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints() && !pointsMoved; ++i)
  {
    double p[3], q[3];
    input->GetPoint(i, p);
    output->GetPoint(i, q);
    // Shallow copies: the same numbers, not approximations of them.
    if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2])
    {
      std::cerr << "point " << i << " moved\n";
      return false;
    }
  }
  vtkPointData* in = input->GetPointData();
  for (int a = 0; a < in->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = in->GetAbstractArray(a);
    const std::string name = array->GetName() ? array->GetName() : "";
    if (std::find(replaced.begin(), replaced.end(), name) != replaced.end())
    {
      continue;
    }
    vtkAbstractArray* out = output->GetPointData()->GetAbstractArray(name.c_str());
    if (!out || out->GetNumberOfValues() != array->GetNumberOfValues())
    {
      std::cerr << "array '" << name << "' lost\n";
      return false;
    }
    for (vtkIdType v = 0; v < array->GetNumberOfValues(); ++v)
    {
      if (!(array->GetVariantValue(v) == out->GetVariantValue(v)))
      {
        std::cerr << "array '" << name << "' changed at " << v << "\n";
        return false;
      }
    }
  }
  return true;
}

/// Whether every value of the named point array is finite.
inline bool AllFinite(vtkDataArray* array)
{
  if (!array)
  {
    return false;
  }
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
    {
      if (!std::isfinite(array->GetComponent(i, c)))
      {
        return false;
      }
    }
  }
  return true;
}

inline double Total(vtkDataArray* a)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    sum += a->GetComponent(i, 0);
  }
  return sum;
}

#endif
