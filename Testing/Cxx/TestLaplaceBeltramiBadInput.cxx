// SPDX-License-Identifier: BSD-3-Clause
// Every filter on input it cannot use, or can use only with a fallback: one clear error and an
// empty (valid) output, or a warning and the documented fallback.
#include "TestLaplaceBeltramiInputs.h"

#include "vtkDoubleArray.h"
#include "vtkMathUtilities.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <iostream>
#include <limits>

namespace
{
// Every filter gives exactly one error containing `what` (and no output) on `input`; the geodesic
// distance `geodesic` instead, when given (it checks its sources before the cloud).
bool ExpectErrorFromEveryFilter(
  vtkPointSet* input, const std::string& expected, const std::string& geodesic = "")
{
  for (const auto& filter : AllFilters())
  {
    const std::string what =
      !geodesic.empty() && filter->IsA("vtkLaplaceBeltramiGeodesicDistance") ? geodesic : expected;
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, input, observer);
    const std::string message = observer->GetErrorMessage();
    if (message.find(what) == std::string::npos)
    {
      std::cerr << filter->GetClassName() << ": expected an error about '" << what << "', got '"
                << message << "'\n";
      return false;
    }
    // One vtkErrorMacro from the filter (the executive adds its own line, without "Cannot").
    LB_CHECK(message.find("Cannot", message.find("Cannot") + 1) == std::string::npos);
    LB_CHECK(filter->GetOutputDataObject(0) &&
      vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints() == 0);
  }
  return true;
}

bool TestEmptyInput()
{
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkUnstructuredGrid> grid;
  for (vtkPointSet* empty : { static_cast<vtkPointSet*>(poly), static_cast<vtkPointSet*>(grid) })
  {
    for (const auto& filter : AllFilters())
    {
      vtkNew<vtkTest::ErrorObserver> observer;
      RunObserved(filter, empty, observer);
      LB_CHECK(!observer->GetError() && !observer->GetWarning());
      vtkPointSet* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
      // Every filter gives a vtkPolyData (vtkLaplaceBeltramiFilter.h), empty here.
      LB_CHECK(out && out->IsA("vtkPolyData") && out->GetNumberOfPoints() == 0);
    }
  }
  return true;
}

// 1, 2 and 3 points: a tangent plane needs 4.
bool TestTooFewPoints()
{
  for (const vtkIdType n : { 1, 2, 3 })
  {
    // A single point's "Tag" is 0: the geodesic distance has no source.
    LB_CHECK(ExpectErrorFromEveryFilter(
      MakeSphereCloud(n), "needs at least 4", n == 1 ? "'Tag' is zero at every point" : ""));
  }
  return true;
}

// 10 points and the default 20 neighbours: a warning, and every neighbour is used.
bool TestFewerPointsThanNeighbors()
{
  auto cloud = MakeSphereCloud(10);
  for (const auto& filter : AllFilters())
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, cloud, observer);
    LB_CHECK(!observer->GetError());
    LB_CHECK(observer->GetWarningMessage().find("only 9 other distinct points; using 9") !=
      std::string::npos);
    vtkPointSet* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
    LB_CHECK(out->GetNumberOfPoints() == 10 && AllFinite(out->GetPointData()->GetNormals()));
  }
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(cloud);
  eigen->Update();
  vtkDataArray* area = eigen->GetOutput()->GetPointData()->GetArray("AreaElement");
  LB_CHECK(AllFinite(area) && area->GetRange()[0] > 0.0);
  return true;
}

