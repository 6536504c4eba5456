// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiOperator.h"

#include "vtkLaplaceBeltramiInternals.h"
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
#include "vtkPointSet.h"

#include <algorithm>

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
vtkSmartPointer<vtkDoubleArray> MakeArray(const char* name, const Eigen::MatrixXd& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.cols()));
  array->SetNumberOfTuples(values.rows());
  for (vtkIdType i = 0; i < values.rows(); ++i)
  {
    for (int c = 0; c < values.cols(); ++c)
    {
      array->SetTypedComponent(i, c, values(i, c));
    }
  }
  return array;
}
}

int vtkLaplaceBeltramiOperator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector);
  if (!selected && !this->ComputeMeanCurvature && !this->ExportOperator)
  {
    vtkErrorMacro("Nothing to compute: select a point array with SetInputArrayToProcess(0, ...), "
                  "or turn ComputeMeanCurvature or ExportOperator on.");
    return 0;
  }
  internals::Geometry g;
  const std::string why = internals::PrepareCloud(this, input, this->NumberOfNeighbors, g);
  if (!why.empty())
  {
    vtkErrorMacro("Cannot apply the operator: " << why << ".");
    return 0;
  }
  const lbo::Index n = g.Cloud->Size();
  this->UpdateProgress(0.1);
  const lbo::SparseMatrix stiffness = internals::BuildOperator(this, input, g);
  if (this->ComputeMeanCurvature)
  {
    internals::EnsureNormals(this, input, g); // for the sign of H
  }
  if (this->CheckAbort())
  {
    return 1;
  }
  this->UpdateProgress(0.7);

  // The functions to differentiate, side by side: the selected array's components, then x y z.
  const int components = selected ? selected->GetNumberOfComponents() : 0;
  Eigen::MatrixXd f(n, components + (this->ComputeMeanCurvature ? 3 : 0));
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      f(i, c) = selected->GetComponent(i, c);
    }
    if (this->ComputeMeanCurvature)
    {
      f.row(i).tail<3>() = g.Points.col(i).transpose();
    }
  }
  if (!f.allFinite())
  {
    vtkErrorMacro("The array '" << selected->GetName() << "' holds non-finite values; repair them first.");
    return 0;
  }
  Eigen::MatrixXd laplacian = lbo::ApplyLaplacian(stiffness, g.Area, f);
  if (this->Smoothing && this->OperatorType == FiniteVolume)
  {
    const double h = lbo::Median(g.Cloud->GetSpacing());
    laplacian = lbo::GaussianSmooth(g.Cloud->GetSearch(), g.Area,
      this->SmoothingWidthFactor * h * h, 9.0, laplacian, g.Cloud->GetSchedule());
  }
  if (this->CheckAbort())
  {
    return 1;
  }

  internals::PassInput(input, output);
  vtkPointData* pd = output->GetPointData();
  internals::AddComputedArrays(g, pd);
  if (selected)
  {
    const std::string name = std::string(selected->GetName() ? selected->GetName() : "Array") + "_Laplacian";
    pd->AddArray(MakeArray(name.c_str(), laplacian.leftCols(components)));
  }
  if (this->ComputeMeanCurvature)
  {
    const Eigen::MatrixXd hn = -0.5 * laplacian.rightCols(3);
    Eigen::MatrixXd h(n, 1);
    for (lbo::Index i = 0; i < n; ++i)
    {
      h(i, 0) = hn.row(i).dot(g.Normals.col(i).transpose());
    }
    pd->AddArray(MakeArray("MeanCurvatureNormal", hn));
    pd->AddArray(MakeArray("MeanCurvature", h));
  }
  vtkFieldData* fd = internals::RecordSettings(this, g, input, output);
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
  }
  this->UpdateProgress(1.0);
  return 1;
}
