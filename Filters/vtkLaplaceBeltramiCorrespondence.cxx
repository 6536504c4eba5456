// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiCorrespondence.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiRequest.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "lboCorrespondence.h"

#include "vtkAbstractArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <algorithm>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiCorrespondence);

vtkLaplaceBeltramiCorrespondence::vtkLaplaceBeltramiCorrespondence()
{
  this->SetNumberOfInputPorts(2);
}

void vtkLaplaceBeltramiCorrespondence::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBasesStart: " << this->NumberOfBasesStart << "\n";
  os << indent << "NumberOfBasesEnd: " << this->NumberOfBasesEnd << "\n";
  os << indent << "ZoomOutStep: " << this->ZoomOutStep << "\n";
  os << indent << "SubsampleSize: " << this->SubsampleSize << "\n";
  os << indent << "Descriptors: " << this->Descriptors << "\n";
  os << indent << "NumberOfDescriptors: " << this->NumberOfDescriptors << "\n";
  os << indent << "TransferArrays:";
  for (const auto& name : this->TransferArrays)
  {
    os << " " << name;
  }
  os << "\n" << indent << "LandmarkPairs:";
  for (const auto& l : this->Landmarks)
  {
    os << " (" << l.first << ", " << l.second << ")";
  }
  os << "\n";
}

void vtkLaplaceBeltramiCorrespondence::AddTransferArray(const char* name)
{
  if (name && *name &&
    std::find(this->TransferArrays.begin(), this->TransferArrays.end(), name) ==
      this->TransferArrays.end())
  {
    this->TransferArrays.emplace_back(name);
    this->Modified();
  }
}

void vtkLaplaceBeltramiCorrespondence::RemoveAllTransferArrays()
{
  if (!this->TransferArrays.empty())
  {
    this->TransferArrays.clear();
    this->Modified();
  }
}

void vtkLaplaceBeltramiCorrespondence::AddLandmarkPair(vtkIdType source, vtkIdType target)
{
  this->Landmarks.emplace_back(source, target);
  this->Modified();
}

void vtkLaplaceBeltramiCorrespondence::RemoveAllLandmarkPairs()
{
  if (!this->Landmarks.empty())
  {
    this->Landmarks.clear();
    this->Modified();
  }
}

int vtkLaplaceBeltramiCorrespondence::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  if (port == 1)
  {
    // Optional for the pipeline, so that a missing target gives this filter's own message.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

std::string vtkLaplaceBeltramiCorrespondence::CheckSettings()
{
  const std::string bad = internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(NumberOfBasesStart), vtkLaplaceBeltramiSetting(NumberOfBasesEnd),
      vtkLaplaceBeltramiSetting(ZoomOutStep), vtkLaplaceBeltramiSetting(SubsampleSize),
      vtkLaplaceBeltramiSetting(Descriptors), vtkLaplaceBeltramiSetting(NumberOfDescriptors) });
  if (!bad.empty() || this->NumberOfBasesEnd >= this->NumberOfBasesStart)
  {
    return bad;
  }
  return "NumberOfBasesEnd (" + std::to_string(this->NumberOfBasesEnd) +
    ") is below NumberOfBasesStart (" + std::to_string(this->NumberOfBasesStart) +
    "); the map grows from the one to the other";
}

std::string vtkLaplaceBeltramiCorrespondence::CheckInput(vtkLaplaceBeltramiRequest& request)
{
  vtkPolyData* source = request.GetInput(0);
  vtkPolyData* target = request.GetInput(1);
  if (!target)
  {
    return "there is no target point set; connect one to the second input (port 1)";
  }
  if (target->GetNumberOfPoints() == 0)
  {
    return "the target point set (port 1) has no points";
  }
  for (const auto& name : this->TransferArrays)
  {
    if (!target->GetPointData()->GetAbstractArray(name.c_str()))
    {
      return "the target has no point array '" + name + "' to transfer";
    }
  }
  for (const auto& l : this->Landmarks)
  {
    if (l.first < 0 || l.first >= source->GetNumberOfPoints() || l.second < 0 ||
      l.second >= target->GetNumberOfPoints())
    {
      return "the landmark pair (" + std::to_string(l.first) + ", " + std::to_string(l.second) +
        ") names a point id beyond the source's " + std::to_string(source->GetNumberOfPoints()) +
        " or the target's " + std::to_string(target->GetNumberOfPoints()) + " points";
    }
  }
  return {};
}

