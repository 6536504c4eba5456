// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiGeodesicDistance.h"

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPoints.h"

#include <vector>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiGeodesicDistance);

namespace
{
// What the prepared operator depends on: the points, the input arrays the operator reads, and
// every setting but the source selection.
struct Key
{
  vtkPoints* Points = nullptr;
  vtkMTimeType PointsTime = 0;
  vtkDataArray* Normals = nullptr;
  vtkMTimeType NormalsTime = 0;
  vtkDataArray* Area = nullptr;
  vtkMTimeType AreaTime = 0;
  std::vector<double> Settings;

  bool operator==(const Key& o) const
  {
    return this->Points == o.Points && this->PointsTime == o.PointsTime &&
      this->Normals == o.Normals && this->NormalsTime == o.NormalsTime && this->Area == o.Area &&
      this->AreaTime == o.AreaTime && this->Settings == o.Settings;
  }
};

Key KeyOf(vtkLaplaceBeltramiGeodesicDistance* self, vtkPointSet* input)
{
  Key key;
  key.Points = input->GetPoints();
  key.PointsTime = key.Points ? key.Points->GetMTime() : 0;
  key.Normals = input->GetPointData()->GetArray(internals::NormalsName);
  key.NormalsTime = key.Normals ? key.Normals->GetMTime() : 0;
  key.Area = input->GetPointData()->GetArray(internals::AreaElementName);
  key.AreaTime = key.Area ? key.Area->GetMTime() : 0;
  key.Settings = { static_cast<double>(self->GetNumberOfNeighborsInUse()),
    static_cast<double>(self->GetAreaMethodInUse()), self->GetRadiusInUse(),
    self->GetRadiusFactorInUse(),
    static_cast<double>(self->GetOperatorTypeInUse()), self->GetKernelWidth(),
    self->GetKernelWidthFactor(), self->GetKernelSupport(),
    static_cast<double>(self->GetAdaptiveKernelWidth()),
    static_cast<double>(self->GetNormalizeKernel()),
    static_cast<double>(self->GetCreaseAwareDistance()), self->GetTimeFactor() };
  return key;
}
}

struct vtkLaplaceBeltramiGeodesicDistance::Cache
{
  Key Of;
  vtkLaplaceBeltramiKeptHeat Heat;
};

vtkLaplaceBeltramiGeodesicDistance::vtkLaplaceBeltramiGeodesicDistance() = default;
vtkLaplaceBeltramiGeodesicDistance::~vtkLaplaceBeltramiGeodesicDistance() = default;

void vtkLaplaceBeltramiGeodesicDistance::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeFactor: " << this->TimeFactor << "\n";
  os << indent << "NumberOfFactorizations: " << this->NumberOfFactorizations << "\n";
}

std::string vtkLaplaceBeltramiGeodesicDistance::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(TimeFactor) });
}

int vtkLaplaceBeltramiGeodesicDistance::Execute(vtkLaplaceBeltramiRequest& request)
{
  // The heat method kept from the last run when the operator it factorized depends on nothing
  // that changed (a new source selection reuses it), else a new one.
  vtkPolyData* input = request.GetInput();
  const Key key = request.Empty() ? Key() : KeyOf(this, input);
  if (!this->Prepared || !(this->Prepared->Of == key))
  {
    this->Prepared = std::make_unique<Cache>();
    this->Prepared->Of = key;
  }
  vtkLaplaceBeltramiKeptHeat& kept = this->Prepared->Heat;
  const bool factorized = kept.Method.Ok();
  // The distance at this process's points (the back-end's heat method of its rows).
  Eigen::VectorXd distance;
  double t = 0.0;
  const bool solved =
    request.Distribution->HeatGeodesics(this, request, this->TimeFactor, kept, distance, t);
  this->NumberOfFactorizations += !factorized && kept.Method.Ok() ? 1 : 0;
  if (!solved)
  {
    return request.Status;
  }
  vtkPolyData* output = request.GetOutputPolyData();
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(internals::MakeScalarArray("GeodesicDistance", distance.data(), distance.size()));
  pd->SetActiveScalars("GeodesicDistance");
  output->GetFieldData()->AddArray(internals::MakeScalarArray("HeatTime", &t, 1));
  return 1;
}
