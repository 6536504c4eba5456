// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiNormals.h"

#include "vtkLaplaceBeltramiArrays.h"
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
    lbo::NormalOptions options;
    options.RobustIterations = this->RobustIterations;
    options.RobustScale = this->RobustScale;
    options.Orientation = this->Orientation == Centroid ? lbo::NormalOrientation::Centroid
      : this->Orientation == NoOrientation             ? lbo::NormalOrientation::None
                                                       : lbo::NormalOrientation::Consistent;
    normals = g.Cloud->ComputeNormals(options);
  }
  if (this->CheckAbort())
  {
    return 1;
  }
  internals::SetNormals(request.GetOutputPolyData()->GetPointData(),
    internals::MakeNormalsArray(lbo::ExpandColumns(normals, g.Map())));
  return 1;
}
