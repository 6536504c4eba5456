// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiInternals.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace vtkLaplaceBeltramiInternals
{
std::string GetPoints(vtkPointSet* input, lbo::Points& points)
{
  const vtkIdType n = input->GetNumberOfPoints();
  points.resize(3, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, points.col(i).data());
    if (!points.col(i).allFinite())
    {
      return "point " + std::to_string(i) + " has a non-finite coordinate";
    }
  }
  return {};
}

bool GetNormals(vtkPointSet* input, lbo::Normals& normals, std::string& why)
{
  vtkDataArray* array = input->GetPointData()->GetArray(NormalsName);
  if (!array)
  {
    return false;
  }
  if (array->GetNumberOfComponents() != 3)
  {
    why = "the input array 'Normals' has " + std::to_string(array->GetNumberOfComponents()) +
      " components instead of 3";
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  normals.resize(3, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    array->GetTuple(i, normals.col(i).data());
    const double length = normals.col(i).norm();
    if (!std::isfinite(length) || length < 1e-12)
    {
      why = "the input array 'Normals' has a zero or non-finite vector at point " + std::to_string(i);
      return false;
    }
    normals.col(i) /= length;
  }
  return true;
}

bool GetAreaElement(vtkPointSet* input, std::vector<double>& area, std::string& why)
{
  vtkDataArray* array = input->GetPointData()->GetArray(AreaElementName);
  if (!array)
  {
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    why = "the input array 'AreaElement' has more than one component";
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  area.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    area[i] = array->GetComponent(i, 0);
    if (!std::isfinite(area[i]) || area[i] <= 0.0)
    {
      why = "the input array 'AreaElement' has a zero, negative or non-finite value at point " +
        std::to_string(i);
      return false;
    }
  }
  return true;
}

std::string PrepareCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g)
{
  const vtkIdType n = input->GetNumberOfPoints();
  if (n < 4)
  {
    return "the input has " + std::to_string(n) +
      " points, and a tangent plane needs at least 4; give a larger cloud";
  }
  const std::string bad = GetPoints(input, g.Points);
  if (!bad.empty())
  {
    return bad + "; remove or repair such points first";
  }
  g.Cloud = std::make_unique<lbo::Cloud>(g.Points, numberOfNeighbors, MakeSchedule(self));
  return {};
}

void EnsureNormals(vtkAlgorithm* self, vtkPointSet* input, Geometry& g)
{
  if (g.Normals.cols() == g.Points.cols())
  {
    return; // already taken or computed
  }
  std::string why;
  if (GetNormals(input, g.Normals, why))
  {
    return;
  }
  if (!why.empty())
  {
    vtkWarningWithObjectMacro(self, "Estimating normals instead of using the input's: " << why << ".");
  }
  g.Normals = g.Cloud->ComputeNormals();
  g.NormalsComputed = true;
}

lbo::CellOptions CellOptionsOf(vtkLaplaceBeltramiAlgorithm* self)
{
  lbo::CellOptions options;
  const int method = self->GetAreaMethod();
  options.Method = method == vtkLaplaceBeltramiAlgorithm::PBMH ? lbo::AreaMethod::PBMH
    : method == vtkLaplaceBeltramiAlgorithm::BSW               ? lbo::AreaMethod::BSW
                                                               : lbo::AreaMethod::AVD;
  options.Radius = self->GetRadius();
  options.RadiusFactor = self->GetRadiusFactor();
  return options;
}

lbo::Cells ComputeCells(vtkLaplaceBeltramiAlgorithm* self, vtkPointSet* input, Geometry& g, bool couplings)
{
  EnsureNormals(self, input, g);
  self->UpdateProgress(0.3);
  lbo::CellOptions options = CellOptionsOf(self);
  options.Couplings = couplings;
  lbo::Cells cells = g.Cloud->ComputeCells(g.Normals, options);
  g.Area = cells.Area;
  g.AreaComputed = true;
  g.Boundary = cells.Boundary;
  return cells;
}

