// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "lboApply.h"
#include "lboSpectral.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <sstream>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiSpectralFilter);

void vtkLaplaceBeltramiSpectralFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "Transfer: " << this->GetTransferAsString() << "\n";
  os << indent << "NumberOfBases: " << this->NumberOfBases << "\n";
  os << indent << "Cutoff: " << this->Cutoff << "\n";
  os << indent << "TaperWidth: " << this->TaperWidth << "\n";
  os << indent << "BandLow: " << this->BandLow << "\n";
  os << indent << "BandHigh: " << this->BandHigh << "\n";
  os << indent << "Gain: " << this->Gain << "\n";
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "ImplicitSteps: " << this->ImplicitSteps << "\n";
}

const char* vtkLaplaceBeltramiSpectralFilter::GetMethodAsString() const
{
  return this->Method == Implicit ? "Implicit" : "Spectral";
}

const char* vtkLaplaceBeltramiSpectralFilter::GetTransferAsString() const
{
  return this->Transfer == BandGain ? "BandGain" : this->Transfer == Heat ? "Heat" : "LowPass";
}

std::string vtkLaplaceBeltramiSpectralFilter::CheckSettings()
{
  const std::string previous = internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(Method), vtkLaplaceBeltramiSetting(Transfer),
      vtkLaplaceBeltramiSetting(NumberOfBases), vtkLaplaceBeltramiSetting(Cutoff),
      vtkLaplaceBeltramiSetting(TaperWidth), vtkLaplaceBeltramiSetting(BandLow),
      vtkLaplaceBeltramiSetting(BandHigh), vtkLaplaceBeltramiSetting(Gain),
      vtkLaplaceBeltramiSetting(Time), vtkLaplaceBeltramiSetting(ImplicitSteps) });
  if (!previous.empty() || this->Method != Implicit || this->BoundaryCondition != Dirichlet)
  {
    return previous;
  }
  return "Method Implicit runs the heat flow of the whole operator, which is Neumann's, so it "
         "cannot honour BoundaryCondition Dirichlet; use Method Spectral (the eigenbasis of the "
         "Dirichlet problem) or BoundaryCondition Neumann";
}

int vtkLaplaceBeltramiSpectralFilter::Execute(vtkLaplaceBeltramiRequest& request)
{
  return this->Method == Implicit ? this->ExecuteImplicit(request)
                                  : this->ExecuteSpectral(request);
}

namespace
{
// The filtered points and selected array (r) beside the input's (f), and the Displacement.
void AddFiltered(vtkLaplaceBeltramiRequest& request, const Eigen::MatrixXd& f,
  const Eigen::MatrixXd& r, vtkDataArray* selected)
{
  vtkPolyData* output = request.GetOutputPolyData();
  internals::SetPointFunctions(request.Geometry, r, selected, "_Filtered", output);
  const lbo::Index n = request.Geometry.InputSize();
  vtkNew<vtkDoubleArray> displacement;
  displacement->SetName("Displacement");
  displacement->SetNumberOfComponents(3);
  displacement->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      displacement->SetTypedComponent(i, c, r(i, c) - f(i, c));
    }
  }
  output->GetPointData()->AddArray(displacement);
}
}

