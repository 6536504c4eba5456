// SPDX-License-Identifier: BSD-3-Clause
// vtkLaplaceBeltramiCorrespondence on a small case: a flat region without symmetry and the same
// region rolled onto a cylinder, sampled independently (the accuracy on larger clouds is
// Core.Correspondence.IsometricBend and RealScans.DragonCorrespondence). Output arrays, the
// transfer, the source's arrays passed through, upstream eigenpairs reused, and bad input: no
// target, an empty target, a missing transfer array, a bad landmark, bad settings, each one error
// and an empty output; an empty source gives an empty output and no message. The symmetry
// warning on an ellipsoid, and landmarks lifting it. Cancelling at each stage.
#include "vtkLaplaceBeltramiCorrespondence.h"
#include "vtkLaplaceBeltramiEigenvectors.h"

#include "TestLaplaceBeltramiCloud.h"

#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>
#include <random>

namespace
{
constexpr int Bases = 30;

// n i.i.d. points of the region of Testing/Core/lboTestCorrespondence.h (x in [0, 2], straight
// bottom, curved top, an off-centre hole), rolled onto a cylinder of curvature kappa (0: flat).
// Point arrays: "FlatX" (the x of the flat parametrisation) and "Tag" (the index).
vtkSmartPointer<vtkPolyData> Region(vtkIdType n, unsigned seed, double kappa)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 2.0), uy(0.0, 1.5);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> flat, tag;
  flat->SetName("FlatX");
  tag->SetName("Tag");
  while (points->GetNumberOfPoints() < n)
  {
    const double x = ux(rng), y = uy(rng);
    const double hx = x - 1.35, hy = y - 0.45;
    if (y > 0.7 + 0.25 * x + 0.12 * std::sin(2.5 * x) || hx * hx + hy * hy < 0.18 * 0.18)
    {
      continue;
    }
    if (kappa > 0.0)
    {
      points->InsertNextPoint(std::sin(kappa * x) / kappa, (1.0 - std::cos(kappa * x)) / kappa, y);
    }
    else
    {
      points->InsertNextPoint(x, y, 0.0);
    }
    flat->InsertNextValue(x);
    tag->InsertNextValue(static_cast<double>(tag->GetNumberOfTuples()));
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->GetPointData()->AddArray(flat);
  cloud->GetPointData()->AddArray(tag);
  return cloud;
}

vtkSmartPointer<vtkLaplaceBeltramiCorrespondence> Filter(vtkDataObject* source, vtkDataObject* target)
{
  auto filter = vtkSmartPointer<vtkLaplaceBeltramiCorrespondence>::New();
  filter->SetInputData(0, source);
  if (target)
  {
    filter->SetTargetData(target);
  }
  filter->SetNumberOfBasesStart(10);
  filter->SetNumberOfBasesEnd(Bases);
  filter->AddTransferArray("FlatX");
  return filter;
}

// The arrays, and the map: the transferred x is the target's at the corresponding point, and it
// is near the source's own x. A mirrored or shuffled map is off by about a third of the width (2)
// on average; a correct one by about the spacing (0.03 at 2000 points), so 0.1 separates them.
bool TestOutputs(vtkPolyData* source, vtkPolyData* target)
{
  auto filter = Filter(source, target);
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  filter->Update();
  LB_CHECK(!observer->GetError() && !observer->GetWarning());
  vtkPolyData* out = filter->GetOutput();
  const vtkIdType n = source->GetNumberOfPoints();
  LB_CHECK(out->GetNumberOfPoints() == n);
  auto* ids = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("CorrespondingPointId"));
  vtkDataArray* position = out->GetPointData()->GetArray("CorrespondencePosition");
  vtkDataArray* moved = out->GetPointData()->GetArray("FlatX_Transferred");
  vtkDataArray* tag = out->GetPointData()->GetArray("Tag");
  vtkDataArray* c = out->GetFieldData()->GetArray("FunctionalMap");
  LB_CHECK(ids && position && moved && tag && c);
  LB_CHECK(position->GetNumberOfComponents() == 3);
  LB_CHECK(c->GetNumberOfTuples() == Bases && c->GetNumberOfComponents() == Bases);
  LB_CHECK(out->GetPointData()->GetArray("AreaElement"));
  double error = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const vtkIdType j = ids->GetValue(i);
    LB_CHECK(j >= 0 && j < target->GetNumberOfPoints());
    LB_CHECK(tag->GetTuple1(i) == static_cast<double>(i));
    LB_CHECK(moved->GetTuple1(i) == target->GetPointData()->GetArray("FlatX")->GetTuple1(j));
    double p[3];
    target->GetPoint(j, p);
    for (int k = 0; k < 3; ++k)
    {
      LB_CHECK(position->GetComponent(i, k) == p[k]);
    }
    error += std::abs(moved->GetTuple1(i) - source->GetPointData()->GetArray("FlatX")->GetTuple1(i));
  }
  std::cout << "mean |x error| " << error / static_cast<double>(n) << "\n";
  LB_CHECK(error / static_cast<double>(n) < 0.1);
  return true;
}

