// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiNormals.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "lboOrientation.h"

#include "vtkDataArray.h"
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
  os << indent << "Viewpoint: " << this->Viewpoint[0] << " " << this->Viewpoint[1] << " "
     << this->Viewpoint[2] << "\n";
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
    : orientation == vtkLaplaceBeltramiNormals::NoOrientation ||
        orientation == vtkLaplaceBeltramiNormals::TowardsViewpoint
    ? lbo::NormalOrientation::None // Viewpoint: turned afterwards (Orient)
    : lbo::NormalOrientation::Consistent;
  return options;
}

// The Viewpoint orientation's sensors for the distinct points, in the core's coordinates: the
// selected 3-component array, or the Viewpoint position. Returns what is wrong, if anything.
std::string Sensors(vtkLaplaceBeltramiNormals* self, vtkPointSet* input,
  const internals::Geometry& g, lbo::Points& sensors)
{
  vtkDataArray* array = nullptr;
  const std::string unusable = internals::SelectedArray(self, input, array);
  if (!unusable.empty())
  {
    return unusable;
  }
  if (!array)
  {
    sensors = Eigen::Map<const Eigen::Vector3d>(self->GetViewpoint()) - g.Center;
    return {};
  }
  if (array->GetNumberOfComponents() != 3)
  {
    return std::string("the sensor array '") + (array->GetName() ? array->GetName() : "") +
      "' has " + std::to_string(array->GetNumberOfComponents()) +
      " components; select a 3-component array of sensor positions";
  }
  lbo::Points perInput(3, g.InputSize());
  for (vtkIdType i = 0; i < g.InputSize(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      perInput(c, i) = array->GetComponent(i, c) - g.Center[c];
    }
  }
  if (!perInput.allFinite())
  {
    return std::string("the sensor array '") + (array->GetName() ? array->GetName() : "") +
      "' holds non-finite values";
  }
  sensors = g.Map().IsIdentity() ? perInput : lbo::GatherColumns(perInput, g.Map());
  return {};
}
}

void vtkLaplaceBeltramiNormals::DescribePiece(vtkLaplaceBeltramiPieceSettings& settings)
{
  this->Superclass::DescribePiece(settings);
  settings.Normals = OptionsOf(this);
  if (this->Orientation == TowardsViewpoint)
  {
    vtkWarningMacro("Viewpoint orientation is not distributed yet: the pieces orient Consistent.");
    settings.Normals.Orientation = lbo::NormalOrientation::Consistent;
  }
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
    lbo::NormalOptions options = OptionsOf(this);
    lbo::Normals reference;
    std::string ignored;
    const bool signs = !this->KeepInputNormals && this->Orientation == Consistent &&
      internals::GetNormals(request.GetInput(), reference, ignored);
    if (signs)
    {
      options.Orientation = lbo::NormalOrientation::None; // the input's signs instead
    }
    normals = g.Cloud->ComputeNormals(options);
    if (signs)
    {
      lbo::OrientLike(
        g.Map().IsIdentity() ? reference : lbo::GatherColumns(reference, g.Map()), normals);
    }
    else if (this->Orientation == TowardsViewpoint)
    {
      lbo::Points sensors;
      const std::string unusable = Sensors(this, request.GetInput(), g, sensors);
      if (!unusable.empty())
      {
        return request.Fail(unusable);
      }
      lbo::OrientTowardsSensors(g.Cloud->GetPoints(), g.Cloud->GetGraph(), sensors, normals,
        g.Cloud->GetSchedule());
    }
  }
  if (this->CheckAbort())
  {
    return 1;
  }
  internals::SetNormals(request.GetOutputPolyData()->GetPointData(),
    internals::MakeNormalsArray(lbo::ExpandColumns(normals, g.Map())));
  return 1;
}
