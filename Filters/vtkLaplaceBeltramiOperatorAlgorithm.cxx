// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

void vtkLaplaceBeltramiOperatorAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OperatorType: " << this->GetOperatorTypeAsString() << "\n";
  os << indent << "KernelWidth: " << this->KernelWidth << "\n";
  os << indent << "KernelWidthFactor: " << this->KernelWidthFactor << "\n";
  os << indent << "KernelSupport: " << this->KernelSupport << "\n";
  os << indent << "AdaptiveKernelWidth: " << this->AdaptiveKernelWidth << "\n";
  os << indent << "NormalizeKernel: " << this->NormalizeKernel << "\n";
  os << indent << "CreaseAwareDistance: " << this->CreaseAwareDistance << "\n";
  os << indent << "PairsPerSlice: " << this->PairsPerSlice << "\n";
}

const char* vtkLaplaceBeltramiOperatorAlgorithm::GetOperatorTypeAsString() const
{
  return this->OperatorType == HeatKernel ? "HeatKernel" : "FiniteVolume";
}
