// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

namespace internals = vtkLaplaceBeltramiInternals;

void vtkLaplaceBeltramiSpectralAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PairsPerSlice: " << this->PairsPerSlice << "\n";
  os << indent << "BoundaryCondition: " << this->GetBoundaryConditionAsString() << "\n";
  os << indent << "EigenvectorPrecision: " << this->GetEigenvectorPrecisionAsString() << "\n";
}

const char* vtkLaplaceBeltramiSpectralAlgorithm::GetEigenvectorPrecisionAsString() const
{
  return this->EigenvectorPrecision == Float ? "Float" : "Double";
}

const char* vtkLaplaceBeltramiSpectralAlgorithm::GetBoundaryConditionAsString() const
{
  return this->BoundaryCondition == Dirichlet ? "Dirichlet" : "Neumann";
}

std::string vtkLaplaceBeltramiSpectralAlgorithm::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(PairsPerSlice), vtkLaplaceBeltramiSetting(BoundaryCondition),
      vtkLaplaceBeltramiSetting(EigenvectorPrecision) });
}

void vtkLaplaceBeltramiSpectralAlgorithm::RecordSettings(
  vtkFieldData* fd, bool cells, double kernelWidth)
{
  this->Superclass::RecordSettings(fd, cells, kernelWidth);
  vtkNew<vtkStringArray> condition;
  condition->SetName("BoundaryCondition");
  condition->InsertNextValue(this->GetBoundaryConditionAsString());
  fd->AddArray(condition);
  vtkNew<vtkStringArray> precision;
  precision->SetName("EigenvectorPrecision");
  precision->InsertNextValue(this->GetEigenvectorPrecisionAsString());
  fd->AddArray(precision);
}

bool vtkLaplaceBeltramiSpectralAlgorithm::GetBasis(vtkLaplaceBeltramiRequest& request, int count,
  const char* countName, bool values, bool spacing)
{
  const char* what = this->GetFailurePrefix();
  Eigen::VectorXd* eigenvalues = values ? &request.Eigenvalues : nullptr;
  const int distributed = request.Distribution->Eigenbasis(this, what,
    request.InputVector, request.GetOutputPolyData(), count, countName, request.Geometry,
    request.Basis, request.BasisArea, eigenvalues, spacing ? &request.MedianSpacing : nullptr);
  if (distributed >= 0)
  {
    request.Distributed = distributed > 0;
    request.Status = distributed > 0 ? 1 : 0;
    return distributed > 0;
  }
  request.Status = 1;
  if (request.Empty() || !this->StartGeometry(request))
  {
    return false;
  }
  if (!internals::Eigenbasis(this, what, request.GetInput(), request.Geometry, count, countName,
        request.Basis, request.BasisArea, eigenvalues, request.Status))
  {
    return false;
  }
  if (spacing)
  {
    request.MedianSpacing = lbo::Median(request.Geometry.Cloud->GetSpacing());
  }
  return true;
}