int vtkLaplaceBeltramiSpectralFilter::ExecuteSpectral(vtkLaplaceBeltramiRequest& request)
{
  // On a cloud distributed over MPI ranks: the owned points' rows of the basis, the eigenvalues
  // and (for the default Time only: it costs a neighbour search on the pieces) the median
  // spacing of the whole cloud.
  const bool needSpacing = this->Transfer == Heat && !(this->Time > 0.0);
  if (!this->GetBasis(request, this->NumberOfBases, "bases", true, needSpacing))
  {
    return request.Status;
  }
  if (!request.Distribution->SelectedFunctions(this, request))
  {
    return 0;
  }
  const Eigen::MatrixXd& f = request.Given;
  const double h = request.MedianSpacing;
  lbo::TransferOptions options;
  options.Type = this->Transfer == BandGain ? lbo::TransferType::BandGain
    : this->Transfer == Heat                ? lbo::TransferType::Heat
                                            : lbo::TransferType::LowPass;
  options.TaperWidth = this->TaperWidth;
  options.Gain = this->Gain;
  options.Time = this->Time > 0.0 ? this->Time : 10.0 * h * h;

  // The eigenvalues are the whole cloud's on every rank, so every rank decides alike.
  const Eigen::VectorXd& values = request.Eigenvalues;
  const lbo::Index count = values.size();
  const double last = values[count - 1];
  const double edge = 1.0 + this->TaperWidth;
  options.Cutoff = this->Cutoff > 0.0 ? this->Cutoff : last / edge;
  options.BandLow = this->BandLow > 0.0 ? this->BandLow : (count > 4 ? values[4] / edge : 0.0);
  options.BandHigh = this->BandHigh > 0.0 ? this->BandHigh : last / edge;
  if (options.Type == lbo::TransferType::BandGain && !(options.BandHigh > options.BandLow))
  {
    std::ostringstream msg;
    msg << "the band [" << options.BandLow << ", " << options.BandHigh
        << "] is empty; give a BandHigh above BandLow, or more bases";
    return request.Fail(msg.str());
  }
  const bool truncated = options.Type == lbo::TransferType::BandGain
    ? options.BandHigh * edge > last * (1.0 + 1e-12)
    : lbo::Transfer(options, last) > 1e-3;
  if (truncated && !request.Empty())
  {
    vtkWarningMacro("The " << this->GetTransferAsString() << " transfer has not ended at the "
                           << count << "-th basis (eigenvalue " << last
                           << "), so the series is cut there hard; ask for more bases, or "
                              "lower the Cutoff, BandHigh or raise the Time.");
  }
  Eigen::VectorXd transfer(count);
  for (lbo::Index k = 0; k < count; ++k)
  {
    transfer[k] = lbo::Transfer(options, values[k]);
  }
  this->UpdateProgress(0.9);
  // The coefficients <f, h_k>_A sum over the points (the back-end's sum over the processes'
  // rows); the rest of the filter is per point.
  const Eigen::MatrixXd coefficients =
    request.SumOverPoints(lbo::ProjectionCoefficients(request.Basis, request.BasisArea, f));
  if (request.Empty())
  {
    return 1;
  }
  const Eigen::MatrixXd r =
    lbo::ApplyTransfer(request.Basis, values, coefficients, f, options);
  AddFiltered(request, f, r, request.Selected);
  vtkFieldData* fd = request.GetOutputPolyData()->GetFieldData();
  fd->AddArray(internals::MakeScalarArray("TransferFunction", transfer.data(), transfer.size()));
  fd->AddArray(internals::MakeScalarArray("FilterEigenvalues", values.data(), values.size()));
  return 1;
}

int vtkLaplaceBeltramiSpectralFilter::ExecuteImplicit(vtkLaplaceBeltramiRequest& request)
{
  const std::string heatOnly = this->Transfer == Heat
    ? std::string()
    : std::string("the Implicit method computes the heat flow only (Transfer ") +
      this->GetTransferAsString() + " was chosen); choose Transfer Heat or Method Spectral";
  // The heat flow of this process's rows on the whole cloud's operator, its time from the
  // cloud's median spacing by default.
  double time = this->Time;
  Eigen::MatrixXd r;
  if (!request.Distribution->ImplicitHeatFlow(
        this, request, this->ImplicitSteps, 10.0, heatOnly, time, r))
  {
    return request.Status;
  }
  AddFiltered(request, request.Given, r, request.Selected);
  request.GetOutputPolyData()->GetFieldData()->AddArray(
    internals::MakeScalarArray("HeatTime", &time, 1));
  return 1;
}
