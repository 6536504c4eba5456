// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiNormals.h"

#include "vtkLaplaceBeltramiInternals.h"

#include "vtkDoubleArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiNormals);

void vtkLaplaceBeltramiNormals::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
}

int vtkLaplaceBeltramiNormals::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0]);
  vtkPointSet* output = vtkPointSet::GetData(outputVector);
  const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
  if (n == 0)
  {
    return 1;
  }
  if (this->CheckAbort())
  {
    return 1; // cancelled before it started
  }
  internals::Geometry g;
  const std::string why = internals::PrepareCloud(this, input, this->NumberOfNeighbors, g);
  if (this->CheckAbort())
  {
    return 1;
  }
  if (!why.empty())
  {
    vtkErrorMacro("Cannot estimate normals: " << why << ".");
    return 0;
  }
  this->UpdateProgress(0.5);
  const lbo::Normals normals = g.Cloud->ComputeNormals();
  if (this->CheckAbort())
  {
    return 1;
  }

  internals::PassInput(input, output);
  output->GetPointData()->SetNormals(
    internals::MakeNormalsArray(lbo::ExpandColumns(normals, g.Map())));
  this->UpdateProgress(1.0);
  return 1;
}
