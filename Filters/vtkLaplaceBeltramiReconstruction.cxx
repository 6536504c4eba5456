// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiReconstruction.h"

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "lboApply.h"

#include <Eigen/Core>

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiReconstruction);

void vtkLaplaceBeltramiReconstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBases: " << this->NumberOfBases << "\n";
}

std::string vtkLaplaceBeltramiReconstruction::CheckSettings()
{
  const std::string previous = internals::FirstOutOfRange(
    this->Superclass::CheckSettings(), { vtkLaplaceBeltramiSetting(NumberOfBases) });
  if (!previous.empty() || this->BoundaryCondition != Dirichlet)
  {
    return previous;
  }
  return "BoundaryCondition is Dirichlet, whose eigenvectors are all 0 on the boundary points, so "
         "they cannot rebuild the positions there (the boundary would collapse to the origin); "
         "set BoundaryCondition to Neumann";
}

int vtkLaplaceBeltramiReconstruction::Execute(vtkLaplaceBeltramiRequest& request)
{
  // The reconstruction runs over the input points (or a distributed cloud's owned points), with
  // their area shares.
  if (!this->GetBasis(request, this->NumberOfBases, "bases", false, false))
  {
    return request.Status;
  }
  this->UpdateProgress(0.9);
  // An array is reconstructed only when one was selected.
  if (!request.Distribution->SelectedFunctions(this, request))
  {
    return 0;
  }
  vtkDataArray* selected = request.Selected;
  const Eigen::MatrixXd& f = request.Given;
  // The coefficients sum over the points (the back-end's sum over the processes' rows).
  const Eigen::MatrixXd coefficients =
    request.SumOverPoints(lbo::ProjectionCoefficients(request.Basis, request.BasisArea, f));
  if (request.Empty())
  {
    return 1;
  }
  const Eigen::MatrixXd r = request.Basis * coefficients;

  vtkPolyData* output = request.GetOutputPolyData();
  const lbo::Index n = request.Geometry.InputSize();
  internals::SetPointFunctions(request.Geometry, r, selected, "_Reconstruction", output);
  vtkNew<vtkDoubleArray> error;
  error->SetName("ReconstructionError");
  error->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    error->SetValue(i, (r.row(i).head<3>() - f.row(i).head<3>()).norm());
  }
  output->GetPointData()->AddArray(error);
  return 1;
}
