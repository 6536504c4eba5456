// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiAreaElements.h"

#include "vtkLaplaceBeltramiInternals.h"

#include "vtkDoubleArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiAreaElements);

void vtkLaplaceBeltramiAreaElements::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusFactor: " << this->RadiusFactor << "\n";
}

int vtkLaplaceBeltramiAreaElements::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  internals::Geometry g;
  const std::string why = internals::PrepareCloud(this, input, this->NumberOfNeighbors, g);
  if (!why.empty())
  {
    vtkErrorMacro("Cannot compute area elements: " << why << ".");
    return 0;
  }
  this->UpdateProgress(0.1);

  lbo::AreaOptions options;
  options.Radius = this->Radius;
  options.RadiusFactor = this->RadiusFactor;
  // An AreaElement array on the input is not reused: this filter's job is to compute it.
  internals::EnsureNormals(this, input, g);
  this->UpdateProgress(0.4);
  g.Area = g.Cloud->ComputeAreaElements(g.Normals, options);
  if (this->CheckAbort())
  {
    return 1;
  }

  internals::PassInput(input, output);
  if (g.NormalsComputed)
  {
    output->GetPointData()->SetNormals(internals::MakeNormalsArray(g.Normals));
  }
  output->GetPointData()->AddArray(internals::MakeScalarArray(
    internals::AreaElementName, g.Area.data(), static_cast<lbo::Index>(g.Area.size())));
  this->UpdateProgress(1.0);
  return 1;
}
