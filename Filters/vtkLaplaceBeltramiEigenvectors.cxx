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

bool vtkLaplaceBeltramiEigenvectors::RunDistributed(
  vtkLaplaceBeltramiRequest& request, int& status)
{
  return request.Distribution->RunEigenvectors(
    this, this->NumberOfEigenpairs, request.InputVector, request.OutputVector, status);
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

  vtkPolyData* output = request.GetOutputPolyData();
  vtkPointData* pd = output->GetPointData();
  // The whole family is replaced: an input's Eigenvector_008... of an earlier, larger request
  // would otherwise stay next to fewer Eigenvalues.
  internals::RemoveFamily(pd, "Eigenvector_");
  // One entry per input point: coincident and detached points take their distinct point's.
  if (!g.Map().IsIdentity())
  {
    spectrum.Vectors = lbo::ExpandRows(spectrum.Vectors, g.Map());
  }
  const lbo::Index n = g.InputSize();
  const lbo::Index count = spectrum.Values.size();
  for (lbo::Index j = 0; j < count; ++j)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", static_cast<int>(j));
    pd->AddArray(internals::MakeScalarArray(name, spectrum.Vectors.col(j).data(), n));
  }
  if (count > 0)
  {
    pd->SetActiveScalars(count > 1 ? "Eigenvector_001" : "Eigenvector_000");
  }
  output->GetFieldData()->AddArray(
    internals::MakeScalarArray("Eigenvalues", spectrum.Values.data(), count));

  vtkNew<vtkIntArray> index;
  index->SetName("Index");
  index->SetNumberOfTuples(count);
  for (lbo::Index j = 0; j < count; ++j)
  {
    index->SetValue(j, static_cast<int>(j));
  }
  vtkTable* table = vtkTable::SafeDownCast(request.GetOutput(1));
  table->AddColumn(index);
  table->AddColumn(internals::MakeScalarArray("Eigenvalue", spectrum.Values.data(), count));
  return 1;
}
