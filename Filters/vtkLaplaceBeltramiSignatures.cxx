// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSignatures.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "lboSignatures.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>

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

std::string vtkLaplaceBeltramiSignatures::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(NumberOfEigenpairs), vtkLaplaceBeltramiSetting(NumberOfTimes),
      vtkLaplaceBeltramiSetting(MinimumTime), vtkLaplaceBeltramiSetting(MaximumTime),
      vtkLaplaceBeltramiSetting(NumberOfEnergies),
      vtkLaplaceBeltramiSetting(NumberOfGPSComponents) });
}

int vtkLaplaceBeltramiSignatures::Execute(vtkLaplaceBeltramiRequest& request)
{
  // On a cloud distributed over MPI ranks the basis holds the owned points' rows and the
  // eigenvalues are the same on every rank: the signatures are per point, and their times and
  // energies follow the eigenvalues only, so nothing else is summed.
  if (!this->GetBasis(request, this->NumberOfEigenpairs, "eigenpairs", true, false))
  {
    return request.Status;
  }
  const Eigen::VectorXd& values = request.Eigenvalues;
  const Eigen::MatrixXd& basis = request.Basis;
  // The same eigenvalues on every rank: every rank decides alike.
  const lbo::Index first = lbo::FirstNonConstantMode(values);
  if (first >= values.size())
  {
    return request.Fail("all " + std::to_string(values.size()) +
      " eigenvalues are zero (each connected component gives one); ask for more eigenpairs");
  }
  this->UpdateProgress(0.9);
  const double c = 4.0 * std::log(10.0);
  const double lo = this->MinimumTime > 0.0 ? this->MinimumTime : c / values[values.size() - 1];
  const double hi = this->MaximumTime > 0.0 ? this->MaximumTime : c / values[first];
  if (!(lo <= hi))
  {
    std::ostringstream msg;
    msg << "the times run from " << lo << " to " << hi
        << ", and MinimumTime must not exceed MaximumTime; set them so (0 selects them from the "
           "spectrum)";
    return request.Fail(msg.str());
  }
  if (request.Empty())
  {
    return 1;
  }
  const Eigen::VectorXd times = lbo::LogSpaced(lo, hi, this->NumberOfTimes);
  double sigma = 0.0;
  const Eigen::VectorXd energies = lbo::DefaultWaveEnergies(values, this->NumberOfEnergies, sigma);

  vtkPolyData* output = request.GetOutputPolyData();
  vtkPointData* pd = output->GetPointData();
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
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(internals::MakeScalarArray("HeatKernelTimes", times.data(), times.size()));
  fd->AddArray(internals::MakeScalarArray("WaveKernelEnergies", energies.data(), energies.size()));
  fd->AddArray(internals::MakeScalarArray("WaveKernelSigma", &sigma, 1));
  return 1;
}
