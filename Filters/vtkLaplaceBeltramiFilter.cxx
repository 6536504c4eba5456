// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiFilter.h"

#include "vtkLaplaceBeltramiDistribution.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

namespace internals = vtkLaplaceBeltramiInternals;

void vtkLaplaceBeltramiFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfNeighbors: " << this->NumberOfNeighbors << "\n";
  os << indent << "NumberOfNeighborsInUse: " << this->NumberOfNeighborsInUse << "\n";
}

void vtkLaplaceBeltramiFilter::SetNumberOfNeighbors(int k)
{
  if (internals::SetOrFromInput(this->NumberOfNeighbors, k, this->GetNumberOfNeighborsMinValue(),
        this->GetNumberOfNeighborsMaxValue(), static_cast<int>(FromInput)))
  {
    this->Modified();
  }
}

std::string vtkLaplaceBeltramiFilter::CheckSettings()
{
  return internals::FirstOutOfRange({},
    { { "NumberOfNeighbors", static_cast<double>(this->NumberOfNeighborsInUse),
      static_cast<double>(this->GetNumberOfNeighborsMinValue()),
      static_cast<double>(this->GetNumberOfNeighborsMaxValue()) } });
}

void vtkLaplaceBeltramiFilter::RecordSettings(vtkFieldData* fd, bool, double)
{
  const double k = this->NumberOfNeighborsInUse;
  fd->AddArray(internals::MakeScalarArray("NumberOfNeighbors", &k, 1));
}

void vtkLaplaceBeltramiFilter::ResolveSettings(vtkFieldData* recorded)
{
  this->NumberOfNeighborsInUse = this->NumberOfNeighbors;
  if (this->NumberOfNeighbors == FromInput)
  {
    // 20 when the input records no k, or one no filter could have used.
    const double k = internals::RecordedWithin(recorded, "NumberOfNeighbors",
      this->GetNumberOfNeighborsMinValue(), this->GetNumberOfNeighborsMaxValue(), 20.0);
    this->NumberOfNeighborsInUse = k == std::floor(k) ? static_cast<int>(k) : 20;
  }
}

void vtkLaplaceBeltramiFilter::DescribePiece(vtkLaplaceBeltramiPieceSettings& settings)
{
  settings.NumberOfNeighbors = this->NumberOfNeighborsInUse;
}

int vtkLaplaceBeltramiFilter::FillInputPortInformation(int, vtkInformation* info)
{
  return internals::FillInputPortInformation(info);
}

const char* vtkLaplaceBeltramiFilter::GetDistributionClassName()
{
  // Class names are string literals: the pointer outlives the object.
  return vtk::TakeSmartPointer(vtkLaplaceBeltramiDistribution::New())->GetClassName();
}

bool vtkLaplaceBeltramiFilter::RunDistributed(vtkLaplaceBeltramiRequest& request, int& status)
{
  using Reach = vtkLaplaceBeltramiDistribution::Reach;
  const int reach = this->GetPieceReach();
  if (reach == NotDistributed)
  {
    return request.Distribution->Refuse(
      this, this->GetFailurePrefix(), request.InputVector, status, nullptr);
  }
  if (reach == InExecute)
  {
    return false;
  }
  const Reach piece = reach == ReachNormals ? Reach::Normals
    : reach == ReachCells                   ? Reach::Cells
    : reach == ReachOperator                ? Reach::Operator
                                            : Reach::Spectrum;
  vtkInformation* info = request.Request;
  return request.Distribution->Run(this, this->GetFailurePrefix(), piece, request.InputVector,
    request.OutputVector,
    [this, info](vtkInformationVector** pieceIn, vtkInformationVector* pieceOut)
    { return this->RequestData(info, pieceIn, pieceOut); },
    status);
}

bool vtkLaplaceBeltramiFilter::StartGeometry(vtkLaplaceBeltramiRequest& request)
{
  return internals::StartRequest(this, request.GetInput(), this->NumberOfNeighborsInUse,
    this->GetFailurePrefix(), request.Geometry, request.Status);
}

namespace
{
void EmptyOutputs(vtkInformationVector* outputVector)
{
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* output =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      output->Initialize();
    }
  }
}
}

int vtkLaplaceBeltramiFilter::RequestData(
  vtkInformation* info, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int status = 1;
  if (!internals::AcceptInput(this, inputVector, status))
  {
    return status;
  }
  // The settings in use are chosen once, on the whole input (not again on a distributed piece).
  struct Depth
  {
    int& Count;
    ~Depth() { --this->Count; }
  } depth{ ++this->RequestDepth };
  if (depth.Count == 1)
  {
    vtkDataObject* given = vtkDataObject::GetData(inputVector[0], 0);
    this->ResolveSettings(given ? given->GetFieldData() : nullptr);
  }
  vtkLaplaceBeltramiRequest request(info, inputVector, outputVector);
  if (this->RunDistributed(request, status))
  {
    // A cloud distributed over MPI ranks (vtkLaplaceBeltramiDistribution.h).
    if (!status)
    {
      EmptyOutputs(outputVector);
    }
    return status || request.Distribution->EndedTogether() ? 1 : 0;
  }
  const char* what = this->GetFailurePrefix();
  status = internals::Guard(this, what, outputVector,
    [&]() -> int
    {
      const bool empty = request.Empty();
      if (empty && !this->ExecutesOnEmptyInput())
      {
        return 1;
      }
      const std::string bad = this->CheckSettings();
      if (!bad.empty())
      {
        return request.Fail(bad);
      }
      const std::string unsuitable = empty ? std::string() : this->CheckInput(request);
      if (!unsuitable.empty())
      {
        return request.Fail(unsuitable);
      }
      if (!empty && this->PreparesGeometry() && !this->StartGeometry(request))
      {
        return request.Status;
      }
      vtkPolyData* input = request.GetInput();
      vtkPolyData* output = request.GetOutputPolyData();
      if (!empty)
      {
        // The input passed through, with field data of its own for the filter's records.
        internals::PassInput(input, output);
        vtkNew<vtkFieldData> fd;
        fd->PassData(input->GetFieldData());
        output->SetFieldData(fd);
      }
      if (!this->Execute(request))
      {
        return 0;
      }
      if (this->GetAbortExecute())
      {
        EmptyOutputs(outputVector); // cancelled: nothing rather than a part
        return 1;
      }
      const internals::Geometry* used =
        request.Kept ? request.Kept : request.Prepared() ? &request.Geometry : nullptr;
      if (used) // none on a distributed cloud: the back-end gave the owned points' output
      {
        internals::AddComputedArrays(*used, output->GetPointData());
        this->RecordSettings(output->GetFieldData(), !used->Boundary.empty(), used->KernelWidth);
      }
      this->UpdateProgress(1.0);
      return 1;
    });
  if (!status)
  {
    const bool together = request.Distribution->EndedTogether(); // reported by rank 0
    if (!request.Error.empty() && !together)
    {
      vtkErrorMacro(<< what << ": " << request.Error << ".");
    }
    EmptyOutputs(outputVector);
    status = together ? 1 : 0;
  }
  return status;
}
