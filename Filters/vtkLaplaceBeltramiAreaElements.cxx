// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiAreaElements.h"

#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "vtkObjectFactory.h"

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiAreaElements);

void vtkLaplaceBeltramiAreaElements::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkLaplaceBeltramiAreaElements::Execute(vtkLaplaceBeltramiRequest& request)
{
  this->UpdateProgress(0.1);
  // An AreaElement array on the input is not reused: this filter's job is to compute it. The
  // base class adds the computed Normals, AreaElement and BoundaryPoints.
  lbo::Cells cells;
  const std::string failure =
    internals::ComputeCells(this, request.GetInput(), request.Geometry, false, cells);
  return failure.empty() || this->GetAbortExecute() ? 1 : request.Fail(failure);
}
