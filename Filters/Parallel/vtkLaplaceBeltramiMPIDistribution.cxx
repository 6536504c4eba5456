// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiMPIDistribution.h"

#include "vtkLaplaceBeltramiCommunicator.h"
#include "vtkLaplaceBeltramiMPI.h"
#include "vtkLaplaceBeltramiPiece.h"
#include "vtkLaplaceBeltramiRequest.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

#include "vtkDataArray.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkLaplaceBeltramiMPIDistribution);

namespace mpi = vtkLaplaceBeltramiMPI;
using Ranks = vtkLaplaceBeltramiMPI::detail::Communicator;

vtkLaplaceBeltramiMPIDistribution::vtkLaplaceBeltramiMPIDistribution() = default;

vtkLaplaceBeltramiMPIDistribution::~vtkLaplaceBeltramiMPIDistribution() = default;

bool vtkLaplaceBeltramiMPIDistribution::EndedTogether() const
{
  return this->Ranks && this->Ranks->Ended();
}

vtkIdType vtkLaplaceBeltramiMPIDistribution::GetLastGhostCount()
{
  return vtkLaplaceBeltramiMPI::detail::LastGhostCount();
}

bool vtkLaplaceBeltramiMPIDistribution::Run(vtkAlgorithm* self, const char* what, Reach reach,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector,
  const SerialRequest& serial, int& status)
{
  const Ranks::Scope scope(this->Ranks);
  if (reach == Reach::Spectrum)
  {
    auto* spectral = vtkLaplaceBeltramiSpectralAlgorithm::SafeDownCast(self);
    const int pairs = mpi::detail::Settings(self).Eigenpairs;
    return spectral && mpi::RunEigenvectors(spectral, pairs, inputVector, outputVector, status);
  }
  return mpi::Run(self, what, reach, inputVector, outputVector, serial, status);
}

namespace
{
// After a distributed run that returned `outcome` (1 done, 0 failed on every rank, printed by
// rank 0): the request's status, and whether the filter goes on (not on an empty piece, which
// only took part in the collective steps, unless `emptyToo`).
bool After(vtkLaplaceBeltramiRequest& request, int outcome, bool emptyToo)
{
  request.Status = outcome > 0 ? 1 : 0;
  return outcome > 0 && (emptyToo || !request.Empty());
}
}

bool vtkLaplaceBeltramiMPIDistribution::Eigenbasis(vtkLaplaceBeltramiSpectralAlgorithm* self,
  vtkLaplaceBeltramiRequest& request, int count, const char* countName, bool values, bool spacing)
{
  int outcome = -1;
  {
    const Ranks::Scope scope(this->Ranks);
    outcome = mpi::Eigenbasis(self, vtkLaplaceBeltramiAccess::Prefix(self), request.InputVector,
      request.GetOutputPolyData(), count, countName, request.Geometry, request.Basis,
      request.BasisArea, values ? &request.Eigenvalues : nullptr,
      spacing ? &request.MedianSpacing : nullptr);
  }
  // A rank without points goes on too: it takes part in the sums over the ranks.
  return outcome < 0
    ? this->Superclass::Eigenbasis(self, request, count, countName, values, spacing)
    : After(request, outcome, true);
}

bool vtkLaplaceBeltramiMPIDistribution::ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self,
  vtkLaplaceBeltramiRequest& request, int steps, double timeFactor, const std::string& refusal,
  double& time, Eigen::MatrixXd& r)
{
  // The functions of the owned points (every rank: the filter's own checks first).
  const bool empty = request.Empty();
  const mpi::PointFunctions functions = [&](Eigen::MatrixXd& f) -> std::string
  {
    if (!refusal.empty() || empty)
    {
      return refusal;
    }
    const std::string bad =
      vtkLaplaceBeltramiInternals::SelectedArray(self, request.GetInput(), request.Selected);
    return bad.empty()
      ? vtkLaplaceBeltramiInternals::PointFunctions(request.Geometry, request.Selected, f)
      : bad;
  };
  request.Given.resize(0, 3);
  int outcome = -1;
  {
    const Ranks::Scope scope(this->Ranks);
    outcome = mpi::ImplicitHeatFlow(self, vtkLaplaceBeltramiAccess::Prefix(self),
      request.InputVector, request.GetOutputPolyData(), steps, timeFactor, time,
      request.Geometry, functions, request.Given, r);
  }
  return outcome < 0
    ? this->Superclass::ImplicitHeatFlow(self, request, steps, timeFactor, refusal, time, r)
    : After(request, outcome, false);
}

bool vtkLaplaceBeltramiMPIDistribution::HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self,
  vtkLaplaceBeltramiRequest& request, double timeFactor, vtkLaplaceBeltramiKeptHeat& kept,
  Eigen::VectorXd& distance, double& time)
{
  // The sources among the owned points (every rank; none on an empty piece).
  const bool empty = request.Empty();
  const mpi::SourcePoints sources = [&](std::vector<long long>& chosen) -> std::string
  {
    vtkDataArray* array = nullptr;
    return empty ? std::string() : SourcePoints(self, request.GetInput(), chosen, array);
  };
  int outcome = -1;
  {
    const Ranks::Scope scope(this->Ranks);
    outcome = mpi::HeatGeodesics(self, vtkLaplaceBeltramiAccess::Prefix(self),
      request.InputVector, request.GetOutputPolyData(), timeFactor, sources, distance, time);
  }
  return outcome < 0
    ? this->Superclass::HeatGeodesics(self, request, timeFactor, kept, distance, time)
    : After(request, outcome, false);
}

bool vtkLaplaceBeltramiMPIDistribution::Agree(vtkAlgorithm* self, const char* what, bool ok)
{
  if (!this->Ranks)
  {
    return this->Superclass::Agree(self, what, ok);
  }
  const Ranks::Scope scope(this->Ranks);
  return mpi::Agree(self, what, ok);
}

Eigen::MatrixXd vtkLaplaceBeltramiMPIDistribution::SumOverRanks(const Eigen::MatrixXd& local)
{
  if (!this->Ranks)
  {
    return this->Superclass::SumOverRanks(local);
  }
  const Ranks::Scope scope(this->Ranks);
  return mpi::SumOverRanks(local);
}

bool vtkLaplaceBeltramiMPIDistribution::Refuse(vtkAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, int& status, const char* why)
{
  const Ranks::Scope scope(this->Ranks);
  return mpi::Refuse(self, what, inputVector, status, why);
}

// The module's object factory (vtk_object_factory_configure) is registered when this library
// is loaded, so that every vtkLaplaceBeltramiDistribution::New() after the plugin, the Python
// module or a C++ program loaded it makes the parallel back-end (VTK's autoinit does the same for
// a program built with vtk_module_autoinit; the factory counts its registrations).
void LaplaceBeltramiFiltersParallel_AutoInit_Construct();
namespace
{
struct Registration
{
  Registration() { LaplaceBeltramiFiltersParallel_AutoInit_Construct(); }
};
const Registration Registered;
}
