// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

namespace internals = vtkLaplaceBeltramiInternals;

void vtkLaplaceBeltramiOperatorAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OperatorType: " << this->GetOperatorTypeAsString() << "\n";
  os << indent << "OperatorTypeInUse: " << this->GetOperatorTypeInUseAsString() << "\n";
  os << indent << "KernelWidth: " << this->KernelWidth << "\n";
  os << indent << "KernelWidthFactor: " << this->KernelWidthFactor << "\n";
  os << indent << "KernelSupport: " << this->KernelSupport << "\n";
  os << indent << "AdaptiveKernelWidth: " << this->AdaptiveKernelWidth << "\n";
  os << indent << "NormalizeKernel: " << this->NormalizeKernel << "\n";
  os << indent << "CreaseAwareDistance: " << this->CreaseAwareDistance << "\n";
}

const char* vtkLaplaceBeltramiOperatorAlgorithm::GetOperatorTypeName(int type)
{
  return type == FromInput ? "FromInput" : type == HeatKernel ? "HeatKernel" : "FiniteVolume";
}

void vtkLaplaceBeltramiOperatorAlgorithm::ResolveSettings(vtkFieldData* recorded)
{
  this->Superclass::ResolveSettings(recorded);
  this->OperatorTypeInUse = this->OperatorType;
  if (this->OperatorType == FromInput)
  {
    // FiniteVolume when the input records none.
    this->OperatorTypeInUse =
      internals::RecordedSetting(recorded, "OperatorType") == GetOperatorTypeName(HeatKernel)
      ? HeatKernel
      : FiniteVolume;
  }
}

std::string vtkLaplaceBeltramiOperatorAlgorithm::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(OperatorType), vtkLaplaceBeltramiSetting(KernelWidth),
      vtkLaplaceBeltramiSetting(KernelWidthFactor), vtkLaplaceBeltramiSetting(KernelSupport) });
}

void vtkLaplaceBeltramiOperatorAlgorithm::RecordSettings(
  vtkFieldData* fd, bool cells, double kernelWidth)
{
  this->Superclass::RecordSettings(fd, cells, kernelWidth);
  vtkNew<vtkStringArray> type;
  type->SetName("OperatorType");
  type->InsertNextValue(this->GetOperatorTypeInUseAsString());
  fd->AddArray(type);
  if (this->OperatorTypeInUse == HeatKernel)
  {
    fd->AddArray(vtkLaplaceBeltramiInternals::MakeScalarArray("KernelWidth", &kernelWidth, 1));
    const double flags[3] = { static_cast<double>(this->AdaptiveKernelWidth != 0),
      static_cast<double>(this->NormalizeKernel != 0),
      static_cast<double>(this->CreaseAwareDistance != 0) };
    fd->AddArray(vtkLaplaceBeltramiInternals::MakeScalarArray("AdaptiveKernelWidth", flags, 1));
    fd->AddArray(vtkLaplaceBeltramiInternals::MakeScalarArray("NormalizeKernel", flags + 1, 1));
    fd->AddArray(vtkLaplaceBeltramiInternals::MakeScalarArray("CreaseAwareDistance", flags + 2, 1));
  }
}