// NumberOfEigenpairs (and NumberOfBases) of 0 or below are clamped to 1, the documented range;
// more than the points are reduced to the points with a warning (see also
// TestLaplaceBeltramiEigenvectors).
bool TestEigenpairCounts()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  for (const int count : { 0, -5 })
  {
    eigen->SetNumberOfEigenpairs(count);
    LB_CHECK(eigen->GetNumberOfEigenpairs() == 1);
  }
  eigen->SetInputData(MakeSphereCloud(500));
  eigen->Update();
  vtkDataArray* values = eigen->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(values && values->GetNumberOfTuples() == 1);
  // The constant mode: zero to the solver's accuracy, about 1e-10 |sigma| with
  // sigma = -1 / (4 pi) (lboEigensolver.h).
  LB_CHECK(std::abs(values->GetComponent(0, 0)) < 1e-9);

  vtkNew<vtkLaplaceBeltramiReconstruction> reconstruction;
  reconstruction->SetNumberOfBases(-1);
  LB_CHECK(reconstruction->GetNumberOfBases() == 1);
  vtkNew<vtkTest::ErrorObserver> observer;
  reconstruction->SetNumberOfBases(10000);
  RunObserved(reconstruction, MakeSphereCloud(30), observer);
  LB_CHECK(!observer->GetError() && observer->GetWarning());
  LB_CHECK(AllFinite(reconstruction->GetOutput()->GetPointData()->GetArray("ReconstructionError")));
  return true;
}

// All points on a line, at irregular spacings and with a float offset: no surface.
bool TestCollinear()
{
  std::vector<std::array<double, 3>> line;
  for (int i = 0; i < 200; ++i)
  {
    const double t = i + 0.3 * std::sin(1.7 * i);
    line.push_back({ 1e3 + 0.5 * t, 2.0 - 0.25 * t, 0.125 * t });
  }
  return ExpectErrorFromEveryFilter(MakeCloud(line), "straight line");
}

// All points at one position, and all but two at one of three: fewer than 4 distinct points.
bool TestIdentical()
{
  const std::vector<std::array<double, 3>> same(100, { 0.5, -1.0, 2.0 });
  LB_CHECK(ExpectErrorFromEveryFilter(MakeCloud(same), "only 1 distinct position "));
  std::vector<std::array<double, 3>> three(100, { 0.0, 0.0, 0.0 });
  three[10] = { 1.0, 0.0, 0.0 };
  three[20] = { 0.0, 1.0, 0.0 };
  return ExpectErrorFromEveryFilter(MakeCloud(three), "only 3 distinct positions");
}

bool TestNonFiniteCoordinates()
{
  for (const double bad : { std::nan(""), std::numeric_limits<double>::infinity() })
  {
    auto cloud = MakeSphereCloud(200);
    cloud->GetPoints()->SetPoint(17, 0.0, bad, 0.0);
    cloud->GetPoints()->SetPoint(40, bad, 0.0, 0.0);
    LB_CHECK(ExpectErrorFromEveryFilter(cloud, "2 of the 200 points have a non-finite coordinate"));
    LB_CHECK(ExpectErrorFromEveryFilter(cloud, "the first is point 17"));
  }
  return true;
}

// An unusable input "Normals" array (a NaN or zero vector, or 2 components): a warning, normals
// estimated instead (replacing that array), and correct areas: within 1 % of 4 pi on 2000
// points (the cell error is of order (h / R)^2, 0.2 % here; see Core.AreaElements).
bool TestBadNormals()
{
  for (int kind = 0; kind < 3; ++kind)
  {
    auto cloud = MakeSphereCloud(2000);
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(kind == 2 ? 2 : 3);
    normals->SetNumberOfTuples(2000);
    normals->Fill(1.0);
    if (kind == 0)
    {
      normals->SetComponent(3, 1, std::nan(""));
    }
    if (kind == 1)
    {
      normals->SetTuple3(4, 0.0, 0.0, 0.0);
    }
    cloud->GetPointData()->AddArray(normals);
    vtkNew<vtkLaplaceBeltramiAreaElements> filter;
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, cloud, observer);
    LB_CHECK(!observer->GetError());
    LB_CHECK(observer->GetWarningMessage().find("Estimating normals instead") != std::string::npos);
    vtkPointSet* out = filter->GetOutput();
    vtkDataArray* estimated = out->GetPointData()->GetNormals();
    LB_CHECK(estimated && estimated->GetNumberOfComponents() == 3 && AllFinite(estimated));
    vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
    LB_CHECK(vtkMathUtilities::FuzzyCompare(Total(area), 4.0 * M_PI, 0.01 * 4.0 * M_PI));
    LB_CHECK(PassesThrough(cloud, out, false, { "Normals" }));
  }
  return true;
}

