// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiNormals.h"

#include "vtkLaplaceBeltramiDistributed.h"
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
  os << indent << "RobustIterations: " << this->RobustIterations << "\n";
  os << indent << "RobustScale: " << this->RobustScale << "\n";
  os << indent << "Orientation: " << this->Orientation << "\n";
  os << indent << "KeepInputNormals: " << this->KeepInputNormals << "\n";
}

int vtkLaplaceBeltramiNormals::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 0;
  if (vtkLaplaceBeltramiDistributed::Run(this, "Cannot estimate normals",
        vtkLaplaceBeltramiDistributed::Reach::Normals, inputVector, outputVector,
        [&](vtkInformationVector** in, vtkInformationVector* out)
        { return this->RequestData(request, in, out); },
        status))
  {
    return status; // a cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h)
  }
  return internals::Guard(this, "Cannot estimate normals", outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector);
    const vtkIdType n = input ? input->GetNumberOfPoints() : 0;
    if (n == 0)
    {
      return 1;
    }
    internals::Geometry g;
    int status = 1;
    if (!internals::StartRequest(
          this, input, this->NumberOfNeighbors, "Cannot estimate normals", g, status))
    {
      return status;
    }
    this->SetProgressText("normals");
    this->UpdateProgress(0.5);
    lbo::Normals normals;
    std::string unusable;
    if (!this->KeepInputNormals || !internals::GetNormals(input, normals, unusable))
    {
      if (this->KeepInputNormals)
      {
        vtkWarningMacro("Estimating normals: " << (unusable.empty() ? std::string("the input has no 'Normals' array") : unusable) << ".");
      }
      lbo::NormalOptions options;
      options.RobustIterations = this->RobustIterations;
      options.RobustScale = this->RobustScale;
      options.Orientation = this->Orientation == Centroid ? lbo::NormalOrientation::Centroid
        : this->Orientation == NoOrientation             ? lbo::NormalOrientation::None
                                                         : lbo::NormalOrientation::Consistent;
      normals = g.Cloud->ComputeNormals(options);
    }
    if (this->CheckAbort())
    {
      return 1;
    }

    internals::PassInput(input, output);
    internals::SetNormals(
      output->GetPointData(), internals::MakeNormalsArray(lbo::ExpandColumns(normals, g.Map())));
    this->UpdateProgress(1.0);
    return 1;
  });
}

int vtkLaplaceBeltramiNormals::FillInputPortInformation(int, vtkInformation* info)
{
  return vtkLaplaceBeltramiInternals::FillInputPortInformation(info);
}

int vtkLaplaceBeltramiNormals::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return vtkLaplaceBeltramiInternals::MakeOutput(this, inputVector, outputVector);
}