int vtkLaplaceBeltramiCorrespondence::Execute(vtkLaplaceBeltramiRequest& request)
{
  // Each input's eigenbasis, one row per input point: the source's through this request (its
  // geometry gives the output's computed arrays), the target's through a request on port 1.
  vtkLaplaceBeltramiRequest targetRequest = request.ForInput(1);
  const int count = this->NumberOfBasesEnd;
  if (!this->GetBasis(request, count, "bases (NumberOfBasesEnd)", true, false))
  {
    return request.Status;
  }
  this->UpdateProgress(0.3);
  if (!this->GetBasis(targetRequest, count, "bases (NumberOfBasesEnd)", true, false))
  {
    return targetRequest.Status;
  }
  this->UpdateProgress(0.6);
  vtkPolyData* source = request.GetInput(0);
  vtkPolyData* target = targetRequest.GetInput();
  lbo::Points sourcePoints, targetPoints;
  Eigen::Vector3d center;
  std::string why = internals::GetPoints(source, sourcePoints, center);
  why = why.empty() ? internals::GetPoints(target, targetPoints, center) : why;
  if (!why.empty())
  {
    return request.Fail(why);
  }

  lbo::CorrespondenceOptions options;
  options.NumberOfBasesStart = this->NumberOfBasesStart;
  options.NumberOfBasesEnd = this->NumberOfBasesEnd;
  options.ZoomOutStep = this->ZoomOutStep;
  options.SubsampleSize = this->SubsampleSize;
  options.Descriptors = this->Descriptors == HEAT ? lbo::DescriptorType::Heat
    : this->Descriptors == WAVE_AND_HEAT          ? lbo::DescriptorType::WaveAndHeat
                                                  : lbo::DescriptorType::Wave;
  options.NumberOfDescriptors = this->NumberOfDescriptors;
  for (const auto& l : this->Landmarks)
  {
    options.Landmarks.emplace_back(l.first, l.second);
  }
  options.Schedule = internals::MakeSchedule(this);
  options.Abort = [this] { return this->GetAbortExecute() != 0; };
  options.Progress = [this](double done) { this->UpdateProgress(0.6 + 0.4 * done); };
  const lbo::CorrespondenceResult result = lbo::ComputeCorrespondence(
    lbo::SpectralShape{ request.Basis, request.Eigenvalues, request.BasisArea, sourcePoints },
    lbo::SpectralShape{ targetRequest.Basis, targetRequest.Eigenvalues, targetRequest.BasisArea,
      targetPoints },
    options);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  if (!result.Outcome.Ok)
  {
    return request.Fail(result.Outcome.Message);
  }

  vtkPolyData* output = request.GetOutputPolyData();
  vtkPointData* pd = output->GetPointData();
  const vtkIdType n = source->GetNumberOfPoints();
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("CorrespondingPointId");
  ids->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> position;
  position->SetName("CorrespondencePosition");
  position->SetNumberOfComponents(3);
  position->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    ids->SetValue(i, result.Map[i]);
    double p[3];
    target->GetPoint(result.Map[i], p);
    position->SetTypedTuple(i, p);
  }
  pd->AddArray(ids);
  pd->AddArray(position);
  for (const auto& name : this->TransferArrays)
  {
    vtkAbstractArray* from = target->GetPointData()->GetAbstractArray(name.c_str());
    vtkSmartPointer<vtkAbstractArray> to = vtk::TakeSmartPointer(from->NewInstance());
    to->SetName((name + "_Transferred").c_str());
    to->SetNumberOfComponents(from->GetNumberOfComponents());
    to->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      to->SetTuple(i, result.Map[i], from);
    }
    pd->AddArray(to);
  }
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(internals::MakeMatrixArray("FunctionalMap", result.FunctionalMap));
  if (!result.Warning.empty())
  {
    vtkWarningMacro(<< "Correspondence: " << result.Warning << ".");
    vtkNew<vtkStringArray> warning;
    warning->SetName("CorrespondenceWarning");
    warning->InsertNextValue(result.Warning);
    fd->AddArray(warning);
  }
  return 1;
}
