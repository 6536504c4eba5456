// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiAlgorithm.h"

#include "vtkLaplaceBeltramiInternals.h"

void vtkLaplaceBeltramiAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "AreaMethod: " << this->GetAreaMethodAsString() << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
}

const char* vtkLaplaceBeltramiAlgorithm::GetAreaMethodAsString() const
{
  switch (this->AreaMethod)
  {
    case PBMH:
      return "PBMH";
    case BSW:
      return "BSW";
    case Geodesic:
      return "Geodesic";
    default:
      return "AVD";
  }
}

int vtkLaplaceBeltramiAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  return vtkLaplaceBeltramiInternals::FillInputPortInformation(info);
}

int vtkLaplaceBeltramiAlgorithm::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkLaplaceBeltramiInternals::MakeOutput(this, inputVector, outputVector);
}
