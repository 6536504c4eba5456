// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiReconstruction.h"

#include "vtkLaplaceBeltramiInternals.h"

#include "lboApply.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"

#include <cstdio>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiReconstruction);

void vtkLaplaceBeltramiReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBases: " << this->NumberOfBases << "\n";
}

namespace
{
// The first m input eigenvectors as columns, if the input has them all and valid areas (both per
// input point), made with this filter's settings (`why` says why not, when they are present).
bool InputBasis(vtkLaplaceBeltramiReconstruction* self, vtkPointSet* input, int m,
  Eigen::MatrixXd& basis, std::vector<double>& area, std::string& why)
{
  if (!internals::GetAreaElement(input, area, why))
  {
    return false;
  }
  if (input->GetPointData()->GetArray("Eigenvector_000"))
  {
    why = internals::RecordedMismatch(self, input, true);
    if (!why.empty())
    {
      return false;
    }
  }
  const vtkIdType n = input->GetNumberOfPoints();
  basis.resize(n, m);
  for (int k = 0; k < m; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    vtkDataArray* h = input->GetPointData()->GetArray(name);
    if (!h || h->GetNumberOfComponents() != 1 || h->GetNumberOfTuples() != n)
    {
      return false;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      basis(i, k) = h->GetComponent(i, 0);
    }
  }
  return basis.allFinite();
}
}

int vtkLaplaceBeltramiReconstruction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return internals::Guard(this, "Cannot reconstruct", outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      return 1;
    }
    internals::Geometry g;
    int status = 1;
    if (!internals::StartRequest(
          this, input, this->NumberOfNeighbors, "Cannot reconstruct", g, status))
    {
      return status;
    }
    // The reconstruction runs over the input points, with their area shares.
    const lbo::Index n = g.InputSize();
    const int m = static_cast<int>(std::min<lbo::Index>(this->NumberOfBases, g.Size()));
    Eigen::MatrixXd basis;
    std::vector<double> area;
    std::string why;
    if (!InputBasis(this, input, m, basis, area, why))
    {
      if (!why.empty() && input->GetPointData()->GetArray("Eigenvector_000"))
      {
        vtkWarningMacro("Computing the eigenvectors instead of using the input's: " << why << ".");
      }
      lbo::EigenResult spectrum;
      const std::string failure =
        internals::ComputeSpectrum(this, input, g, this->NumberOfBases, "bases", spectrum);
      if (this->CheckAbort())
      {
        return 1;
      }
      if (!failure.empty())
      {
        vtkErrorMacro("Cannot reconstruct: " << failure << ".");
        return 0;
      }
      basis = g.Map().IsIdentity() ? std::move(spectrum.Vectors)
                                   : lbo::ExpandRows(spectrum.Vectors, g.Map());
      area = lbo::ExpandArea(g.Area, g.Map());
    }
    this->UpdateProgress(0.9);

    // An array is reconstructed only when one was selected.
    vtkDataArray* selected = nullptr;
    const std::string unusable = internals::SelectedArray(this, input, selected);
    if (!unusable.empty())
    {
      vtkErrorMacro("Cannot reconstruct: " << unusable << ".");
      return 0;
    }
    const int components = selected ? selected->GetNumberOfComponents() : 0;
    Eigen::MatrixXd f(n, 3 + components);
    for (vtkIdType i = 0; i < n; ++i)
    {
      f.row(i).head<3>() = g.InputPoints.col(i).transpose();
      for (int c = 0; c < components; ++c)
      {
        f(i, 3 + c) = selected->GetComponent(i, c);
      }
    }
    if (!f.allFinite())
    {
      vtkErrorMacro("Cannot reconstruct: the array '"
        << (selected->GetName() ? selected->GetName() : "")
        << "' holds non-finite values (NaN or "
           "infinite); repair them or select "
           "another array.");
      return 0;
    }
    const Eigen::MatrixXd r = lbo::Reconstruct(basis, area, f);

    internals::PassInput(input, output);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    vtkNew<vtkDoubleArray> error;
    error->SetName("ReconstructionError");
    error->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->SetPoint(i, r(i, 0) + g.Center.x(), r(i, 1) + g.Center.y(), r(i, 2) + g.Center.z());
      error->SetValue(i, (r.row(i).head<3>() - f.row(i).head<3>()).norm());
    }
    output->SetPoints(points);
    vtkPointData* pd = output->GetPointData();
    internals::AddComputedArrays(g, pd);
    pd->AddArray(error);
    if (selected)
    {
      vtkNew<vtkDoubleArray> array;
      array->SetName((std::string(selected->GetName() ? selected->GetName() : "Array") + "_Reconstruction").c_str());
      array->SetNumberOfComponents(components);
      array->SetNumberOfTuples(n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        for (int c = 0; c < components; ++c)
        {
          array->SetTypedComponent(i, c, r(i, 3 + c));
        }
      }
      pd->AddArray(array);
    }
    internals::RecordSettings(this, g, input, output);
    this->UpdateProgress(1.0);
    return 1;
  });
}
