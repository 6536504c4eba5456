// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiReconstruction.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "lboApply.h"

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
  int status = 0;
  if (vtkLaplaceBeltramiDistributed::Refuse(this, "Cannot reconstruct", inputVector, status))
  {
    return status; // a cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h)
  }
  return internals::Guard(this, "Cannot reconstruct", outputVector, [&]() -> int {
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
          this, input, this->NumberOfNeighbors, "Cannot reconstruct", g, status))
    {
      return status;
    }
    // The reconstruction runs over the input points, with their area shares.
    const lbo::Index n = g.InputSize();
    Eigen::MatrixXd basis;
    std::vector<double> area;
    const std::string failure =
      internals::Eigenbasis(this, input, g, this->NumberOfBases, "bases", basis, area);
    if (this->CheckAbort())
    {
      return 1;
    }
    if (!failure.empty())
    {
      vtkErrorMacro("Cannot reconstruct: " << failure << ".");
      return 0;
    }
    this->UpdateProgress(0.9);

    // An array is reconstructed only when one was selected.
    vtkDataArray* selected = nullptr;
    const std::string unusable = internals::SelectedArray(this, input, selected);
    if (!unusable.empty())
    {
      vtkErrorMacro("Cannot reconstruct: " << unusable << ".");
      return 0;
    }
    Eigen::MatrixXd f;
    const std::string bad = internals::PointFunctions(g, selected, f);
    if (!bad.empty())
    {
      vtkErrorMacro("Cannot reconstruct: " << bad << ".");
      return 0;
    }
    const Eigen::MatrixXd r = lbo::Reconstruct(basis, area, f);

    internals::PassInput(input, output);
    internals::SetPointFunctions(g, r, selected, "_Reconstruction", output);
    vtkNew<vtkDoubleArray> error;
    error->SetName("ReconstructionError");
    error->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      error->SetValue(i, (r.row(i).head<3>() - f.row(i).head<3>()).norm());
    }
    vtkPointData* pd = output->GetPointData();
    internals::AddComputedArrays(g, pd);
    pd->AddArray(error);
    internals::RecordSettings(this, g, input, output);
    this->UpdateProgress(1.0);
    return 1;
  });
}
