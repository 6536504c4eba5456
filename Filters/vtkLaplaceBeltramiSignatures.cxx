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
  int status = 0;
  if (vtkLaplaceBeltramiDistributed::Refuse(this, "Cannot compute signatures", inputVector, status))
  {
    return status; // a cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h)
  }
  return internals::Guard(this, "Cannot compute signatures", outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      return 1;
    }
    internals::Geometry g;
    int status = 1;
    if (!internals::StartRequest(
          this, input, this->NumberOfNeighbors, "Cannot compute signatures", g, status))
    {
      return status;
    }
    Eigen::MatrixXd basis;
    Eigen::VectorXd values;
    std::vector<double> area;
    const std::string failure = internals::Eigenbasis(
      this, input, g, this->NumberOfEigenpairs, "eigenpairs", basis, area, &values);
    if (this->CheckAbort())
    {
      return 1;
    }
    if (!failure.empty())
    {
      vtkErrorMacro("Cannot compute signatures: " << failure << ".");
      return 0;
    }
    const lbo::Index first = lbo::FirstNonConstantMode(values);
    if (first >= values.size())
    {
      vtkErrorMacro("Cannot compute signatures: all " << values.size()
                                                      << " eigenvalues are zero (each connected "
                                                         "component gives one); ask for more "
                                                         "eigenpairs.");
      return 0;
    }
    this->UpdateProgress(0.9);
    const double c = 4.0 * std::log(10.0);
    const double lo = this->MinimumTime > 0.0 ? this->MinimumTime : c / values[values.size() - 1];
    const double hi = this->MaximumTime > 0.0 ? this->MaximumTime : c / values[first];
    if (!(lo <= hi))
    {
      vtkErrorMacro("Cannot compute signatures: the times run from "
        << lo << " to " << hi << ", and MinimumTime must not exceed MaximumTime; set them so (0 "
        << "selects them from the spectrum).");
      return 0;
    }
    const Eigen::VectorXd times = lbo::LogSpaced(lo, hi, this->NumberOfTimes);
    double sigma = 0.0;
    const Eigen::VectorXd energies =
      lbo::DefaultWaveEnergies(values, this->NumberOfEnergies, sigma);

    internals::PassInput(input, output);
    vtkPointData* pd = output->GetPointData();
    internals::AddComputedArrays(g, pd);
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
    vtkFieldData* fd = internals::RecordSettings(this, g, input, output);
    fd->AddArray(internals::MakeScalarArray("HeatKernelTimes", times.data(), times.size()));
    fd->AddArray(internals::MakeScalarArray("WaveKernelEnergies", energies.data(), energies.size()));
    fd->AddArray(internals::MakeScalarArray("WaveKernelSigma", &sigma, 1));
    this->UpdateProgress(1.0);
    return 1;
  });
}
