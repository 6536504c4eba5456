// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiAlgorithm.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiChecks.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>

namespace internals = vtkLaplaceBeltramiInternals;

void vtkLaplaceBeltramiAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AreaMethod: " << this->GetAreaMethodAsString() << "\n";
  os << indent << "AreaMethodInUse: " << this->GetAreaMethodInUseAsString() << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusInUse: " << this->RadiusInUse << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
  os << indent << "RadiusFactorInUse: " << this->RadiusFactorInUse << "\n";
}

const char* vtkLaplaceBeltramiAlgorithm::GetAreaMethodName(int method)
{
  switch (method)
  {
    case FromInput:
      return "FromInput";
    case PBMH:
      return "PBMH";
    case BSW:
      return "BSW";
    case Geodesic:
      return "Geodesic";
    case Adaptive:
      return "Adaptive";
    default:
      return "AVD";
  }
}

void vtkLaplaceBeltramiAlgorithm::SetRadius(double radius)
{
  if (internals::SetOrFromInput(this->Radius, radius, this->GetRadiusMinValue(),
        this->GetRadiusMaxValue(), static_cast<double>(FromInput)))
  {
    this->Modified();
  }
}

void vtkLaplaceBeltramiAlgorithm::SetRadiusFactor(double factor)
{
  if (internals::SetOrFromInput(this->RadiusFactor, factor, this->GetRadiusFactorMinValue(),
        this->GetRadiusFactorMaxValue(), static_cast<double>(FromInput)))
  {
    this->Modified();
  }
}

void vtkLaplaceBeltramiAlgorithm::ResolveSettings(vtkFieldData* recorded)
{
  this->Superclass::ResolveSettings(recorded);
  // Without a usable record: Radius 0 (RadiusFactor times the spacing), RadiusFactor 3.
  this->RadiusInUse = this->Radius != FromInput ? this->Radius
    : internals::RecordedWithin(
        recorded, "Radius", this->GetRadiusMinValue(), this->GetRadiusMaxValue(), 0.0);
  this->RadiusFactorInUse = this->RadiusFactor != FromInput ? this->RadiusFactor
    : internals::RecordedWithin(recorded, "RadiusFactor", this->GetRadiusFactorMinValue(),
        this->GetRadiusFactorMaxValue(), 3.0);
  this->AreaMethodInUse = this->AreaMethod;
  if (this->AreaMethod == FromInput)
  {
    const std::string name = internals::RecordedSetting(recorded, "AreaMethod");
    this->AreaMethodInUse = Adaptive; // the default when the input records no method
    for (int method = AVD; method <= Adaptive; ++method)
    {
      if (name == GetAreaMethodName(method))
      {
        this->AreaMethodInUse = method;
      }
    }
  }
}

std::string vtkLaplaceBeltramiAlgorithm::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(AreaMethod),
      { "Radius", this->RadiusInUse, this->GetRadiusMinValue(), this->GetRadiusMaxValue() },
      { "RadiusFactor", this->RadiusFactorInUse, this->GetRadiusFactorMinValue(),
        this->GetRadiusFactorMaxValue() } });
}

void vtkLaplaceBeltramiAlgorithm::DescribePiece(vtkLaplaceBeltramiPieceSettings& settings)
{
  this->Superclass::DescribePiece(settings);
  settings.Radius = this->RadiusInUse;
  settings.RadiusFactor = this->RadiusFactorInUse;
}

void vtkLaplaceBeltramiAlgorithm::RecordSettings(vtkFieldData* fd, bool cells, double kernelWidth)
{
  this->Superclass::RecordSettings(fd, cells, kernelWidth);
  if (cells)
  {
    vtkNew<vtkStringArray> method;
    method->SetName("AreaMethod");
    method->InsertNextValue(this->GetAreaMethodInUseAsString());
    fd->AddArray(method);
    fd->AddArray(internals::MakeScalarArray("Radius", &this->RadiusInUse, 1));
    fd->AddArray(internals::MakeScalarArray("RadiusFactor", &this->RadiusFactorInUse, 1));
  }
}
