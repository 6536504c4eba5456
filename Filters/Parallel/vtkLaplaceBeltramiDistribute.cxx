// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiDistribute.h"

#include "vtkLaplaceBeltramiArrays.h"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkDistributedPointCloudFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace internals = vtkLaplaceBeltramiInternals;

vtkStandardNewMacro(vtkLaplaceBeltramiDistribute);

namespace
{
constexpr const char* GlobalIdsName = "GlobalPointIds";
constexpr const char* CoordinatesName = "vtkLaplaceBeltramiDistributeCoordinates";
}

void vtkLaplaceBeltramiDistribute::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkLaplaceBeltramiDistribute::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

int vtkLaplaceBeltramiDistribute::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  const vtkSmartPointer<vtkPointSet> input = internals::PointSetInput(inputVector);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  auto* controller =
    vtkMPIController::SafeDownCast(vtkMultiProcessController::GetGlobalController());
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  const vtkIdType n = input && input->GetPoints() ? input->GetNumberOfPoints() : 0;

  // Global ids: the input's global-id attribute on every rank, else rank offset + index.
  std::vector<vtkIdType> counts(ranks, n);
  if (ranks > 1)
  {
    controller->AllGather(&n, counts.data(), 1);
  }
  vtkIdType offset = 0;
  for (int r = 0; r < (ranks > 1 ? controller->GetLocalProcessId() : 0); ++r)
  {
    offset += counts[r];
  }
  auto* given =
    vtkIdTypeArray::SafeDownCast(input ? input->GetPointData()->GetGlobalIds() : nullptr);
  int haveIds =
    n == 0 || (given && given->GetNumberOfComponents() == 1 && given->GetNumberOfTuples() == n);
  if (ranks > 1)
  {
    int all = haveIds;
    controller->AllReduce(&haveIds, &all, 1, vtkCommunicator::MIN_OP);
    haveIds = all;
  }

  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPoints> points;
  points->SetDataType(n > 0 ? input->GetPoints()->GetDataType() : VTK_DOUBLE);
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetName(CoordinatesName);
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(GlobalIdsName);
  ids->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    input->GetPoints()->GetData()->GetTuple(i, x);
    points->SetPoint(i, x);
    xyz->SetTuple(i, x);
    ids->SetValue(i, haveIds ? given->GetValue(i) : offset + i);
  }
  cloud->SetPoints(points);
  if (input)
  {
    vtkPointData* in = input->GetPointData();
    for (int a = 0; a < in->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = in->GetAbstractArray(a);
      if (array->GetName() && array != given && array->GetNumberOfTuples() == n)
      {
        cloud->GetPointData()->AddArray(array);
      }
    }
    cloud->GetPointData()->CopyAllOn();
  }
  cloud->GetPointData()->AddArray(xyz);
  // A plain array on the way: point data copies drop the global-id attribute by default.
  cloud->GetPointData()->AddArray(ids);

  vtkSmartPointer<vtkPolyData> spread = cloud.Get();
  if (ranks > 1)
  {
    vtkNew<vtkDistributedPointCloudFilter> distribute;
    distribute->SetController(controller);
    distribute->SetInputData(cloud);
    distribute->Update();
    spread = vtkPolyData::SafeDownCast(distribute->GetOutputDataObject(0));
  }
  if (!spread)
  {
    vtkErrorMacro("Cannot distribute the cloud: vtkDistributedPointCloudFilter gave no point set.");
    return 0;
  }

  // The rank's points in ascending global id, coordinates from the double copy.
  vtkPointData* spd = spread->GetPointData();
  auto* sids = vtkIdTypeArray::SafeDownCast(spd->GetAbstractArray(GlobalIdsName));
  auto* sxyz = vtkDoubleArray::SafeDownCast(spd->GetAbstractArray(CoordinatesName));
  const vtkIdType m = spread->GetNumberOfPoints();
  if (m > 0 && (!sids || !sxyz))
  {
    vtkErrorMacro("Cannot distribute the cloud: the global ids were lost on the way.");
    return 0;
  }
  std::vector<vtkIdType> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b) { return sids->GetValue(a) < sids->GetValue(b); });
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(points->GetDataType());
  outPoints->SetNumberOfPoints(m);
  for (vtkIdType i = 0; i < m; ++i)
  {
    double x[3];
    sxyz->GetTuple(order[i], x);
    outPoints->SetPoint(i, x);
  }
  output->SetPoints(outPoints);
  vtkPointData* opd = output->GetPointData();
  for (int a = 0; a < spd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* from = spd->GetAbstractArray(a);
    const char* name = from->GetName();
    if (!name || std::string(name) == CoordinatesName)
    {
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> to = vtk::TakeSmartPointer(from->NewInstance());
    to->SetName(name);
    to->SetNumberOfComponents(from->GetNumberOfComponents());
    to->SetNumberOfTuples(m);
    for (vtkIdType i = 0; i < m; ++i)
    {
      to->SetTuple(i, order[i], from);
    }
    opd->AddArray(to);
  }
  if (input)
  {
    vtkPointData* in = input->GetPointData();
    for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
    {
      vtkAbstractArray* active = in->GetAbstractAttribute(t);
      if (t != vtkDataSetAttributes::GLOBALIDS && active && active->GetName() &&
          opd->GetAbstractArray(active->GetName()))
      {
        opd->SetActiveAttribute(active->GetName(), t);
      }
    }
    output->GetFieldData()->ShallowCopy(input->GetFieldData());
  }
  opd->SetActiveAttribute(GlobalIdsName, vtkDataSetAttributes::GLOBALIDS);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < m; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetVerts(verts);
  return 1;
}
