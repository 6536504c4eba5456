// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSignatures.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "lboSignatures.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

#include <cmath>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiSignatures);

void vtkLaplaceBeltramiSignatures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfEigenpairs: " << this->NumberOfEigenpairs << "\n";
  os << indent << "NumberOfTimes: " << this->NumberOfTimes << "\n";
  os << indent << "MinimumTime: " << this->MinimumTime << "\n";
  os << indent << "MaximumTime: " << this->MaximumTime << "\n";
  os << indent << "NumberOfEnergies: " << this->NumberOfEnergies << "\n";
  os << indent << "NumberOfGPSComponents: " << this->NumberOfGPSComponents << "\n";
}

int vtkLaplaceBeltramiSignatures::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const char* what = "Cannot compute signatures";
  const int ok = internals::Guard(this, what, outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    internals::Geometry g;
    Eigen::MatrixXd basis;
    Eigen::VectorXd values;
    std::vector<double> area;
    // On a cloud distributed over MPI ranks: the owned points' rows of the basis, the
    // eigenvalues on every rank, and the output already holding the passed input and the
    // computed arrays (vtkLaplaceBeltramiDistributed.h). The signatures are per point, and
    // their times and energies follow the eigenvalues only: nothing else is summed.
    const int distributed = vtkLaplaceBeltramiDistributed::Eigenbasis(this, what, inputVector,
      output, this->NumberOfEigenpairs, "eigenpairs", g, basis, area, &values);
    if (distributed == 0)
    {
      return 0;
    }
    const bool empty = !input || input->GetNumberOfPoints() == 0;
    if (distributed < 0)
    {
      if (empty)
      {
        return 1;
      }
      int status = 1;
      if (!internals::StartRequest(this, input, this->NumberOfNeighbors, what, g, status))
      {
        return status;
      }
      if (!internals::Eigenbasis(this, what, input, g, this->NumberOfEigenpairs, "eigenpairs",
            basis, area, &values, status))
      {
        return status;
      }
    }
    // The same eigenvalues on every rank: every rank decides alike.
    const lbo::Index first = lbo::FirstNonConstantMode(values);
    if (first >= values.size())
    {
      vtkErrorMacro(<< what << ": all " << values.size()
                    << " eigenvalues are zero (each connected component gives one); ask for more "
                       "eigenpairs.");
      return 0;
    }
    this->UpdateProgress(0.9);
    const double c = 4.0 * std::log(10.0);
    const double lo = this->MinimumTime > 0.0 ? this->MinimumTime : c / values[values.size() - 1];
    const double hi = this->MaximumTime > 0.0 ? this->MaximumTime : c / values[first];
    if (!(lo <= hi))
    {
      vtkErrorMacro(<< what << ": the times run from " << lo << " to " << hi
                    << ", and MinimumTime must not exceed MaximumTime; set them so (0 "
                    << "selects them from the spectrum).");
      return 0;
    }
    if (empty)
    {
      return 1;
    }
    const Eigen::VectorXd times = lbo::LogSpaced(lo, hi, this->NumberOfTimes);
    double sigma = 0.0;
    const Eigen::VectorXd energies =
      lbo::DefaultWaveEnergies(values, this->NumberOfEnergies, sigma);

    if (distributed < 0)
    {
      internals::PassInput(input, output);
    }
    vtkPointData* pd = output->GetPointData();
    if (distributed < 0)
    {
      internals::AddComputedArrays(g, pd);
    }
    pd->AddArray(internals::MakeMatrixArray(
      "HeatKernelSignature", lbo::HeatKernelSignature(basis, values, times)));
    if (energies.size() > 0)
    {
      pd->AddArray(internals::MakeMatrixArray(
        "WaveKernelSignature", lbo::WaveKernelSignature(basis, values, energies, sigma)));
    }
    else
    {
      vtkWarningMacro("No WaveKernelSignature: it needs two non-constant eigenpairs; ask for more "
                      "eigenpairs.");
    }
    pd->AddArray(internals::MakeMatrixArray("GlobalPointSignature",
      lbo::GlobalPointSignature(basis, values, this->NumberOfGPSComponents)));
    vtkFieldData* fd = distributed < 0 ? internals::RecordSettings(this, g, input, output)
                                       : output->GetFieldData();
    fd->AddArray(internals::MakeScalarArray("HeatKernelTimes", times.data(), times.size()));
    fd->AddArray(internals::MakeScalarArray("WaveKernelEnergies", energies.data(), energies.size()));
    fd->AddArray(internals::MakeScalarArray("WaveKernelSigma", &sigma, 1));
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
