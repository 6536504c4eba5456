// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiOperator.h"

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiRequest.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "lboApply.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiOperator);

vtkLaplaceBeltramiOperator::vtkLaplaceBeltramiOperator()
{
  // By default the active point scalars, if there are any.
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkLaplaceBeltramiOperator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ComputeMeanCurvature: " << this->ComputeMeanCurvature << "\n";
  os << indent << "Smoothing: " << this->Smoothing << "\n";
  os << indent << "SmoothingWidthFactor: " << this->SmoothingWidthFactor << "\n";
  os << indent << "ExportOperator: " << this->ExportOperator << "\n";
}

namespace
{
// [-m, m], m the 98th percentile of |H| over the points that carry area (H = n . (-Delta x) / 2):
// a colour range that shows the structure of a scan, where a few extreme points (rims, noise)
// would set the full range.
vtkSmartPointer<vtkDoubleArray> MeanCurvatureColorRange(
  const internals::Geometry& g, const Eigen::MatrixXd& laplacianOfX)
{
  std::vector<double> magnitude;
  magnitude.reserve(static_cast<std::size_t>(g.Size()));
  for (lbo::Index i = 0; i < g.Size(); ++i)
  {
    if (g.Area[static_cast<std::size_t>(i)] > 0.0)
    {
      magnitude.push_back(std::abs(0.5 * laplacianOfX.row(i).dot(g.Normals.col(i).transpose())));
    }
  }
  double m = 0.0;
  if (!magnitude.empty())
  {
    const auto at = magnitude.begin() +
      static_cast<std::ptrdiff_t>(std::floor(0.98 * static_cast<double>(magnitude.size() - 1)));
    std::nth_element(magnitude.begin(), at, magnitude.end());
    m = *at;
  }
  const double range[2] = { -m, m };
  return internals::MakeScalarArray("MeanCurvatureColorRange", range, 2);
}
}

void vtkLaplaceBeltramiOperator::DescribePiece(vtkLaplaceBeltramiPieceSettings& settings)
{
  this->Superclass::DescribePiece(settings);
  settings.Smoothing = this->Smoothing;
  settings.SmoothingWidthFactor = this->SmoothingWidthFactor;
  settings.ExportOperator = this->ExportOperator;
}

std::string vtkLaplaceBeltramiOperator::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(SmoothingWidthFactor) });
}

std::string vtkLaplaceBeltramiOperator::CheckInput(vtkLaplaceBeltramiRequest& request)
{
  vtkPolyData* input = request.GetInput();
  vtkDataArray*& selected = request.Selected;
  const std::string unusable = internals::SelectedArray(this, input, selected);
  if (!unusable.empty())
  {
    return unusable;
  }
  if (!selected && !this->ComputeMeanCurvature && !this->ExportOperator)
  {
    return "nothing to compute: select a point array with SetInputArrayToProcess(0, ...), or "
           "turn ComputeMeanCurvature or ExportOperator on";
  }
  // The selected array's components, one row per input point.
  const int components = selected ? selected->GetNumberOfComponents() : 0;
  Eigen::MatrixXd& given = request.Given;
  given.resize(input->GetNumberOfPoints(), components);
  for (vtkIdType i = 0; i < given.rows(); ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      given(i, c) = selected->GetComponent(i, c);
    }
  }
  if (!given.allFinite())
  {
    return std::string("the array '") + (selected->GetName() ? selected->GetName() : "") +
      "' holds non-finite values (NaN or infinite), which have no Laplacian; repair them or "
      "select another array";
  }
  return {};
}

