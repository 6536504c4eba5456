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

namespace
{
// A setting's new value: FromInput and NaN kept (NaN for CheckSettings to refuse with its
// message, as the clamp macros let it pass), anything else clamped to [low, high]. Whether it
// changed.
bool SetOrFromInput(double& setting, double value, double low, double high)
{
  if (!(value == vtkLaplaceBeltramiAlgorithm::FromInput || std::isnan(value)))
  {
    value = std::min(std::max(value, low), high);
  }
  if (value == setting || (std::isnan(value) && std::isnan(setting)))
  {
    return false;
  }
  setting = value;
  return true;
}

// The recorded number `name` if it lies in [low, high], else `otherwise`.
double RecordedWithin(vtkFieldData* recorded, const char* name, double low, double high,
  double otherwise)
{
  const double value = internals::RecordedNumber(recorded, name);
  return value >= low && value <= high ? value : otherwise;
}
}

void vtkLaplaceBeltramiAlgorithm::SetRadius(double radius)
{
  if (SetOrFromInput(this->Radius, radius, this->GetRadiusMinValue(), this->GetRadiusMaxValue()))
  {
    this->Modified();
  }
}

void vtkLaplaceBeltramiAlgorithm::SetRadiusFactor(double factor)
{
  if (SetOrFromInput(this->RadiusFactor, factor, this->GetRadiusFactorMinValue(),
        this->GetRadiusFactorMaxValue()))
  {
    this->Modified();
  }
}

void vtkLaplaceBeltramiAlgorithm::ResolveSettings(vtkFieldData* recorded)
{
  this->Superclass::ResolveSettings(recorded);
  // Without a usable record: Radius 0 (RadiusFactor times the spacing), RadiusFactor 3.
  this->RadiusInUse = this->Radius != FromInput ? this->Radius
    : RecordedWithin(recorded, "Radius", this->GetRadiusMinValue(), this->GetRadiusMaxValue(), 0.0);
  this->RadiusFactorInUse = this->RadiusFactor != FromInput ? this->RadiusFactor
    : RecordedWithin(recorded, "RadiusFactor", this->GetRadiusFactorMinValue(),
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
