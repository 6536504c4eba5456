// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiEigenvectors.h"

#include "vtkLaplaceBeltramiDistributed.h"
#include "vtkLaplaceBeltramiInternals.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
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

int vtkLaplaceBeltramiEigenvectors::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!internals::MakeOutput(this, inputVector, outputVector, 0))
  {
    return 0;
  }
  if (!vtkTable::GetData(outputVector, 1))
  {
    vtkNew<vtkTable> table;
    outputVector->GetInformationObject(1)->Set(vtkDataObject::DATA_OBJECT(), table);
  }
  return 1;
}

int vtkLaplaceBeltramiEigenvectors::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 0;
  if (vtkLaplaceBeltramiDistributed::RunEigenvectors(this, inputVector, outputVector, status))
  {
    return status; // a cloud distributed over MPI ranks (vtkLaplaceBeltramiDistributed.h)
  }
  return internals::Guard(this, "Cannot compute eigenvectors", outputVector, [&]() -> int {
    const vtkSmartPointer<vtkPointSet> held = internals::PointSetInput(inputVector);
    vtkPointSet* input = held;
    vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
    vtkTable* table = vtkTable::GetData(outputVector, 1);
    if (!input || input->GetNumberOfPoints() == 0)
    {
      return 1;
    }
    internals::Geometry g;
    int status = 1;
    if (!internals::StartRequest(
          this, input, this->NumberOfNeighbors, "Cannot compute eigenvectors", g, status))
    {
      return status;
    }
    this->UpdateProgress(0.1);
    lbo::EigenResult spectrum;
    const std::string failure =
      internals::ComputeSpectrum(this, input, g, this->NumberOfEigenpairs, "eigenpairs", spectrum,
        this->Eigensolver == SPECTRA ? lbo::EigensolverType::Spectra : lbo::EigensolverType::Block,
        true);
    if (this->CheckAbort())
    {
      return 1;
    }
    if (!failure.empty())
    {
      vtkErrorMacro("Cannot compute eigenvectors: " << failure << ".");
      return 0;
    }
    this->UpdateProgress(0.9);

    internals::PassInput(input, output);
    vtkPointData* pd = output->GetPointData();
    internals::AddComputedArrays(g, pd);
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
    internals::RecordSettings(this, g, input, output)
      ->AddArray(internals::MakeScalarArray("Eigenvalues", spectrum.Values.data(), count));

    vtkNew<vtkIntArray> index;
    index->SetName("Index");
    index->SetNumberOfTuples(count);
    for (lbo::Index j = 0; j < count; ++j)
    {
      index->SetValue(j, static_cast<int>(j));
    }
    table->AddColumn(index);
    table->AddColumn(internals::MakeScalarArray("Eigenvalue", spectrum.Values.data(), count));
    this->UpdateProgress(1.0);
    return 1;
  });
}