int vtkLaplaceBeltramiOperator::Execute(vtkLaplaceBeltramiRequest& request)
{
  vtkPolyData* input = request.GetInput();
  vtkPolyData* output = request.GetOutputPolyData();
  internals::Geometry& g = request.Geometry;
  vtkDataArray* selected = request.Selected;
  const Eigen::MatrixXd& given = request.Given;
  const int components = static_cast<int>(given.cols());
  this->UpdateProgress(0.1);
  std::string failure = internals::CheckMemory(this, g, 0, "", 0);
  lbo::SparseMatrix stiffness;
  if (failure.empty())
  {
    failure = internals::BuildOperator(this, input, g, stiffness);
  }
  if (this->ComputeMeanCurvature && failure.empty())
  {
    internals::EnsureNormals(this, input, g); // for the sign of H
  }
  if (this->CheckAbort())
  {
    return 1;
  }
  if (!failure.empty())
  {
    return request.Fail(failure);
  }
  this->UpdateProgress(0.7);
  const lbo::Index n = g.Size(); // the distinct points, after any degenerate one was detached

  // The functions to differentiate, side by side: the selected array's components (per input
  // point, then averaged over coincident points), then x y z of the distinct points.
  Eigen::MatrixXd f(n, components + (this->ComputeMeanCurvature ? 3 : 0));
  if (components > 0)
  {
    f.leftCols(components) = g.Map().IsIdentity() ? given : lbo::ReduceRows(given, g.Map());
  }
  if (this->ComputeMeanCurvature)
  {
    f.rightCols(3) = g.Merged->GetPoints().transpose();
  }
  Eigen::MatrixXd laplacian = lbo::ApplyLaplacian(stiffness, g.Area, f);
  if (this->Smoothing && this->OperatorTypeInUse == FiniteVolume)
  {
    const double h = vtkLaplaceBeltramiDistribution::MedianSpacing(g); // global when distributed
    laplacian = lbo::GaussianSmooth(g.Cloud->GetSearch(), g.Area,
      this->SmoothingWidthFactor * h * h, 9.0, laplacian, g.Cloud->GetSchedule());
  }
  if (this->CheckAbort())
  {
    return 1;
  }

  vtkPointData* pd = output->GetPointData();
  const auto perInput = [&](const Eigen::MatrixXd& values)
  { return g.Map().IsIdentity() ? values : lbo::ExpandRows(values, g.Map()); };
  if (selected)
  {
    const std::string name = std::string(selected->GetName() ? selected->GetName() : "Array") + "_Laplacian";
    pd->AddArray(internals::MakeMatrixArray(name.c_str(), perInput(laplacian.leftCols(components))));
  }
  if (this->ComputeMeanCurvature)
  {
    const Eigen::MatrixXd hn = -0.5 * laplacian.rightCols(3);
    Eigen::MatrixXd h(n, 1);
    for (lbo::Index i = 0; i < n; ++i)
    {
      h(i, 0) = hn.row(i).dot(g.Normals.col(i).transpose());
    }
    pd->AddArray(internals::MakeMatrixArray("MeanCurvatureNormal", perInput(hn)));
    pd->AddArray(internals::MakeMatrixArray("MeanCurvature", perInput(h)));
  }
  vtkFieldData* fd = output->GetFieldData();
  if (this->ComputeMeanCurvature)
  {
    fd->AddArray(MeanCurvatureColorRange(g, laplacian.rightCols(3)));
  }
  if (this->ExportOperator)
  {
    // Column-major storage of the symmetric S is its compressed-row form.
    vtkNew<vtkIdTypeArray> offsets, columns;
    offsets->SetName("StiffnessRowOffsets");
    columns->SetName("StiffnessColumns");
    offsets->SetNumberOfTuples(n + 1);
    columns->SetNumberOfTuples(stiffness.nonZeros());
    for (lbo::Index i = 0; i <= n; ++i)
    {
      offsets->SetValue(i, stiffness.outerIndexPtr()[i]);
    }
    for (lbo::Index k = 0; k < stiffness.nonZeros(); ++k)
    {
      columns->SetValue(k, stiffness.innerIndexPtr()[k]);
    }
    fd->AddArray(offsets);
    fd->AddArray(columns);
    fd->AddArray(internals::MakeScalarArray("StiffnessValues", stiffness.valuePtr(), stiffness.nonZeros()));
    // The rows' points and masses: the distinct points (coincident input points are one row).
    vtkNew<vtkIdTypeArray> points;
    points->SetName("StiffnessPointIds");
    points->SetNumberOfTuples(n);
    for (lbo::Index i = 0; i < n; ++i)
    {
      points->SetValue(i, g.Map().Source[i]);
    }
    fd->AddArray(points);
    fd->AddArray(internals::MakeScalarArray("StiffnessMass", g.Area.data(), n));
    // Where these rows sit in the whole cloud's S (on a distributed cloud each rank's own rows,
    // Filters/Parallel/vtkLaplaceBeltramiMPI.h; here all of them).
    vtkNew<vtkIdTypeArray> firstRow, globalRows;
    firstRow->SetName("StiffnessFirstRow");
    firstRow->InsertNextValue(0);
    globalRows->SetName("StiffnessGlobalRows");
    globalRows->InsertNextValue(n);
    fd->AddArray(firstRow);
    fd->AddArray(globalRows);
  }
  return 1;
}
