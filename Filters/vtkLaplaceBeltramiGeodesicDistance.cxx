// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiGeodesicDistance.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "lboGeodesic.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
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
  key.Settings = { static_cast<double>(self->GetNumberOfNeighbors()),
    static_cast<double>(self->GetAreaMethod()), self->GetRadius(), self->GetRadiusFactor(),
    static_cast<double>(self->GetOperatorType()), self->GetKernelWidth(),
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

int vtkLaplaceBeltramiGeodesicDistance::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // A cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h): the distributed heat
  // method, no factorization kept.
  int distributed = -1;
  const int status = internals::Guard(this, "Cannot compute geodesic distances", outputVector,
    [&]() -> int
    {
      const vtkSmartPointer<vtkPointSet> input = internals::PointSetInput(inputVector);
      vtkPointSet* output = vtkPointSet::GetData(outputVector);
      Eigen::VectorXd distance;
      double t = 0.0;
      distributed = vtkLaplaceBeltramiDistributed::HeatGeodesics(this,
        "Cannot compute geodesic distances", inputVector, output, this->TimeFactor,
        [&](std::vector<long long>& chosen) -> std::string
        {
          if (!input || input->GetNumberOfPoints() == 0)
          {
            return {};
          }
          vtkDataArray* sources = nullptr;
          const std::string unusable = internals::SelectedArray(this, input, sources);
          if (!unusable.empty())
          {
            return unusable;
          }
          if (!sources)
          {
            return "no source array; select a point array (SourceArray) that is nonzero at the "
                   "source points";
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
        },
        distance, t);
      if (distributed <= 0 || !input || input->GetNumberOfPoints() == 0)
      {
        return distributed == 0 ? 0 : 1;
      }
      vtkPointData* pd = output->GetPointData();
      pd->AddArray(
        internals::MakeScalarArray("GeodesicDistance", distance.data(), distance.size()));
      pd->SetActiveScalars("GeodesicDistance");
      output->GetFieldData()->AddArray(internals::MakeScalarArray("HeatTime", &t, 1));
      this->UpdateProgress(1.0);
      return 1;
    });
  if (distributed >= 0 || !status)
  {
    if (!status)
    {
      vtkPointSet::GetData(outputVector)->Initialize(); // empty, as in serial
    }
    return status;
  }
  return internals::Guard(this, "Cannot compute geodesic distances", outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      return 1;
    }
    vtkDataArray* sources = nullptr;
    const std::string unusable = internals::SelectedArray(this, input, sources);
    if (!unusable.empty())
    {
      vtkErrorMacro("Cannot compute geodesic distances: " << unusable << ".");
      return 0;
    }
    if (!sources)
    {
      vtkErrorMacro("Cannot compute geodesic distances: no source array; select a point array "
                    "(SourceArray) that is nonzero at the source points.");
      return 0;
    }
    std::vector<vtkIdType> chosen;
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
    if (chosen.empty())
    {
      vtkErrorMacro("Cannot compute geodesic distances: the array '"
        << (sources->GetName() ? sources->GetName() : "") << "' is zero at every point; set it "
        << "nonzero at the source points.");
      return 0;
    }

    const Key key = KeyOf(this, input);
    if (!this->Prepared || !(this->Prepared->Of == key))
    {
      this->Prepared.reset();
      auto cache = std::make_unique<Cache>();
      internals::Geometry& g = cache->Geometry;
      int status = 1;
      if (!internals::StartRequest(
            this, input, this->NumberOfNeighbors, "Cannot compute geodesic distances", g, status))
      {
        return status;
      }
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
        vtkErrorMacro("Cannot compute geodesic distances: " << failure << ".");
        return 0;
      }
      ++this->NumberOfFactorizations;
      cache->Of = key;
      this->Prepared = std::move(cache);
    }
    const internals::Geometry& g = this->Prepared->Geometry;
    std::vector<lbo::Index> distinct;
    for (const vtkIdType i : chosen)
    {
      distinct.push_back(g.Map().Target[static_cast<std::size_t>(i)]);
    }
    this->UpdateProgress(0.8);
    if (this->CheckAbort())
    {
      return 1; // cancelled (also when the factorizations were reused: no stage before this one)
    }
    Eigen::VectorXd distance;
    const lbo::Status solved = this->Prepared->Method.Distance(distinct, distance);
    if (!solved.Ok)
    {
      vtkErrorMacro("Cannot compute geodesic distances: " << solved.Message << ".");
      return 0;
    }
    const Eigen::MatrixXd perInput =
      g.Map().IsIdentity() ? Eigen::MatrixXd(distance) : lbo::ExpandRows(distance, g.Map());

    internals::PassInput(input, output);
    vtkPointData* pd = output->GetPointData();
    internals::AddComputedArrays(g, pd);
    pd->AddArray(internals::MakeScalarArray("GeodesicDistance", perInput.data(), perInput.rows()));
    pd->SetActiveScalars("GeodesicDistance");
    const double t = this->Prepared->Method.Time();
    internals::RecordSettings(this, g, input, output)
      ->AddArray(internals::MakeScalarArray("HeatTime", &t, 1));
    this->UpdateProgress(1.0);
    return 1;
  });
}
