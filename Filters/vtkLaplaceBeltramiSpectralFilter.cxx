// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "lboSpectral.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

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

int vtkLaplaceBeltramiSpectralFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 0;
  if (vtkLaplaceBeltramiDistributed::Refuse(this, "Cannot filter", inputVector, status))
  {
    return status; // a cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h)
  }
  return internals::Guard(this, "Cannot filter", outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      return 1;
    }
    if (this->Method == Implicit && this->Transfer != Heat)
    {
      vtkErrorMacro("Cannot filter: the Implicit method computes the heat flow only (Transfer "
        << this->GetTransferAsString() << " was chosen); choose Transfer Heat or Method Spectral.");
      return 0;
    }
    internals::Geometry g;
    int status = 1;
    if (!internals::StartRequest(this, input, this->NumberOfNeighbors, "Cannot filter", g, status))
    {
      return status;
    }
    vtkDataArray* selected = nullptr;
    const std::string unusable = internals::SelectedArray(this, input, selected);
    if (!unusable.empty())
    {
      vtkErrorMacro("Cannot filter: " << unusable << ".");
      return 0;
    }
    Eigen::MatrixXd f;
    const std::string bad = internals::PointFunctions(g, selected, f);
    if (!bad.empty())
    {
      vtkErrorMacro("Cannot filter: " << bad << ".");
      return 0;
    }
    const double h = lbo::Median(g.Cloud->GetSpacing());
    lbo::TransferOptions options;
    options.Type = this->Transfer == BandGain ? lbo::TransferType::BandGain
      : this->Transfer == Heat                ? lbo::TransferType::Heat
                                              : lbo::TransferType::LowPass;
    options.TaperWidth = this->TaperWidth;
    options.Gain = this->Gain;
    options.Time = this->Time > 0.0 ? this->Time : 10.0 * h * h;

    Eigen::MatrixXd r;
    Eigen::VectorXd transfer, values;
    if (this->Method == Implicit)
    {
      lbo::SparseMatrix stiffness;
      std::string failure = internals::BuildOperatorWithinMemory(this, input, g, stiffness);
      if (this->CheckAbort())
      {
        return 1;
      }
      if (failure.empty())
      {
        // On the distinct points (share-weighted means of coincident ones), then back to all.
        Eigen::MatrixXd distinct = g.Map().IsIdentity() ? f : lbo::ReduceRows(f, g.Map());
        this->UpdateProgress(0.6);
        const lbo::Status solved =
          lbo::ImplicitHeatFlow(stiffness, g.Area, options.Time, this->ImplicitSteps, distinct);
        failure = solved.Ok ? "" : solved.Message;
        r = g.Map().IsIdentity() ? std::move(distinct) : lbo::ExpandRows(distinct, g.Map());
      }
      if (!failure.empty())
      {
        vtkErrorMacro("Cannot filter: " << failure << ".");
        return 0;
      }
    }
    else
    {
      Eigen::MatrixXd basis;
      std::vector<double> area;
      const std::string failure = internals::Eigenbasis(
        this, input, g, this->NumberOfBases, "bases", basis, area, &values);
      if (this->CheckAbort())
      {
        return 1;
      }
      if (!failure.empty())
      {
        vtkErrorMacro("Cannot filter: " << failure << ".");
        return 0;
      }
      const lbo::Index count = values.size();
      const double last = values[count - 1];
      const double edge = 1.0 + this->TaperWidth;
      options.Cutoff = this->Cutoff > 0.0 ? this->Cutoff : last / edge;
      options.BandLow = this->BandLow > 0.0 ? this->BandLow : (count > 4 ? values[4] / edge : 0.0);
      options.BandHigh = this->BandHigh > 0.0 ? this->BandHigh : last / edge;
      if (options.Type == lbo::TransferType::BandGain && !(options.BandHigh > options.BandLow))
      {
        vtkErrorMacro("Cannot filter: the band [" << options.BandLow << ", " << options.BandHigh
                                                  << "] is empty; give a BandHigh above BandLow, or "
                                                     "more bases.");
        return 0;
      }
      const bool truncated = options.Type == lbo::TransferType::BandGain
        ? options.BandHigh * edge > last * (1.0 + 1e-12)
        : lbo::Transfer(options, last) > 1e-3;
      if (truncated)
      {
        vtkWarningMacro("The " << this->GetTransferAsString() << " transfer has not ended at the "
                               << count << "-th basis (eigenvalue " << last
                               << "), so the series is cut there hard; ask for more bases, or "
                                  "lower the Cutoff, BandHigh or raise the Time.");
      }
      transfer.resize(count);
      for (lbo::Index k = 0; k < count; ++k)
      {
        transfer[k] = lbo::Transfer(options, values[k]);
      }
      this->UpdateProgress(0.9);
      r = lbo::SpectralFilter(basis, values, area, f, options);
    }

    internals::PassInput(input, output);
    internals::SetPointFunctions(g, r, selected, "_Filtered", output);
    const lbo::Index n = g.InputSize();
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
    vtkPointData* pd = output->GetPointData();
    internals::AddComputedArrays(g, pd);
    pd->AddArray(displacement);
    vtkFieldData* fd = internals::RecordSettings(this, g, input, output);
    if (this->Method == Implicit)
    {
      fd->AddArray(internals::MakeScalarArray("HeatTime", &options.Time, 1));
    }
    else
    {
      fd->AddArray(internals::MakeScalarArray("TransferFunction", transfer.data(), transfer.size()));
      fd->AddArray(internals::MakeScalarArray("FilterEigenvalues", values.data(), values.size()));
    }
    this->UpdateProgress(1.0);
    return 1;
  });
}
