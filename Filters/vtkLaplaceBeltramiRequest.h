// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiRequest.h
 * @brief What one run of a LaplaceBeltrami filter works on (private, not wrapped): its input
 * and output ports, the prepared geometry, and the outcome.
 *
 * vtkLaplaceBeltramiFilter::RequestData makes one per run and hands it to the filter's Execute.
 */
#ifndef vtkLaplaceBeltramiRequest_h
#define vtkLaplaceBeltramiRequest_h

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiFilter.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <Eigen/Core>

#include <string>
#include <vector>

class vtkLaplaceBeltramiRequest
{
public:
  vtkLaplaceBeltramiRequest(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector)
    : Request(request)
    , InputVector(inputVector)
    , OutputVector(outputVector)
    , Distribution(vtk::TakeSmartPointer(vtkLaplaceBeltramiDistribution::New()))
  {
  }

  vtkInformation* Request;
  vtkInformationVector** InputVector;
  vtkInformationVector* OutputVector;
  /// How the request runs on a cloud distributed over MPI ranks: the serial back-end, or the
  /// parallel module's when it is loaded (vtkLaplaceBeltramiDistribution.h).
  vtkSmartPointer<vtkLaplaceBeltramiDistribution> Distribution;

  /// The input of port `port` as a vtkPolyData (vtkLaplaceBeltramiFilter.h: the conversion of
  /// other data sets); null when the port has no data set.
  vtkPolyData* GetInput(int port = 0)
  {
    if (port >= static_cast<int>(this->Inputs.size()))
    {
      this->Inputs.resize(port + 1);
    }
    if (!this->Inputs[port])
    {
      this->Inputs[port] = vtkLaplaceBeltramiInternals::PolyDataInput(this->InputVector[port]);
    }
    return this->Inputs[port];
  }
  /// A request on input port `port` of the same run, as its port 0, with the same outputs and
  /// its own geometry and basis: for a filter with a second input whose eigenbasis or geometry
  /// it needs as well (GetBasis and StartGeometry read port 0 of the request they are given).
  vtkLaplaceBeltramiRequest ForInput(int port) const
  {
    return vtkLaplaceBeltramiRequest(this->Request, this->InputVector + port, this->OutputVector);
  }

  /// Whether the input of port 0 has no points.
  bool Empty() { return !this->GetInput() || this->GetInput()->GetNumberOfPoints() == 0; }

  /// The output of port `port`.
  vtkDataObject* GetOutput(int port = 0)
  {
    return this->OutputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT());
  }
  vtkPolyData* GetOutputPolyData(int port = 0)
  {
    return vtkPolyData::SafeDownCast(this->GetOutput(port));
  }

  /// The input array the filter selected (SetInputArrayToProcess) and its values, one row per
  /// input point (or owned point), when CheckInput or the back-end's SelectedFunctions read them.
  vtkDataArray* Selected = nullptr;
  Eigen::MatrixXd Given;

  /// The prepared geometry of port 0's input (vtkLaplaceBeltramiFilter::StartGeometry).
  vtkLaplaceBeltramiInternals::Geometry Geometry;
  bool Prepared() const { return this->Geometry.Cloud != nullptr; }
  /// The geometry the filter used, when it is not Geometry (a filter that keeps it between
  /// runs); the base class adds its computed arrays and records to the output.
  const vtkLaplaceBeltramiInternals::Geometry* Kept = nullptr;

  /// The eigenbasis of the spectral filters (vtkLaplaceBeltramiSpectralAlgorithm::GetBasis),
  /// one row per input point (or owned point), with the points' area elements and, when
  /// asked for, the eigenvalues and the median spacing of the whole cloud.
  Eigen::MatrixXd Basis;
  std::vector<double> BasisArea;
  Eigen::VectorXd Eigenvalues;
  double MedianSpacing = 0.0;

  /// The sum over the points of `local` (this request's points' terms, summed by the caller):
  /// the back-end's sum over the processes (vtkLaplaceBeltramiDistribution::SumOverRanks; on a
  /// distributed cloud the ranks' partial sums added in rank order, collective then).
  Eigen::MatrixXd SumOverPoints(const Eigen::MatrixXd& local) const
  {
    return this->Distribution->SumOverRanks(local);
  }

  /// What RequestData returns when the filter stops early (1 cancelled, 0 error).
  int Status = 1;

  /// Records why the filter failed (printed once by the base class with the filter's prefix)
  /// and returns 0, for `return request.Fail(why);`.
  int Fail(const std::string& why)
  {
    this->Error = why;
    this->Status = 0;
    return 0;
  }
  std::string Error;

private:
  std::vector<vtkSmartPointer<vtkPolyData>> Inputs;
};

/// The shared code's way to a filter's own checks and records (vtkLaplaceBeltramiFilter's
/// protected hooks), for the distributed runs that prepare a piece before the filter runs on it
/// and for the back-ends' answers that prepare the request's geometry.
struct vtkLaplaceBeltramiAccess
{
  static const char* Prefix(vtkLaplaceBeltramiFilter* filter)
  {
    return filter->GetFailurePrefix();
  }
  static bool StartGeometry(vtkLaplaceBeltramiFilter* filter, vtkLaplaceBeltramiRequest& request)
  {
    return filter->StartGeometry(request);
  }
  static std::string CheckSettings(vtkLaplaceBeltramiFilter* filter)
  {
    return filter->CheckSettings();
  }
  static vtkLaplaceBeltramiPieceSettings DescribePiece(vtkLaplaceBeltramiFilter* filter)
  {
    vtkLaplaceBeltramiPieceSettings settings;
    filter->DescribePiece(settings);
    return settings;
  }
  static void RecordSettings(
    vtkLaplaceBeltramiFilter* filter, vtkFieldData* fd, bool cells, double kernelWidth)
  {
    filter->RecordSettings(fd, cells, kernelWidth);
  }
};

#endif
