// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiNormals.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "vtkDoubleArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiNormals);

void vtkLaplaceBeltramiNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RobustIterations: " << this->RobustIterations << "\n";
  os << indent << "RobustScale: " << this->RobustScale << "\n";
  os << indent << "Orientation: " << this->Orientation << "\n";
  os << indent << "KeepInputNormals: " << this->KeepInputNormals << "\n";
}

std::string vtkLaplaceBeltramiNormals::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(RobustIterations), vtkLaplaceBeltramiSetting(RobustScale) });
}

namespace
{
// The core's options for the filter's settings.
lbo::NormalOptions OptionsOf(vtkLaplaceBeltramiNormals* self)
{
  lbo::NormalOptions options;
  options.RobustIterations = self->GetRobustIterations();
  options.RobustScale = self->GetRobustScale();
  const int orientation = self->GetOrientation();
  options.Orientation = orientation == vtkLaplaceBeltramiNormals::Centroid
    ? lbo::NormalOrientation::Centroid
    : orientation == vtkLaplaceBeltramiNormals::NoOrientation ? lbo::NormalOrientation::None
                                                              : lbo::NormalOrientation::Consistent;
  return options;
}
}

void vtkLaplaceBeltramiNormals::DescribePiece(vtkLaplaceBeltramiPieceSettings& settings)
{
  this->Superclass::DescribePiece(settings);
  settings.Normals = OptionsOf(this);
  settings.KeepInputNormals = this->KeepInputNormals;
}

int vtkLaplaceBeltramiNormals::Execute(vtkLaplaceBeltramiRequest& request)
{
  const internals::Geometry& g = request.Geometry;
  this->SetProgressText("normals");
  this->UpdateProgress(0.5);
  lbo::Normals normals;
  std::string unusable;
  if (!this->KeepInputNormals || !internals::GetNormals(request.GetInput(), normals, unusable))
  {
    if (this->KeepInputNormals)
    {
      vtkWarningMacro("Estimating normals: "
        << (unusable.empty() ? std::string("the input has no 'Normals' array") : unusable)
        << ".");
    }
    normals = g.Cloud->ComputeNormals(OptionsOf(this));
  }
  if (this->CheckAbort())
  {
    return 1;
  }
  internals::SetNormals(request.GetOutputPolyData()->GetPointData(),
    internals::MakeNormalsArray(lbo::ExpandColumns(normals, g.Map())));
  return 1;
}
