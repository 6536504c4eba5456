// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "lboApply.h"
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
  const char* what = "Cannot filter";
  const int ok = internals::Guard(this, what, outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    internals::Geometry g;
    Eigen::MatrixXd basis;
    std::vector<double> area;
    Eigen::VectorXd values;
    double h = 0.0;
    // On a cloud distributed over MPI ranks (Spectral method): the owned points' rows of the
    // basis, the eigenvalues and (for the default Time only: it costs a neighbour search on
    // the pieces) the median spacing of the whole cloud, and the output already holding the
    // passed input and the computed arrays (vtkLaplaceBeltramiDistributed.h).
    // With the Implicit method: the heat flow of the owned points' functions on the whole
    // cloud's operator, its time from the whole cloud's median spacing by default.
    const bool needSpacing = this->Transfer == Heat && !(this->Time > 0.0);
    const bool empty = !input || input->GetNumberOfPoints() == 0;
    vtkDataArray* selected = nullptr;
    Eigen::MatrixXd f(0, 3);
    Eigen::MatrixXd r;
    double implicitTime = this->Time;
    const int distributed = this->Method == Spectral
      ? vtkLaplaceBeltramiDistributed::Eigenbasis(this, what, inputVector, output,
          this->NumberOfBases, "bases", g, basis, area, &values, needSpacing ? &h : nullptr)
      : vtkLaplaceBeltramiDistributed::ImplicitHeatFlow(this, what, inputVector, output,
          this->ImplicitSteps, 10.0, implicitTime, g,
          [&](Eigen::MatrixXd& functions) -> std::string
          {
            if (this->Transfer != Heat)
            {
              return std::string("the Implicit method computes the heat flow only (Transfer ") +
                this->GetTransferAsString() + " was chosen); choose Transfer Heat or Method " +
                "Spectral";
            }
            if (empty)
            {
              return {};
            }
            const std::string bad = internals::SelectedArray(this, input, selected);
            return bad.empty() ? internals::PointFunctions(g, selected, functions) : bad;
          },
          f, r);
    if (distributed == 0)
    {
      return 0;
    }
    if (distributed > 0 && this->Method == Implicit && empty)
    {
      return 1;
    }
    if (distributed < 0)
    {
      if (empty)
      {
        return 1;
      }
      if (this->Method == Implicit && this->Transfer != Heat)
      {
        vtkErrorMacro(<< what << ": the Implicit method computes the heat flow only (Transfer "
                      << this->GetTransferAsString()
                      << " was chosen); choose Transfer Heat or Method Spectral.");
        return 0;
      }
      int started = 1;
      if (!internals::StartRequest(this, input, this->NumberOfNeighbors, what, g, started))
      {
        return started;
      }
    }
    // (The distributed Implicit method took its functions above.)
    if (!(distributed > 0 && this->Method == Implicit) &&
      !vtkLaplaceBeltramiDistributed::SelectedFunctions(
        this, what, input, distributed > 0, g, selected, f))
    {
      return 0;
    }
    if (distributed < 0)
    {
      h = lbo::Median(g.Cloud->GetSpacing());
    }
    lbo::TransferOptions options;
    options.Type = this->Transfer == BandGain ? lbo::TransferType::BandGain
      : this->Transfer == Heat                ? lbo::TransferType::Heat
                                              : lbo::TransferType::LowPass;
    options.TaperWidth = this->TaperWidth;
    options.Gain = this->Gain;
    options.Time = this->Time > 0.0 ? this->Time : 10.0 * h * h;

    Eigen::VectorXd transfer;
    if (this->Method == Implicit && distributed > 0)
    {
      options.Time = implicitTime; // the flow ran distributed (r holds it)
    }
    else if (this->Method == Implicit)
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
        vtkErrorMacro(<< what << ": " << failure << ".");
        return 0;
      }
    }
    else
    {
      if (distributed < 0)
      {
        int status = 1;
        if (!internals::Eigenbasis(
              this, what, input, g, this->NumberOfBases, "bases", basis, area, &values, status))
        {
          return status;
        }
      }
      // The eigenvalues are the whole cloud's on every rank, so every rank decides alike.
      const lbo::Index count = values.size();
      const double last = values[count - 1];
      const double edge = 1.0 + this->TaperWidth;
      options.Cutoff = this->Cutoff > 0.0 ? this->Cutoff : last / edge;
      options.BandLow = this->BandLow > 0.0 ? this->BandLow : (count > 4 ? values[4] / edge : 0.0);
      options.BandHigh = this->BandHigh > 0.0 ? this->BandHigh : last / edge;
      if (options.Type == lbo::TransferType::BandGain && !(options.BandHigh > options.BandLow))
      {
        vtkErrorMacro(<< what << ": the band [" << options.BandLow << ", " << options.BandHigh
                      << "] is empty; give a BandHigh above BandLow, or more bases.");
        return 0;
      }
      const bool truncated = options.Type == lbo::TransferType::BandGain
        ? options.BandHigh * edge > last * (1.0 + 1e-12)
        : lbo::Transfer(options, last) > 1e-3;
      if (truncated && !empty)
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
      // The coefficients <f, h_k>_A sum over the points: over the ranks' owned points when
      // distributed (the rest of the filter is per point).
      Eigen::MatrixXd coefficients = lbo::ProjectionCoefficients(basis, area, f);
      if (distributed > 0)
      {
        coefficients = vtkLaplaceBeltramiDistributed::SumOverRanks(coefficients);
      }
      if (empty)
      {
        return 1;
      }
      r = lbo::ApplyTransfer(basis, values, coefficients, f, options);
    }

    if (distributed < 0)
    {
      internals::PassInput(input, output);
    }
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
    if (distributed < 0)
    {
      internals::AddComputedArrays(g, pd);
    }
    pd->AddArray(displacement);
    vtkFieldData* fd = distributed < 0 ? internals::RecordSettings(this, g, input, output)
                                       : output->GetFieldData();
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
  if (!ok)
  {
    // An error after the distributed Eigenbasis had filled the output: empty, as in serial.
    vtkPointSet::GetData(outputVector)->Initialize();
  }
  return ok;
}
