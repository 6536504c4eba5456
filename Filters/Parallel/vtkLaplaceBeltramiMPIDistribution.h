// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiMPIDistribution
 * @brief The parallel back-end of the LaplaceBeltrami filters: a cloud spread over the ranks
 * of the global MPI controller (ParaView's MPI engine) runs distributed (private, not wrapped).
 *
 * Replaces vtkLaplaceBeltramiDistribution through VTK's object factory whenever this module
 * (LaplaceBeltrami::FiltersParallel) is loaded: the plugin and the Python package load it, and a
 * C++ program links it. Each method runs the distributed counterpart in vtkLaplaceBeltramiMPI.h,
 * which says how (ghost points, global rows, the distributed solves); on one process, or when
 * at most one rank holds points, it hands the question to the serial back-end (Superclass), so
 * the filter's one path runs serially.
 */
#ifndef vtkLaplaceBeltramiMPIDistribution_h
#define vtkLaplaceBeltramiMPIDistribution_h

#include "LaplaceBeltramiFiltersParallelModule.h"
#include "vtkLaplaceBeltramiDistribution.h"

#include <memory>

namespace vtkLaplaceBeltramiMPI
{
namespace detail
{
class Communicator;
}
}

class LAPLACEBELTRAMIFILTERSPARALLEL_EXPORT vtkLaplaceBeltramiMPIDistribution
  : public vtkLaplaceBeltramiDistribution
{
public:
  static vtkLaplaceBeltramiMPIDistribution* New();
  vtkTypeMacro(vtkLaplaceBeltramiMPIDistribution, vtkLaplaceBeltramiDistribution);

  bool Run(vtkAlgorithm* self, const char* what, Reach reach, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, const SerialRequest& serial, int& status) override;
  bool Eigenbasis(vtkLaplaceBeltramiSpectralAlgorithm* self, vtkLaplaceBeltramiRequest& request,
    int count, const char* countName, bool values, bool spacing) override;
  bool ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self,
    vtkLaplaceBeltramiRequest& request, int steps, double timeFactor, const std::string& refusal,
    double& time, Eigen::MatrixXd& r) override;
  bool HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self,
    vtkLaplaceBeltramiRequest& request, double timeFactor, vtkLaplaceBeltramiKeptHeat& kept,
    Eigen::VectorXd& distance, double& time) override;
  /// Distributed only once a run of this request found the cloud distributed (else `ok`).
  bool Agree(vtkAlgorithm* self, const char* what, bool ok) override;
  /// Distributed only once a run of this request found the cloud distributed (else `local`).
  Eigen::MatrixXd SumOverRanks(const Eigen::MatrixXd& local) override;
  bool Refuse(vtkAlgorithm* self, const char* what, vtkInformationVector** inputVector,
    int& status, const char* why) override;
  bool EndedTogether() const override;

  /// The number of ghost points (other ranks' points) that this process's piece held in the last
  /// distributed run, for tests and benchmarks that measure how far the ghost bands spread.
  static vtkIdType GetLastGhostCount();

protected:
  vtkLaplaceBeltramiMPIDistribution();
  ~vtkLaplaceBeltramiMPIDistribution() override;

private:
  vtkLaplaceBeltramiMPIDistribution(const vtkLaplaceBeltramiMPIDistribution&) = delete;
  void operator=(const vtkLaplaceBeltramiMPIDistribution&) = delete;
  /// The request's communicator (vtkLaplaceBeltramiCommunicator.h), made by the first run that
  /// finds the input distributed; it ends, and with it the holding of the filter's errors, with
  /// the request.
  std::unique_ptr<vtkLaplaceBeltramiMPI::detail::Communicator> Ranks;
};

#endif
