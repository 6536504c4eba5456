// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiReconstruction.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "lboApply.h"

#include <Eigen/Core>

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiReconstruction);

void vtkLaplaceBeltramiReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBases: " << this->NumberOfBases << "\n";
}

int vtkLaplaceBeltramiReconstruction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const char* what = "Cannot reconstruct";
  const int ok = internals::Guard(this, what, outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    internals::Geometry g;
    Eigen::MatrixXd basis;
    std::vector<double> area;
    // On a cloud distributed over MPI ranks: the owned points' rows of the basis, and the output
    // already holding the passed input and the computed arrays (vtkLaplaceBeltramiDistributed.h).
    const int distributed = vtkLaplaceBeltramiDistributed::Eigenbasis(
      this, what, inputVector, output, this->NumberOfBases, "bases", g, basis, area);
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
      // The reconstruction runs over the input points, with their area shares.
      if (!internals::Eigenbasis(
            this, what, input, g, this->NumberOfBases, "bases", basis, area, nullptr, status))
      {
        return status;
      }
    }
    this->UpdateProgress(0.9);

    // An array is reconstructed only when one was selected.
    vtkDataArray* selected = nullptr;
    Eigen::MatrixXd f(0, 3);
    if (!vtkLaplaceBeltramiDistributed::SelectedFunctions(
          this, what, input, distributed > 0, g, selected, f))
    {
      return 0;
    }
    // The coefficients sum over the points: over the ranks' owned points when distributed.
    Eigen::MatrixXd coefficients = lbo::ProjectionCoefficients(basis, area, f);
    if (distributed > 0)
    {
      coefficients = vtkLaplaceBeltramiDistributed::SumOverRanks(coefficients);
    }
    if (empty)
    {
      return 1;
    }
    const Eigen::MatrixXd r = basis * coefficients;

    const lbo::Index n = g.InputSize();
    if (distributed < 0)
    {
      internals::PassInput(input, output);
    }
    internals::SetPointFunctions(g, r, selected, "_Reconstruction", output);
    vtkNew<vtkDoubleArray> error;
    error->SetName("ReconstructionError");
    error->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      error->SetValue(i, (r.row(i).head<3>() - f.row(i).head<3>()).norm());
    }
    vtkPointData* pd = output->GetPointData();
    if (distributed < 0)
    {
      internals::AddComputedArrays(g, pd);
    }
    pd->AddArray(error);
    if (distributed < 0)
    {
      internals::RecordSettings(this, g, input, output);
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
