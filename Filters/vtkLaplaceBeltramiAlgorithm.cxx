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
  // NaN is kept, for CheckSettings to refuse with its message (as the clamp macros let it pass).
  const double value = radius == FromInput || std::isnan(radius)
    ? radius
    : std::min(std::max(radius, this->GetRadiusMinValue()), this->GetRadiusMaxValue());
  if (!(value == this->Radius || (std::isnan(value) && std::isnan(this->Radius))))
  {
    this->Radius = value;
    this->Modified();
  }
}

void vtkLaplaceBeltramiAlgorithm::ResolveSettings(vtkFieldData* recorded)
{
  this->Superclass::ResolveSettings(recorded);
  this->RadiusInUse = this->Radius;
  if (this->Radius == FromInput)
  {
    // 0 (RadiusFactor times the spacing) when the input records no Radius, or an unusable one.
    const double radius = internals::RecordedNumber(recorded, "Radius");
    this->RadiusInUse = radius >= 0.0 && radius <= this->GetRadiusMaxValue() ? radius : 0.0;
  }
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
      vtkLaplaceBeltramiSetting(RadiusFactor) });
}

void vtkLaplaceBeltramiAlgorithm::DescribePiece(vtkLaplaceBeltramiPieceSettings& settings)
{
  this->Superclass::DescribePiece(settings);
  settings.Radius = this->RadiusInUse;
  settings.RadiusFactor = this->RadiusFactor;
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
  }
}
