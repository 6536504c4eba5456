// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiAreaElements.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiAreaElements);

void vtkLaplaceBeltramiAreaElements::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkLaplaceBeltramiAreaElements::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 0;
  if (vtkLaplaceBeltramiDistributed::Run(this, "Cannot compute area elements",
        vtkLaplaceBeltramiDistributed::Reach::Cells, inputVector, outputVector,
        [&](vtkInformationVector** in, vtkInformationVector* out)
        { return this->RequestData(request, in, out); },
        status))
  {
    return status; // a cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h)
  }
  return internals::Guard(this, "Cannot compute area elements", outputVector, [&]() -> int {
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
          this, input, this->NumberOfNeighbors, "Cannot compute area elements", g, status))
    {
      return status;
    }
    this->UpdateProgress(0.1);
    // An AreaElement array on the input is not reused: this filter's job is to compute it.
    lbo::Cells cells;
    const std::string failure = internals::ComputeCells(this, input, g, false, cells);
    if (this->CheckAbort())
    {
      return 1;
    }
    if (!failure.empty())
    {
      vtkErrorMacro("Cannot compute area elements: " << failure << ".");
      return 0;
    }

    internals::PassInput(input, output);
    internals::AddComputedArrays(g, output->GetPointData());
    internals::RecordSettings(this, g, input, output);
    this->UpdateProgress(1.0);
    return 1;
  });
}