lbo::SparseMatrix BuildOperator(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input, Geometry& g)
{
  std::string why;
  std::vector<double> given;
  const bool haveArea = GetAreaElement(input, given, why);
  if (!why.empty())
  {
    vtkWarningWithObjectMacro(self, "Computing area elements instead of using the input's: " << why << ".");
  }
  lbo::SparseMatrix stiffness;
  if (self->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::FiniteVolume)
  {
    const lbo::Cells cells = ComputeCells(self, input, g, true);
    self->UpdateProgress(0.5);
    stiffness = g.Cloud->FiniteVolumeStiffness(cells);
  }
  else if (!haveArea)
  {
    ComputeCells(self, input, g, false);
  }
  if (haveArea)
  {
    g.Area = std::move(given);
    g.AreaComputed = false;
  }
  if (self->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel)
  {
    lbo::HeatKernelOptions options;
    options.KernelWidth = self->GetKernelWidth();
    options.KernelWidthFactor = self->GetKernelWidthFactor();
    options.KernelSupport = self->GetKernelSupport();
    g.KernelWidth = g.Cloud->KernelWidth(options);
    self->UpdateProgress(0.5);
    stiffness = g.Cloud->HeatKernelStiffness(g.Area, options);
  }
  return stiffness;
}

std::string ComputeSpectrum(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input,
  Geometry& g, int numberOfEigenpairs, lbo::EigenResult& spectrum)
{
  const lbo::Index n = g.Cloud->Size();
  lbo::EigenOptions options;
  options.NumberOfEigenpairs = numberOfEigenpairs;
  if (options.NumberOfEigenpairs > n)
  {
    vtkWarningWithObjectMacro(self, "Asked for " << numberOfEigenpairs << " eigenpairs of " << n
                                                 << " points; computing " << n << ".");
    options.NumberOfEigenpairs = n;
  }
  const lbo::SparseMatrix stiffness = BuildOperator(self, input, g);
  self->UpdateProgress(0.6);
  if (self->CheckAbort())
  {
    return "cancelled";
  }
  spectrum = lbo::SmallestEigenpairs(stiffness, Eigen::Map<const Eigen::VectorXd>(g.Area.data(), n), options);
  return spectrum.Outcome.Ok ? std::string() : spectrum.Outcome.Message;
}

void AddComputedArrays(const Geometry& g, vtkPointData* pd)
{
  if (g.NormalsComputed)
  {
    pd->SetNormals(MakeNormalsArray(g.Normals));
  }
  if (g.AreaComputed)
  {
    pd->AddArray(MakeScalarArray(AreaElementName, g.Area.data(), static_cast<lbo::Index>(g.Area.size())));
  }
  if (!g.Boundary.empty())
  {
    vtkNew<vtkUnsignedCharArray> boundary;
    boundary->SetName("BoundaryPoints");
    boundary->SetNumberOfTuples(static_cast<vtkIdType>(g.Boundary.size()));
    std::copy(g.Boundary.begin(), g.Boundary.end(), boundary->GetPointer(0));
    pd->AddArray(boundary);
  }
}

vtkFieldData* RecordSettings(vtkLaplaceBeltramiAlgorithm* self, const Geometry& g, vtkPointSet* input, vtkPointSet* output)
{
  vtkNew<vtkFieldData> fd;
  fd->PassData(input->GetFieldData());
  const auto addString = [&](const char* name, const char* value) {
    vtkNew<vtkStringArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    fd->AddArray(array);
  };
  if (!g.Boundary.empty())
  {
    addString("AreaMethod", self->GetAreaMethodAsString());
  }
  if (auto* op = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self))
  {
    addString("OperatorType", op->GetOperatorTypeAsString());
    if (op->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel)
    {
      fd->AddArray(MakeScalarArray("KernelWidth", &g.KernelWidth, 1));
    }
  }
  output->SetFieldData(fd);
  return fd;
}

vtkSmartPointer<vtkDoubleArray> MakeNormalsArray(const lbo::Normals& normals)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(NormalsName);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(normals.cols());
  std::copy(normals.data(), normals.data() + normals.size(), array->GetPointer(0));
  return array;
}

vtkSmartPointer<vtkDoubleArray> MakeScalarArray(const char* name, const double* values, lbo::Index n)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(n);
  std::copy(values, values + n, array->GetPointer(0));
  return array;
}

void PassInput(vtkPointSet* input, vtkPointSet* output)
{
  output->ShallowCopy(input);
  auto* poly = vtkPolyData::SafeDownCast(output);
  if (poly && poly->GetNumberOfCells() == 0 && poly->GetNumberOfPoints() > 0)
  {
    const vtkIdType n = poly->GetNumberOfPoints();
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfTuples(n);
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfTuples(n + 1);
    for (vtkIdType i = 0; i <= n; ++i)
    {
      if (i < n)
      {
        connectivity->SetValue(i, i);
      }
      offsets->SetValue(i, i);
    }
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    poly->SetVerts(verts);
  }
}
}
