// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiGeodesicDistance.h"

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "lboGeodesic.h"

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
  internals::Geometry Geometry;
  lbo::HeatGeodesics Method;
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

namespace
{
// The input points where the selected array is nonzero, or why there are none.
std::string Sources(vtkAlgorithm* self, vtkPointSet* input, std::vector<long long>& chosen)
{
  vtkDataArray* sources = nullptr;
  const std::string unusable = internals::SelectedArray(self, input, sources);
  if (!unusable.empty())
  {
    return unusable;
  }
  if (!sources)
  {
    return "no source array; select a point array (SourceArray) that is nonzero at the source "
           "points";
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    for (int c = 0; c < sources->GetNumberOfComponents(); ++c)
    {
      if (sources->GetComponent(i, c) != 0.0)
      {
        chosen.push_back(i);
        break;
      }
    }
  }
  return {};
}
}

int vtkLaplaceBeltramiGeodesicDistance::Execute(vtkLaplaceBeltramiRequest& request)
{
  vtkPolyData* input = request.GetInput();
  vtkPolyData* output = request.GetOutputPolyData();
  const bool empty = request.Empty();
  // A cloud distributed over MPI ranks (Filters/Parallel/vtkLaplaceBeltramiMPI.h): the distributed heat
  // method, no factorization kept.
  Eigen::VectorXd distance;
  double t = 0.0;
  const int distributed = request.Distribution->HeatGeodesics(this,
    this->GetFailurePrefix(), request.InputVector, output, this->TimeFactor,
    [&](std::vector<long long>& chosen) -> std::string
    { return empty ? std::string() : Sources(this, input, chosen); },
    distance, t);
  if (!request.AfterDistribution(distributed))
  {
    return request.Status;
  }
  if (request.Distributed)
  {
    vtkPointData* pd = output->GetPointData();
    pd->AddArray(internals::MakeScalarArray("GeodesicDistance", distance.data(), distance.size()));
    pd->SetActiveScalars("GeodesicDistance");
    output->GetFieldData()->AddArray(internals::MakeScalarArray("HeatTime", &t, 1));
    return 1;
  }

  std::vector<long long> chosen;
  const std::string unusable = Sources(this, input, chosen);
  if (!unusable.empty())
  {
    return request.Fail(unusable);
  }
  if (chosen.empty())
  {
    vtkDataArray* sources = nullptr;
    internals::SelectedArray(this, input, sources);
    return request.Fail(std::string("the array '") +
      (sources && sources->GetName() ? sources->GetName() : "") +
      "' is zero at every point; set it nonzero at the source points");
  }

  const Key key = KeyOf(this, input);
  if (!this->Prepared || !(this->Prepared->Of == key))
  {
    this->Prepared.reset();
    if (!this->StartGeometry(request))
    {
      return request.Status;
    }
    auto cache = std::make_unique<Cache>();
    internals::Geometry& g = cache->Geometry;
    g = std::move(request.Geometry);
    request.Geometry = internals::Geometry();
    lbo::SparseMatrix stiffness;
    std::string failure = internals::BuildOperatorWithinMemory(this, input, g, stiffness);
    if (this->CheckAbort())
    {
      return 1;
    }
    if (failure.empty())
    {
      internals::EnsureNormals(this, input, g);
      this->UpdateProgress(0.6);
      const double h = lbo::Median(g.Cloud->GetSpacing());
      const lbo::Status prepared = cache->Method.Prepare(
        g.Merged->GetPoints(), g.Normals, stiffness, g.Area, this->TimeFactor * h * h);
      failure = prepared.Ok ? "" : prepared.Message;
    }
    if (!failure.empty())
    {
      return request.Fail(failure);
    }
    ++this->NumberOfFactorizations;
    cache->Of = key;
    this->Prepared = std::move(cache);
  }
  const internals::Geometry& g = this->Prepared->Geometry;
  request.Kept = &g;
  std::vector<lbo::Index> distinct;
  for (const long long i : chosen)
  {
    distinct.push_back(g.Map().Target[static_cast<std::size_t>(i)]);
  }
  this->UpdateProgress(0.8);
  if (this->CheckAbort())
  {
    return 1; // cancelled (also when the factorizations were reused: no stage before this one)
  }
  const lbo::Status solved = this->Prepared->Method.Distance(distinct, distance);
  if (!solved.Ok)
  {
    return request.Fail(solved.Message);
  }
  const Eigen::MatrixXd perInput =
    g.Map().IsIdentity() ? Eigen::MatrixXd(distance) : lbo::ExpandRows(distance, g.Map());
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(internals::MakeScalarArray("GeodesicDistance", perInput.data(), perInput.rows()));
  pd->SetActiveScalars("GeodesicDistance");
  t = this->Prepared->Method.Time();
  output->GetFieldData()->AddArray(internals::MakeScalarArray("HeatTime", &t, 1));
  return 1;
}
