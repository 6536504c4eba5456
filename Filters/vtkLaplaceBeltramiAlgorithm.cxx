// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiAlgorithm.h"

#include "vtkLaplaceBeltramiInternals.h"

#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

void vtkLaplaceBeltramiAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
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

std::string vtkLaplaceBeltramiAlgorithm::CheckSettings()
{
  const std::string why = this->Superclass::CheckSettings();
  return !why.empty() ? why
                      : vtkLaplaceBeltramiInternals::FirstOutOfRange({
                          vtkLaplaceBeltramiSetting(AreaMethod),
                          vtkLaplaceBeltramiSetting(Radius),
                          vtkLaplaceBeltramiSetting(RadiusFactor),
                        });
}

void vtkLaplaceBeltramiAlgorithm::RecordSettings(vtkFieldData* fd, bool cells, double kernelWidth)
{
  this->Superclass::RecordSettings(fd, cells, kernelWidth);
  if (cells)
  {
    vtkNew<vtkStringArray> method;
    method->SetName("AreaMethod");
    method->InsertNextValue(this->GetAreaMethodAsString());
    fd->AddArray(method);
  }
}
