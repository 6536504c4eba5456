// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSkeleton.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "lboSkeleton.h"

#include "vtkCellArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <vector>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiSkeleton);

vtkLaplaceBeltramiSkeleton::vtkLaplaceBeltramiSkeleton()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkLaplaceBeltramiSkeleton::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ContractionWeight: " << this->ContractionWeight << "\n";
  os << indent << "ContractionGrowth: " << this->ContractionGrowth << "\n";
  os << indent << "AttractionWeight: " << this->AttractionWeight << "\n";
  os << indent << "AreaRatio: " << this->AreaRatio << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "SampleRadiusFactor: " << this->SampleRadiusFactor << "\n";
  os << indent << "LoopLength: " << this->LoopLength << "\n";
}

int vtkLaplaceBeltramiSkeleton::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

namespace
{
vtkSmartPointer<vtkIdTypeArray> MakeIdArray(const char* name, const std::vector<lbo::Index>& ids)
{
  auto array = vtkSmartPointer<vtkIdTypeArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(ids.size()));
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    array->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(ids[i]));
  }
  return array;
}

// The skeleton as nodes and line cells, its point and field data.
void FillSkeleton(const lbo::CurveSkeleton& skeleton, const Eigen::Vector3d& center,
  const std::vector<lbo::Index>& nodeOfInput, vtkPolyData* lines)
{
  const lbo::Index count = skeleton.Nodes.cols();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(count);
  for (lbo::Index k = 0; k < count; ++k)
  {
    const Eigen::Vector3d p = skeleton.Nodes.col(k) + center;
    points->SetPoint(k, p.data());
  }
  vtkNew<vtkCellArray> cells;
  std::vector<lbo::Index> degree(static_cast<std::size_t>(count), 0);
  for (const auto& [a, b] : skeleton.Edges)
  {
    const vtkIdType ends[2] = { static_cast<vtkIdType>(a), static_cast<vtkIdType>(b) };
    cells->InsertNextCell(2, ends);
    ++degree[static_cast<std::size_t>(a)];
    ++degree[static_cast<std::size_t>(b)];
  }
  std::vector<lbo::Index> members(static_cast<std::size_t>(count), 0);
  for (const lbo::Index k : nodeOfInput)
  {
    ++members[static_cast<std::size_t>(k)];
  }
  lines->SetPoints(points);
  lines->SetLines(cells);
  lines->GetPointData()->AddArray(MakeIdArray("NodeDegree", degree));
  lines->GetPointData()->AddArray(MakeIdArray("NumberOfPoints", members));
  const lbo::SkeletonTopology shape = lbo::Topology(skeleton);
  const double loops = static_cast<double>(shape.Loops);
  const double branches = static_cast<double>(shape.Branches);
  const double junctions = static_cast<double>(shape.Junctions);
  vtkFieldData* fd = lines->GetFieldData();
  fd->AddArray(internals::MakeScalarArray("NumberOfLoops", &loops, 1));
  fd->AddArray(internals::MakeScalarArray("NumberOfBranches", &branches, 1));
  fd->AddArray(internals::MakeScalarArray("NumberOfJunctions", &junctions, 1));
}
}

std::string vtkLaplaceBeltramiSkeleton::CheckSettings()
{
  return internals::FirstOutOfRange(this->Superclass::CheckSettings(),
    { vtkLaplaceBeltramiSetting(ContractionWeight), vtkLaplaceBeltramiSetting(ContractionGrowth),
      vtkLaplaceBeltramiSetting(AttractionWeight), vtkLaplaceBeltramiSetting(AreaRatio),
      vtkLaplaceBeltramiSetting(MaximumIterations),
      vtkLaplaceBeltramiSetting(SampleRadiusFactor), vtkLaplaceBeltramiSetting(LoopLength) });
}

int vtkLaplaceBeltramiSkeleton::Execute(vtkLaplaceBeltramiRequest& request)
{
  vtkPolyData* input = request.GetInput();
  vtkPolyData* output = request.GetOutputPolyData();
  vtkPolyData* lines = request.GetOutputPolyData(1);
  internals::Geometry& g = request.Geometry;
  lbo::SparseMatrix stiffness;
  std::string failure = internals::BuildOperatorWithinMemory(this, input, g, stiffness);
  if (this->CheckAbort())
  {
    return 1;
  }
  if (!failure.empty())
  {
    return request.Fail(failure);
  }
  this->SetProgressText("contraction");
  this->UpdateProgress(0.5);
  lbo::ContractionOptions options;
  options.ContractionWeight = this->ContractionWeight;
  options.ContractionGrowth = this->ContractionGrowth;
  options.AttractionWeight = this->AttractionWeight;
  options.AreaRatio = this->AreaRatio;
  options.MaximumIterations = this->MaximumIterations;
  lbo::ContractionResult contraction;
  const lbo::Status contracted = lbo::Contract(g.Merged->GetPoints(), stiffness, g.Area,
    options, contraction, [this](int step) {
      this->UpdateProgress(0.5 + 0.4 * step / this->MaximumIterations);
      return !this->CheckAbort();
    });
  if (this->GetAbortOutput())
  {
    return 1;
  }
  if (!contracted.Ok)
  {
    return request.Fail(contracted.Message);
  }
  this->SetProgressText("skeleton");
  this->UpdateProgress(0.9);
  lbo::SkeletonOptions curve;
  curve.SampleRadius = this->SampleRadiusFactor * lbo::Median(g.Cloud->GetSpacing());
  curve.LoopLength = this->LoopLength;
  const lbo::CurveSkeleton skeleton =
    lbo::BuildCurveSkeleton(contraction.Contracted, stiffness, curve);

  // One entry per input point: coincident and detached points take their distinct point's.
  const lbo::PointMap& map = g.Map();
  std::vector<lbo::Index> nodeOfInput(static_cast<std::size_t>(g.InputSize()));
  for (lbo::Index i = 0; i < g.InputSize(); ++i)
  {
    nodeOfInput[static_cast<std::size_t>(i)] =
      skeleton.NodeOfPoint[static_cast<std::size_t>(map.Target[static_cast<std::size_t>(i)])];
  }
  Eigen::MatrixXd moved = contraction.Contracted.transpose();
  if (!map.IsIdentity())
  {
    moved = lbo::ExpandRows(moved, map);
  }
  moved.rowwise() += g.Center.transpose();

  vtkPointData* pd = output->GetPointData();
  pd->AddArray(internals::MakeMatrixArray("ContractedPoints", moved));
  pd->AddArray(MakeIdArray("SkeletonNode", nodeOfInput));
  pd->SetActiveScalars("SkeletonNode");
  const double iterations = contraction.Iterations;
  const double ratio = contraction.AreaRatio.empty() ? 1.0 : contraction.AreaRatio.back();
  vtkFieldData* fd = output->GetFieldData();
  fd->AddArray(internals::MakeScalarArray("ContractionIterations", &iterations, 1));
  fd->AddArray(internals::MakeScalarArray("AreaRatio", &ratio, 1));
  FillSkeleton(skeleton, g.Center, nodeOfInput, lines);
  return 1;
}
