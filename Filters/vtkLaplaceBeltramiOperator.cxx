// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiOperator.h"

#include "vtkLaplaceBeltramiDistributed.h"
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

int vtkLaplaceBeltramiOperator::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 0;
  if (vtkLaplaceBeltramiDistributed::Run(this, "Cannot apply the operator",
        vtkLaplaceBeltramiDistributed::Reach::Operator, inputVector, outputVector,
        [&](vtkInformationVector** in, vtkInformationVector* out)
        { return this->RequestData(request, in, out); },
        status))
  {
    return status; // a cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h)
  }
  return internals::Guard(this, "Cannot apply the operator", outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      return 1;
    }
    vtkDataArray* selected = nullptr;
    const std::string unusable = internals::SelectedArray(this, input, selected);
    if (!unusable.empty())
    {
      vtkErrorMacro("Cannot apply the operator: " << unusable << ".");
      return 0;
    }
    if (!selected && !this->ComputeMeanCurvature && !this->ExportOperator)
    {
      vtkErrorMacro("Nothing to compute: select a point array with SetInputArrayToProcess(0, ...), "
                    "or turn ComputeMeanCurvature or ExportOperator on.");
      return 0;
    }
    // The selected array's components, one row per input point.
    const int components = selected ? selected->GetNumberOfComponents() : 0;
    Eigen::MatrixXd given(input->GetNumberOfPoints(), components);
    for (vtkIdType i = 0; i < given.rows(); ++i)
    {
      for (int c = 0; c < components; ++c)
      {
        given(i, c) = selected->GetComponent(i, c);
      }
    }
    if (!given.allFinite())
    {
      vtkErrorMacro("Cannot apply the operator: the array '"
        << (selected->GetName() ? selected->GetName() : "")
        << "' holds non-finite values (NaN or infinite), which have no "
           "Laplacian; repair them or select another array.");
      return 0;
    }
    internals::Geometry g;
    int status = 1;
    if (!internals::StartRequest(
          this, input, this->NumberOfNeighbors, "Cannot apply the operator", g, status))
    {
      return status;
    }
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
      vtkErrorMacro("Cannot apply the operator: " << failure << ".");
      return 0;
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
    if (this->Smoothing && this->OperatorType == FiniteVolume)
    {
      const double h = vtkLaplaceBeltramiDistributed::MedianSpacing(g); // global when distributed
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
      // vtkLaplaceBeltramiDistributed.h; here all of them).
      vtkNew<vtkIdTypeArray> firstRow, globalRows;
      firstRow->SetName("StiffnessFirstRow");
      firstRow->InsertNextValue(0);
      globalRows->SetName("StiffnessGlobalRows");
      globalRows->InsertNextValue(n);
      fd->AddArray(firstRow);
      fd->AddArray(globalRows);
    }
    this->UpdateProgress(1.0);
    return 1;
  });
}
