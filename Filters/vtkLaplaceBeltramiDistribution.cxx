// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiDistribution.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiRequest.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"
#include "vtkLaplaceBeltramiStages.h"

#include "lboSpectral.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"

namespace internals = vtkLaplaceBeltramiInternals;

// New() asks the object factory first: the parallel module's back-end, when it is loaded.
vtkObjectFactoryNewMacro(vtkLaplaceBeltramiDistribution);

// The serial back-end: every input is serial, and each question has the serial answer.
bool vtkLaplaceBeltramiDistribution::Run(vtkAlgorithm*, const char*, Reach,
  vtkInformationVector**, vtkInformationVector*, const SerialRequest&, int&)
{
  return false;
}

bool vtkLaplaceBeltramiDistribution::Eigenbasis(vtkLaplaceBeltramiSpectralAlgorithm* self,
  vtkLaplaceBeltramiRequest& request, int count, const char* countName, bool values, bool spacing)
{
  request.Status = 1;
  if (request.Empty() || !vtkLaplaceBeltramiAccess::StartGeometry(self, request))
  {
    return false;
  }
  if (!internals::Eigenbasis(self, vtkLaplaceBeltramiAccess::Prefix(self), request.GetInput(),
        request.Geometry, count, countName, request.Basis, request.BasisArea,
        values ? &request.Eigenvalues : nullptr, request.Status))
  {
    return false;
  }
  if (spacing)
  {
    request.MedianSpacing = lbo::Median(request.Geometry.Cloud->GetSpacing());
  }
  return true;
}

bool vtkLaplaceBeltramiDistribution::ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self,
  vtkLaplaceBeltramiRequest& request, int steps, double timeFactor, const std::string& refusal,
  double& time, Eigen::MatrixXd& r)
{
  request.Status = 1;
  if (request.Empty())
  {
    return false;
  }
  if (!refusal.empty())
  {
    return request.Fail(refusal);
  }
  if (!vtkLaplaceBeltramiAccess::StartGeometry(self, request))
  {
    return false;
  }
  if (!this->SelectedFunctions(self, request))
  {
    request.Status = 0; // printed
    return false;
  }
  internals::Geometry& g = request.Geometry;
  const double h = lbo::Median(g.Cloud->GetSpacing());
  time = time > 0.0 ? time : timeFactor * h * h;
  lbo::SparseMatrix stiffness;
  std::string failure =
    internals::BuildOperatorWithinMemory(self, request.GetInput(), g, stiffness);
  if (self->CheckAbort())
  {
    return false;
  }
  if (failure.empty())
  {
    // On the distinct points (share-weighted means of coincident ones), then back to all.
    const Eigen::MatrixXd& f = request.Given;
    Eigen::MatrixXd distinct = g.Map().IsIdentity() ? f : lbo::ReduceRows(f, g.Map());
    self->UpdateProgress(0.6);
    const lbo::Status solved = lbo::ImplicitHeatFlow(
      stiffness, g.Area, time, steps, distinct, &g.Cloud->GetPoints());
    failure = solved.Ok ? "" : solved.Message;
    r = g.Map().IsIdentity() ? std::move(distinct) : lbo::ExpandRows(distinct, g.Map());
  }
  return failure.empty() || request.Fail(failure);
}

bool vtkLaplaceBeltramiDistribution::HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self,
  vtkLaplaceBeltramiRequest& request, double timeFactor, vtkLaplaceBeltramiKeptHeat& kept,
  Eigen::VectorXd& distance, double& time)
{
  request.Status = 1;
  if (request.Empty())
  {
    return false;
  }
  vtkPointSet* input = request.GetInput();
  std::vector<long long> chosen;
  vtkDataArray* sources = nullptr;
  const std::string unusable = SourcePoints(self, input, chosen, sources);
  if (!unusable.empty())
  {
    return request.Fail(unusable);
  }
  if (chosen.empty())
  {
    const char* name = sources->GetName() ? sources->GetName() : "";
    return request.Fail(std::string("the array '") + name +
      "' is zero at every point; set it nonzero at the source points");
  }
  if (!kept.Method.Ok())
  {
    if (!vtkLaplaceBeltramiAccess::StartGeometry(self, request))
    {
      return false;
    }
    internals::Geometry& g = kept.Geometry;
    g = std::move(request.Geometry);
    request.Geometry = internals::Geometry();
    lbo::SparseMatrix stiffness;
    std::string failure = internals::BuildOperatorWithinMemory(self, input, g, stiffness);
    if (self->CheckAbort())
    {
      return false;
    }
    if (failure.empty())
    {
      internals::EnsureNormals(self, input, g);
      self->UpdateProgress(0.6);
      const double h = lbo::Median(g.Cloud->GetSpacing());
      const lbo::Status prepared = kept.Method.Prepare(
        g.Merged->GetPoints(), g.Normals, stiffness, g.Area, timeFactor * h * h);
      failure = prepared.Ok ? "" : prepared.Message;
    }
    if (!failure.empty())
    {
      return request.Fail(failure);
    }
  }
  const internals::Geometry& g = kept.Geometry;
  request.Kept = &g;
  std::vector<lbo::Index> distinct;
  for (const long long i : chosen)
  {
    distinct.push_back(g.Map().Target[static_cast<std::size_t>(i)]);
  }
  self->UpdateProgress(0.8);
  if (self->CheckAbort())
  {
    return false; // cancelled (also when the factorizations were reused: no stage before this one)
  }
  const lbo::Status solved = kept.Method.Distance(distinct, distance);
  if (!solved.Ok)
  {
    return request.Fail(solved.Message);
  }
  if (!g.Map().IsIdentity())
  {
    distance = lbo::ExpandRows(distance, g.Map()).col(0);
  }
  time = kept.Method.Time();
  return true;
}

bool vtkLaplaceBeltramiDistribution::Agree(vtkAlgorithm*, const char*, bool ok)
{
  return ok;
}

Eigen::MatrixXd vtkLaplaceBeltramiDistribution::SumOverRanks(const Eigen::MatrixXd& local)
{
  return local;
}

bool vtkLaplaceBeltramiDistribution::Refuse(
  vtkAlgorithm*, const char*, vtkInformationVector**, int&, const char*)
{
  return false;
}

bool vtkLaplaceBeltramiDistribution::SelectedFunctions(
  vtkLaplaceBeltramiFilter* self, vtkLaplaceBeltramiRequest& request)
{
  const char* what = vtkLaplaceBeltramiAccess::Prefix(self);
  vtkPointSet* input = request.GetInput();
  request.Selected = nullptr;
  request.Given.resize(0, 3);
  std::string bad;
  if (input && input->GetNumberOfPoints() > 0)
  {
    bad = internals::SelectedArray(self, input, request.Selected);
    if (bad.empty())
    {
      bad = internals::PointFunctions(request.Geometry, request.Selected, request.Given);
    }
    if (!bad.empty())
    {
      vtkErrorWithObjectMacro(self, << what << ": " << bad << ".");
    }
  }
  return this->Agree(self, what, bad.empty());
}

std::string vtkLaplaceBeltramiDistribution::SourcePoints(
  vtkAlgorithm* self, vtkPointSet* input, std::vector<long long>& chosen, vtkDataArray*& sources)
{
  sources = nullptr;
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

double vtkLaplaceBeltramiDistribution::MedianSpacing(const Geometry& g)
{
  const double whole = vtkLaplaceBeltramiInternals::InPiece.MedianSpacing;
  return whole > 0.0 ? whole : lbo::Median(g.Cloud->GetSpacing());
}