// An unusable input "AreaElement" (a negative, zero or NaN value, or 2 components) given to the
// operators: a warning, areas computed instead, and the spectrum is right: l = 1 within 5 % of 2
// (as in TestLaplaceBeltramiEigenvectors), for both operators.
bool TestBadAreaElement()
{
  for (int kind = 0; kind < 4; ++kind)
  {
    for (const int type :
      { vtkLaplaceBeltramiEigenvectors::FiniteVolume, vtkLaplaceBeltramiEigenvectors::HeatKernel })
    {
      auto cloud = MakeSphereCloud(2000);
      vtkNew<vtkDoubleArray> area;
      area->SetName("AreaElement");
      area->SetNumberOfComponents(kind == 3 ? 2 : 1);
      area->SetNumberOfTuples(2000);
      area->Fill(4.0 * M_PI / 2000.0);
      area->SetComponent(11, 0, kind == 0 ? -1.0 : (kind == 1 ? 0.0 : std::nan("")));
      cloud->GetPointData()->AddArray(area);
      vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
      filter->SetOperatorType(type);
      filter->SetNumberOfEigenpairs(4);
      vtkNew<vtkTest::ErrorObserver> observer;
      RunObserved(filter, cloud, observer);
      LB_CHECK(!observer->GetError());
      LB_CHECK(
        observer->GetWarningMessage().find("Computing area elements instead") != std::string::npos);
      vtkPointSet* out = filter->GetOutput();
      vtkDataArray* computed = out->GetPointData()->GetArray("AreaElement");
      LB_CHECK(computed && computed->GetNumberOfComponents() == 1 && computed->GetRange()[0] > 0.0);
      vtkDataArray* values = out->GetFieldData()->GetArray("Eigenvalues");
      LB_CHECK(values && vtkMathUtilities::FuzzyCompare(values->GetComponent(1, 0), 2.0, 0.1));
    }
  }
  return true;
}

// A selected array with a NaN has no Laplacian and no reconstruction.
bool TestNonFiniteArray()
{
  auto cloud = MakeSphereCloud(300);
  vtkDataArray* tag = cloud->GetPointData()->GetArray("Tag");
  tag->SetComponent(5, 0, std::nan(""));
  vtkNew<vtkLaplaceBeltramiOperator> op;
  vtkNew<vtkLaplaceBeltramiReconstruction> reconstruction;
  for (vtkAlgorithm* filter :
    { static_cast<vtkAlgorithm*>(op), static_cast<vtkAlgorithm*>(reconstruction) })
  {
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, cloud, observer);
    LB_CHECK(
      observer->GetErrorMessage().find("'Tag' holds non-finite values") != std::string::npos);
    LB_CHECK(vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints() == 0);
  }
  return true;
}

// The VTK tests link the serial module only: every filter runs on the serial back-end, which
// finds every input serial (the parallel module's object factory is not loaded).
bool TestSerialBackEnd()
{
  for (const auto& filter : AllFilters())
  {
    LB_CHECK(std::string(filter->GetDistributionClassName()) == "vtkLaplaceBeltramiDistribution");
  }
  return true;
}
}

int TestLaplaceBeltramiBadInput(int, char*[])
{
  const bool ok = TestSerialBackEnd() && TestEmptyInput() && TestTooFewPoints() && TestFewerPointsThanNeighbors() &&
    TestEigenpairCounts() && TestCollinear() && TestIdentical() && TestNonFiniteCoordinates() &&
    TestBadNormals() && TestBadAreaElement() && TestNonFiniteArray();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
