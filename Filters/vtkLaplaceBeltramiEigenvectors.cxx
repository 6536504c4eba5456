// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiEigenvectors.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <cstdio>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiEigenvectors);

vtkLaplaceBeltramiEigenvectors::vtkLaplaceBeltramiEigenvectors()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkLaplaceBeltramiEigenvectors::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfEigenpairs: " << this->NumberOfEigenpairs << "\n";
  os << indent << "Eigensolver: " << (this->Eigensolver == SPECTRA ? "Spectra" : "Block") << "\n";
}

int vtkLaplaceBeltramiEigenvectors::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

void vtkLaplaceBeltramiEigenvectors::DescribePiece(vtkLaplaceBeltramiPieceSettings& settings)
{
  this->Superclass::DescribePiece(settings);
  settings.Eigenpairs = this->NumberOfEigenpairs;
}

int vtkLaplaceBeltramiEigenvectors::Execute(vtkLaplaceBeltramiRequest& request)
{
  internals::Geometry& g = request.Geometry;
  this->UpdateProgress(0.1);
  lbo::EigenResult spectrum;
  const std::string failure = internals::ComputeSpectrum(this, request.GetInput(), g,
    this->NumberOfEigenpairs, "eigenpairs", spectrum,
    this->Eigensolver == SPECTRA ? lbo::EigensolverType::Spectra : lbo::EigensolverType::Block,
    true);
  if (this->CheckAbort())
  {
    return 1;
  }
  if (!failure.empty())
  {
    return request.Fail(failure);
  }
  this->UpdateProgress(0.9);

  // One entry per input point: coincident and detached points take their distinct point's.
  internals::AddSpectrum(spectrum.Values.data(), spectrum.Values.size(), spectrum.Vectors,
    g.InputSize(), request.GetOutputPolyData(), vtkTable::SafeDownCast(request.GetOutput(1)),
    this->EigenvectorPrecision == Float, g.Map().IsIdentity() ? nullptr : &g.Map());
  return 1;
}