// Eigenpairs written upstream are reused: the same map as when the filter computes them.
bool TestReuse(vtkPolyData* source, vtkPolyData* target)
{
  auto direct = Filter(source, target);
  direct->Update();
  vtkNew<vtkLaplaceBeltramiEigenvectors> a, b;
  a->SetInputData(source);
  b->SetInputData(target);
  for (auto* e : { a.Get(), b.Get() })
  {
    e->SetNumberOfEigenpairs(Bases);
  }
  auto reused = vtkSmartPointer<vtkLaplaceBeltramiCorrespondence>::New();
  reused->SetInputConnection(0, a->GetOutputPort());
  reused->SetTargetConnection(b->GetOutputPort());
  reused->SetNumberOfBasesStart(10);
  reused->SetNumberOfBasesEnd(Bases);
  reused->Update();
  vtkDataArray* x = direct->GetOutput()->GetPointData()->GetArray("CorrespondingPointId");
  vtkDataArray* y = reused->GetOutput()->GetPointData()->GetArray("CorrespondingPointId");
  LB_CHECK(x && y && x->GetNumberOfTuples() == y->GetNumberOfTuples());
  vtkIdType same = 0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    same += x->GetTuple1(i) == y->GetTuple1(i) ? 1 : 0;
  }
  // The eigensolver is deterministic, so the two runs see the same eigenpairs.
  LB_CHECK(same == x->GetNumberOfTuples());
  return true;
}

// One error naming `expected`, and an empty output.
bool Fails(vtkLaplaceBeltramiCorrespondence* filter, const std::string& expected)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->Update();
  const std::string message = observer->GetErrorMessage();
  if (message.find(expected) == std::string::npos)
  {
    std::cerr << "expected an error about '" << expected << "', got '" << message << "'\n";
    return false;
  }
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}

// An ellipsoid (semi-axes 1, 0.8, 0.6: three mirror symmetries) onto itself: one warning that
// landmarks are needed, kept in the field data; three landmark pairs off the symmetry planes
// lift it.
bool TestSymmetryWarning()
{
  auto ellipsoid = MakeSphereCloud(2000);
  for (vtkIdType i = 0; i < ellipsoid->GetNumberOfPoints(); ++i)
  {
    double p[3];
    ellipsoid->GetPoint(i, p);
    ellipsoid->GetPoints()->SetPoint(i, p[0], 0.8 * p[1], 0.6 * p[2]);
  }
  auto filter = Filter(ellipsoid, ellipsoid);
  filter->RemoveAllTransferArrays();
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  filter->Update();
  LB_CHECK(observer->GetWarning() &&
    observer->GetWarningMessage().find("landmark") != std::string::npos);
  LB_CHECK(filter->GetOutput()->GetFieldData()->GetAbstractArray("CorrespondenceWarning"));
  for (const vtkIdType i : { 10, 1000, 1900 })
  {
    filter->AddLandmarkPair(i, i);
  }
  vtkNew<vtkTest::ErrorObserver> quiet;
  filter->AddObserver(vtkCommand::WarningEvent, quiet);
  filter->Update();
  LB_CHECK(!quiet->GetWarning());
  LB_CHECK(!filter->GetOutput()->GetFieldData()->GetAbstractArray("CorrespondenceWarning"));
  return true;
}

// Cancelled (SetAbortExecute from a progress observer, as ParaView's Cancel) at each stage: the
// target's eigenbasis (progress 0.3 .. 0.6), the descriptors and ZoomOut (0.6 .. 1): no error, an
// empty output, and a normal run afterwards.
class Canceller : public vtkCommand
{
public:
  static Canceller* New() { return new Canceller; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    if (!this->Fired && *static_cast<double*>(data) >= this->At)
    {
      vtkAlgorithm::SafeDownCast(caller)->SetAbortExecute(1);
      this->Fired = true;
    }
  }
  double At = 2.0;
  bool Fired = false;
};

bool TestCancel(vtkPolyData* source, vtkPolyData* target)
{
  for (const double at : { 0.3, 0.65, 0.8 })
  {
    auto filter = Filter(source, target);
    vtkNew<Canceller> cancel;
    cancel->At = at;
    filter->AddObserver(vtkCommand::ProgressEvent, cancel);
    vtkNew<vtkTest::ErrorObserver> observer;
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->Update();
    LB_CHECK(cancel->Fired && !observer->GetError());
    LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
    filter->SetAbortExecute(0);
    filter->Modified();
    filter->Update();
    LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == source->GetNumberOfPoints());
  }
  return true;
}

bool TestBadInput(vtkPolyData* source, vtkPolyData* target)
{
  LB_CHECK(Fails(Filter(source, nullptr), "no target point set"));
  vtkNew<vtkPolyData> empty;
  LB_CHECK(Fails(Filter(source, empty), "has no points"));
  auto missing = Filter(source, target);
  missing->AddTransferArray("NoSuchArray");
  LB_CHECK(Fails(missing, "no point array 'NoSuchArray'"));
  auto landmark = Filter(source, target);
  landmark->AddLandmarkPair(0, target->GetNumberOfPoints());
  LB_CHECK(Fails(landmark, "landmark pair"));
  auto order = Filter(source, target);
  order->SetNumberOfBasesStart(40);
  LB_CHECK(Fails(order, "NumberOfBasesEnd"));
  auto tooMany = Filter(source, Region(25, 5, 0.0));
  LB_CHECK(Fails(tooMany, "Cannot compute a correspondence"));
  // An empty source: an empty output, no message.
  auto none = Filter(empty, target);
  vtkNew<vtkTest::ErrorObserver> observer;
  none->AddObserver(vtkCommand::ErrorEvent, observer);
  none->Update();
  LB_CHECK(!observer->GetError() && none->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}
}

int TestLaplaceBeltramiCorrespondence(int, char*[])
{
  const auto source = Region(2000, 1, 0.0);
  const auto target = Region(2000, 2, 1.5);
  bool ok = TestOutputs(source, target);
  ok = TestReuse(source, target) && ok;
  ok = TestSymmetryWarning() && ok;
  ok = TestCancel(source, target) && ok;
  ok = TestBadInput(source, target) && ok;
  return ok ? 0 : 1;
}
