// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiChecks.h"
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
  // The back-end's basis of this process's rows (the whole input's, or a distributed cloud's
  // owned points').
  return request.Distribution->Eigenbasis(this, request, count, countName, values, spacing);
}
