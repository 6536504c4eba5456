// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiMPIDistribution.h"

#include "vtkLaplaceBeltramiCommunicator.h"
#include "vtkLaplaceBeltramiMPI.h"
#include "vtkLaplaceBeltramiPiece.h"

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
  return mpi::Run(self, what, reach, inputVector, outputVector, serial, status);
}

bool vtkLaplaceBeltramiMPIDistribution::RunEigenvectors(vtkLaplaceBeltramiSpectralAlgorithm* self,
  int pairs, vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status)
{
  const Ranks::Scope scope(this->Ranks);
  return mpi::RunEigenvectors(self, pairs, inputVector, outputVector, status);
}

int vtkLaplaceBeltramiMPIDistribution::Eigenbasis(vtkLaplaceBeltramiOperatorAlgorithm* self,
  const char* what, vtkInformationVector** inputVector, vtkPointSet* output, int count,
  const char* countName, Geometry& g, Eigen::MatrixXd& basis, std::vector<double>& area,
  Eigen::VectorXd* values, double* medianSpacing)
{
  const Ranks::Scope scope(this->Ranks);
  return mpi::Eigenbasis(
    self, what, inputVector, output, count, countName, g, basis, area, values, medianSpacing);
}

int vtkLaplaceBeltramiMPIDistribution::ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self,
  const char* what, vtkInformationVector** inputVector, vtkPointSet* output, int steps,
  double timeFactor, double& time, Geometry& g, const PointFunctions& functions,
  Eigen::MatrixXd& f, Eigen::MatrixXd& r)
{
  const Ranks::Scope scope(this->Ranks);
  return mpi::ImplicitHeatFlow(
    self, what, inputVector, output, steps, timeFactor, time, g, functions, f, r);
}

int vtkLaplaceBeltramiMPIDistribution::HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self,
  const char* what, vtkInformationVector** inputVector, vtkPointSet* output, double timeFactor,
  const SourcePoints& sources, Eigen::VectorXd& distance, double& time)
{
  const Ranks::Scope scope(this->Ranks);
  return mpi::HeatGeodesics(self, what, inputVector, output, timeFactor, sources, distance, time);
}

bool vtkLaplaceBeltramiMPIDistribution::Agree(vtkAlgorithm* self, const char* what, bool ok)
{
  const Ranks::Scope scope(this->Ranks);
  return mpi::Agree(self, what, ok);
}

Eigen::MatrixXd vtkLaplaceBeltramiMPIDistribution::SumOverRanks(const Eigen::MatrixXd& local)
{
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
