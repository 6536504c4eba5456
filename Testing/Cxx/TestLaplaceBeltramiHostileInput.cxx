// SPDX-License-Identifier: BSD-3-Clause
// Hostile input, second round (issue 14): library exceptions, NaN and out-of-range settings,
// input arrays of the wrong length, association or type, active normals of another name, one
// stray far point, curves and volumes, scales near the limits of double, non-point-set inputs,
// families of arrays, settings recorded by an earlier filter, sparse background outliers, narrow
// strips and the memory limit. Each case ends in a correct result or one message naming its cause.
#include "TestLaplaceBeltramiInputs.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkFloatArray.h"
#include "vtkLaplaceBeltramiGeodesicDistance.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"
#include "vtkMathUtilities.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"
#include "vtkRectilinearGrid.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <stdexcept>

namespace
{
vtkIdType OutputPoints(vtkAlgorithm* filter)
{
  auto* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
  return out ? out->GetNumberOfPoints() : -1;
}

vtkDataArray* Values(vtkPointSet* out)
{
  return out->GetFieldData()->GetArray("Eigenvalues");
}

// Every floating setting of every filter set to NaN (which passes the clamp macros): one error
// naming the setting and an empty output, at once (RadiusFactor = NaN used to make the widening
// cell search endless, SmoothingWidthFactor = NaN every MeanCurvature NaN, KernelSupport = NaN it
// 0). The other specials (inf, -inf, 0, negative, huge) are clamped by the setters into range;
// lboTestProperties and the test below cover what they do.
bool TestNaNSettings()
{
  auto cloud = MakeSphereCloud(500);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case
  {
    const char* Name;
    std::function<vtkSmartPointer<vtkLaplaceBeltramiFilter>()> Make;
  };
  const auto cellSettings = [nan](vtkLaplaceBeltramiAlgorithm* f, const std::string& name)
  {
    if (name == "Radius")
      f->SetRadius(nan);
    if (name == "RadiusFactor")
      f->SetRadiusFactor(nan);
  };
  const auto kernelSettings = [nan](vtkLaplaceBeltramiOperatorAlgorithm* f, const std::string& name)
  {
    f->SetOperatorTypeToHeatKernel();
    if (name == "KernelWidth")
      f->SetKernelWidth(nan);
    if (name == "KernelWidthFactor")
      f->SetKernelWidthFactor(nan);
    if (name == "KernelSupport")
      f->SetKernelSupport(nan);
  };
  std::vector<std::pair<std::string, vtkSmartPointer<vtkLaplaceBeltramiFilter>>> cases;
  {
    auto normals = vtkSmartPointer<vtkLaplaceBeltramiNormals>::New();
    normals->SetRobustIterations(5);
    normals->SetRobustScale(nan);
    cases.emplace_back("RobustScale", normals);
  }
  for (const char* name : { "Radius", "RadiusFactor" })
  {
    auto area = vtkSmartPointer<vtkLaplaceBeltramiAreaElements>::New();
    cellSettings(area, name);
    cases.emplace_back(name, area);
    auto eigen = vtkSmartPointer<vtkLaplaceBeltramiEigenvectors>::New();
    cellSettings(eigen, name);
    cases.emplace_back(name, eigen);
    auto op = vtkSmartPointer<vtkLaplaceBeltramiOperator>::New();
    cellSettings(op, name);
    cases.emplace_back(name, op);
    auto rec = vtkSmartPointer<vtkLaplaceBeltramiReconstruction>::New();
    cellSettings(rec, name);
    cases.emplace_back(name, rec);
  }
  for (const char* name : { "KernelWidth", "KernelWidthFactor", "KernelSupport" })
  {
    auto eigen = vtkSmartPointer<vtkLaplaceBeltramiEigenvectors>::New();
    kernelSettings(eigen, name);
    cases.emplace_back(name, eigen);
    auto op = vtkSmartPointer<vtkLaplaceBeltramiOperator>::New();
    kernelSettings(op, name);
    cases.emplace_back(name, op);
    auto rec = vtkSmartPointer<vtkLaplaceBeltramiReconstruction>::New();
    kernelSettings(rec, name);
    cases.emplace_back(name, rec);
  }
  {
    auto op = vtkSmartPointer<vtkLaplaceBeltramiOperator>::New();
    op->SetSmoothingWidthFactor(nan);
    cases.emplace_back("SmoothingWidthFactor", op);
  }
  for (const char* name : { "Cutoff", "TaperWidth", "BandLow", "BandHigh", "Gain", "Time" })
  {
    auto filter = vtkSmartPointer<vtkLaplaceBeltramiSpectralFilter>::New();
    const std::string n = name;
    n == "Cutoff"       ? filter->SetCutoff(nan)
      : n == "TaperWidth" ? filter->SetTaperWidth(nan)
      : n == "BandLow"    ? filter->SetBandLow(nan)
      : n == "BandHigh"   ? filter->SetBandHigh(nan)
      : n == "Gain"       ? filter->SetGain(nan)
                          : filter->SetTime(nan);
    cases.emplace_back(name, filter);
  }
  for (const char* name : { "MinimumTime", "MaximumTime" })
  {
    auto filter = vtkSmartPointer<vtkLaplaceBeltramiSignatures>::New();
    std::string(name) == "MinimumTime" ? filter->SetMinimumTime(nan) : filter->SetMaximumTime(nan);
    cases.emplace_back(name, filter);
  }
  {
    auto geodesic = vtkSmartPointer<vtkLaplaceBeltramiGeodesicDistance>::New();
    geodesic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
    geodesic->SetTimeFactor(nan);
    cases.emplace_back("TimeFactor", geodesic);
  }
  for (const char* name : { "ContractionWeight", "ContractionGrowth", "AttractionWeight",
         "AreaRatio", "SampleRadiusFactor", "LoopLength" })
  {
    auto filter = vtkSmartPointer<vtkLaplaceBeltramiSkeleton>::New();
    const std::string n = name;
    n == "ContractionWeight"   ? filter->SetContractionWeight(nan)
      : n == "ContractionGrowth" ? filter->SetContractionGrowth(nan)
      : n == "AttractionWeight"  ? filter->SetAttractionWeight(nan)
      : n == "AreaRatio"         ? filter->SetAreaRatio(nan)
      : n == "SampleRadiusFactor" ? filter->SetSampleRadiusFactor(nan)
                                  : filter->SetLoopLength(nan);
    cases.emplace_back(name, filter);
  }
  for (const auto& test : cases)
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(test.second, cloud, observer);
    const std::string message = observer->GetErrorMessage();
    LB_CHECK(Contains(message, ("the setting " + test.first + " is nan").c_str()));
    LB_CHECK(OutputPoints(test.second) == 0);
  }
  return true;
}

// An exception thrown inside RequestData (here by a progress observer; in the field by Spectra,
// "TridiagEigen: eigen decomposition failed") becomes one error naming it, not an abort.
bool TestExceptionBecomesError()
{
  auto cloud = MakeSphereCloud(500);
  for (const auto& filter : AllFilters())
  {
    vtkNew<vtkCallbackCommand> thrower;
    // Only while RequestData runs (progress strictly between 0 and 1).
    thrower->SetCallback(
      [](vtkObject*, unsigned long, void*, void* progress)
      {
        const double p = *static_cast<double*>(progress);
        if (p > 0.0 && p < 1.0)
        {
          throw std::runtime_error("TridiagEigen: eigen decomposition failed");
        }
      });
    const unsigned long tag = filter->AddObserver(vtkCommand::ProgressEvent, thrower);
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, cloud, observer);
    filter->RemoveObserver(tag);
    // vtkObject::InvokeEvent holds a reference to the command while it runs it; the exception left
    // it before that reference was let go (the only leak, seen by LeakSanitizer), so it is dropped
    // here: only the vtkNew's own reference remains.
    while (thrower->GetReferenceCount() > 1)
    {
      thrower->UnRegister(nullptr);
    }
    LB_CHECK(Contains(observer->GetErrorMessage(), "TridiagEigen: eigen decomposition failed"));
    LB_CHECK(OutputPoints(filter) == 0);
  }
  return true;
}

// Settings far outside the cloud's scale: a heat kernel of width 1e9 on the unit sphere (Spectra
// threw and aborted), Radius = inf (clamped to the largest double; was blamed on the cloud), and a
// width or radius far below the spacing: one error naming the setting.
bool TestSettingsAgainstScale()
{
  auto cloud = MakeSphereCloud(1000);
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetOperatorTypeToHeatKernel();
  eigen->SetKernelWidth(1e9);
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(eigen, cloud, observer);
  LB_CHECK(Contains(observer->GetErrorMessage(), "the setting KernelWidth is 1e+09"));
  eigen->SetKernelWidth(1e-12);
  RunObserved(eigen, cloud, observer);
  LB_CHECK(Contains(observer->GetErrorMessage(), "the setting KernelWidth is 1e-12"));
  vtkNew<vtkLaplaceBeltramiAreaElements> area;
  area->SetRadius(std::numeric_limits<double>::infinity());
  RunObserved(area, cloud, observer);
  LB_CHECK(Contains(observer->GetErrorMessage(), "the setting Radius is"));
  LB_CHECK(Contains(observer->GetErrorMessage(), "larger than the whole cloud"));
  area->SetRadius(1e-9);
  RunObserved(area, cloud, observer);
  LB_CHECK(Contains(observer->GetErrorMessage(), "below a thousandth of the median point spacing"));
  LB_CHECK(area->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}

// A unit sphere scaled by s: inside 1e-50 ... 1e50 the eigenvalues are those of the unit sphere
// times 1/s^2 (to 1e-9 relative, the solver's tolerance; the scale is a power of ten, so the
// coordinates carry a rounding of 1e-16 relative), outside it one error naming the size of the
// cloud (1e100 and 1e-77 used to abort in Spectra, 1e-155 gave infinite eigenvalues, 1e-200 was
// "all on one straight line", 1e160 "1 distinct position").
bool TestExtremeScales()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> unit;
  unit->SetNumberOfEigenpairs(4);
  unit->SetInputData(MakeSphereCloud(1000));
  unit->Update();
  for (const double s : { 1e-50, 1e50 })
  {
    vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
    eigen->SetNumberOfEigenpairs(4);
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(eigen, MakeSphereCloud(1000, s), observer);
    LB_CHECK(!observer->GetError());
    for (vtkIdType k = 1; k < 4; ++k)
    {
      LB_CHECK(vtkMathUtilities::FuzzyCompare(Values(eigen->GetOutput())->GetComponent(k, 0) * s * s,
        Values(unit->GetOutput())->GetComponent(k, 0),
        1e-9 * Values(unit->GetOutput())->GetComponent(k, 0)));
    }
  }
  for (const double s : { 1e-77, 1e-155, 1e-200, 1e100, 1e160 })
  {
    for (const auto& filter : AllFilters())
    {
      vtkNew<vtkTest::ErrorObserver> observer;
      RunObserved(filter, MakeSphereCloud(1000, s), observer);
      const std::string message = observer->GetErrorMessage();
      LB_CHECK(Contains(message, "the cloud's size is"));
      LB_CHECK(message.find("straight line") == std::string::npos &&
        message.find("distinct position") == std::string::npos);
    }
  }
  // A far point whose squared distances overflow.
  auto cloud = MakeSphereCloud(1000);
  cloud->GetPoints()->SetPoint(7, 1e200, 0.0, 0.0);
  vtkNew<vtkLaplaceBeltramiAreaElements> area;
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(area, cloud, observer);
  LB_CHECK(Contains(observer->GetErrorMessage(), "point 7 lies 1e+200 from the middle"));
  return true;
}

// The input's active normals under another name (a Calculator's "Result") stay in the output,
// unchanged; the filters' own "Normals" becomes the active normals.
bool TestActiveNormalsOfAnotherName()
{
  auto cloud = MakeSphereCloud(800);
  vtkNew<vtkDoubleArray> result;
  result->SetName("Result");
  result->SetNumberOfComponents(3);
  result->SetNumberOfTuples(cloud->GetNumberOfPoints());
  for (vtkIdType i = 0; i < cloud->GetNumberOfPoints(); ++i)
  {
    result->SetTuple(i, cloud->GetPoint(i));
  }
  cloud->GetPointData()->SetNormals(result);
  for (const auto& filter : AllFilters())
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, cloud, observer);
    LB_CHECK(!observer->GetError());
    vtkPointSet* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
    LB_CHECK(PassesThrough(
      cloud, out, MovesPoints(filter), { "Normals" }));
    LB_CHECK(out->GetPointData()->GetNormals() &&
      std::string(out->GetPointData()->GetNormals()->GetName()) == "Normals");
  }
  return true;
}

// Normals and AreaElement arrays with too few or too many tuples: a warning naming the lengths,
// and the values computed instead (the same total area as without them, to round-off).
bool TestArrayLengths()
{
  auto clean = MakeSphereCloud(2000);
  vtkNew<vtkLaplaceBeltramiAreaElements> reference;
  reference->SetInputData(clean);
  reference->Update();
  const double total = Total(reference->GetOutput()->GetPointData()->GetArray("AreaElement"));
  for (const vtkIdType tuples : { vtkIdType(10), vtkIdType(2500) })
  {
    auto cloud = MakeSphereCloud(2000);
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(tuples);
    normals->Fill(1.0);
    cloud->GetPointData()->AddArray(normals);
    vtkNew<vtkDoubleArray> area;
    area->SetName("AreaElement");
    area->SetNumberOfTuples(tuples);
    area->Fill(1.0);
    cloud->GetPointData()->AddArray(area);
    vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
    eigen->SetNumberOfEigenpairs(4);
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(eigen, cloud, observer);
    LB_CHECK(!observer->GetError());
    const std::string warnings = observer->GetWarningMessage();
    LB_CHECK(Contains(warnings, (std::to_string(tuples) + " values for 2000 points").c_str()));
    vtkNew<vtkLaplaceBeltramiAreaElements> areas;
    RunObserved(areas, cloud, observer);
    LB_CHECK(Contains(
      observer->GetWarningMessage(), (std::to_string(tuples) + " tuples for 2000 points").c_str()));
    LB_CHECK(vtkMathUtilities::FuzzyCompare(
      Total(areas->GetOutput()->GetPointData()->GetArray("AreaElement")), total, 1e-12 * total));
    // Eigenvalue 1 of the unit sphere is 2 (l = 1); the computed areas give the clean result.
    LB_CHECK(std::abs(Values(eigen->GetOutput())->GetComponent(1, 0) - 2.0) < 0.05);
  }
  return true;
}

// The Operator given a cell-data array, a string array, a misspelt name or an array of the wrong
// length: one error naming the cause, no output.
bool TestOperatorSelection()
{
  auto cloud = MakeSphereCloud(500);
  vtkNew<vtkPolyData> withCells;
  withCells->DeepCopy(cloud);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < 500; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  withCells->SetVerts(verts);
  vtkNew<vtkDoubleArray> cellValues;
  cellValues->SetName("CellValues");
  cellValues->SetNumberOfTuples(500);
  cellValues->Fill(3.0);
  withCells->GetCellData()->AddArray(cellValues);
  vtkNew<vtkStringArray> labels;
  labels->SetName("Labels");
  labels->SetNumberOfValues(500);
  withCells->GetPointData()->AddArray(labels);
  vtkNew<vtkDoubleArray> shortArray;
  shortArray->SetName("Short");
  shortArray->SetNumberOfTuples(20);
  shortArray->Fill(0.0);
  withCells->GetPointData()->AddArray(shortArray);
  const std::pair<std::pair<int, const char*>, const char*> cases[] = {
    { { vtkDataObject::FIELD_ASSOCIATION_CELLS, "CellValues" }, "is cell data" },
    { { vtkDataObject::FIELD_ASSOCIATION_POINTS, "CellValues" }, "is cell data" },
    { { vtkDataObject::FIELD_ASSOCIATION_POINTS, "Labels" }, "is a vtkStringArray, not numbers" },
    { { vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tga" },
      "no point array named 'Tga' (its point arrays: 'Tag', 'Labels', 'Short')" },
    { { vtkDataObject::FIELD_ASSOCIATION_POINTS, "Short" }, "has 20 values for 500 points" },
  };
  for (const auto& test : cases)
  {
    vtkNew<vtkLaplaceBeltramiOperator> op;
    op->SetInputArrayToProcess(0, 0, 0, test.first.first, test.first.second);
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(op, withCells, observer);
    LB_CHECK(Contains(observer->GetErrorMessage(), test.second));
    LB_CHECK(op->GetOutput()->GetNumberOfPoints() == 0);
    vtkNew<vtkLaplaceBeltramiReconstruction> rec;
    rec->SetInputArrayToProcess(0, 0, 0, test.first.first, test.first.second);
    RunObserved(rec, withCells, observer);
    LB_CHECK(Contains(observer->GetErrorMessage(), test.second));
  }
  return true;
}

// A float32 unit sphere and one point at (1e9, 1e9, 1e9): the stray point is an isolated outlier
// (a warning), neither the centring nor the line test sees it, and the eigenvalues are those of
// the sphere without it (to 1e-6 relative: the float32 sphere's rounding, 6e-8, costs less).
bool TestStrayFarPoint()
{
  auto sphere = MakeRandomSphereCloud(2000, 5);
  vtkNew<vtkPoints> floats;
  floats->SetDataTypeToFloat();
  floats->DeepCopy(sphere->GetPoints());
  sphere->SetPoints(floats);
  auto stray = AppendCopies(sphere, sphere, 0, 1, { 1e9, 1e9, 1e9 });
  vtkNew<vtkPoints> strayFloats;
  strayFloats->SetDataTypeToFloat();
  strayFloats->DeepCopy(stray->GetPoints());
  stray->SetPoints(strayFloats);
  vtkNew<vtkLaplaceBeltramiEigenvectors> with, without;
  with->SetNumberOfEigenpairs(6);
  without->SetNumberOfEigenpairs(6);
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(with, stray, observer);
  LB_CHECK(!observer->GetError());
  LB_CHECK(Contains(observer->GetWarningMessage(), "1 of the 2001 points are isolated outliers"));
  RunObserved(without, sphere, observer);
  for (vtkIdType k = 1; k < 6; ++k)
  {
    LB_CHECK(vtkMathUtilities::FuzzyCompare(Values(with->GetOutput())->GetComponent(k, 0),
      Values(without->GetOutput())->GetComponent(k, 0), 1e-6));
  }
  return true;
}

// Curves, volumes and a line with 1e-8 noise: a warning naming the share of the points that do
// not look like a surface; a sphere gets none.
bool TestNonSurfaces()
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<double, 3>> circle, helix, lattice, ball, line;
  for (int i = 0; i < 1000; ++i)
  {
    const double a = 2.0 * M_PI * i / 1000.0;
    circle.push_back({ std::cos(a), std::sin(a), 0.0 });
    helix.push_back({ std::cos(4.0 * a), std::sin(4.0 * a), 0.5 * a });
    line.push_back({ i / 1000.0, 1e-8 * u(rng), 1e-8 * u(rng) });
  }
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 12; ++k)
        lattice.push_back({ i / 11.0, j / 11.0, k / 11.0 });
  while (ball.size() < 2000)
  {
    const std::array<double, 3> p = { u(rng), u(rng), u(rng) };
    if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < 1.0)
      ball.push_back(p);
  }
  const std::pair<const std::vector<std::array<double, 3>>*, const char*> cases[] = {
    { &circle, "100 % of the 1000 distinct points do not look like parts of a surface: 1000 "
               "look like a curve" },
    { &helix, "100 % of the 1000 distinct points do not look like parts of a surface: 1000 look "
              "like a curve" },
    { &line, "100 % of the 1000 distinct points do not look like parts of a surface: 1000 look "
             "like a curve" },
    { &lattice, "look like a volume" },
    { &ball, "look like a volume" },
  };
  for (const auto& test : cases)
  {
    vtkNew<vtkLaplaceBeltramiAreaElements> area;
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(area, MakeCloud(*test.first), observer);
    const std::string text = observer->GetWarningMessage() + observer->GetErrorMessage();
    LB_CHECK(Contains(text, test.second));
  }
  // The volumes: most points (at least 80 %; the lattice's and ball's faces are surface-like).
  vtkNew<vtkLaplaceBeltramiAreaElements> area;
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(area, MakeRandomSphereCloud(2000, 1), observer);
  LB_CHECK(observer->GetWarningMessage().find("do not look like") == std::string::npos);
  return true;
}

// Image data and rectilinear grids are taken as their points: a 30 x 30 image of spacing 1/29 is
// the unit square, whose area elements sum to 1 (the boundary cells reach the hull: exact to
// round-off, 1e-9). A table is refused with a message saying what is accepted; an image block in
// a multiblock gets its area elements too.
bool TestNonPointSetInputs()
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(30, 30, 1);
  image->SetSpacing(1.0 / 29.0, 1.0 / 29.0, 1.0);
  vtkNew<vtkDoubleArray> values;
  values->SetName("Values");
  values->SetNumberOfTuples(900);
  values->Fill(2.0);
  image->GetPointData()->AddArray(values);
  vtkNew<vtkRectilinearGrid> grid;
  grid->SetDimensions(30, 30, 1);
  vtkNew<vtkDoubleArray> xs, ys, zs;
  for (int i = 0; i < 30; ++i)
  {
    xs->InsertNextValue(i / 29.0);
    ys->InsertNextValue(i / 29.0);
  }
  zs->InsertNextValue(0.0);
  grid->SetXCoordinates(xs);
  grid->SetYCoordinates(ys);
  grid->SetZCoordinates(zs);
  grid->GetPointData()->AddArray(values);
  vtkDataSet* inputs[] = { image, grid };
  for (vtkDataSet* input : inputs)
  {
    vtkNew<vtkLaplaceBeltramiAreaElements> area;
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(area, input, observer);
    LB_CHECK(!observer->GetError());
    auto* out = vtkPolyData::SafeDownCast(area->GetOutputDataObject(0));
    LB_CHECK(out && out->GetNumberOfPoints() == 900 && out->GetPointData()->GetArray("Values"));
    LB_CHECK(std::abs(Total(out->GetPointData()->GetArray("AreaElement")) - 1.0) < 1e-9);
  }
  vtkNew<vtkTable> table;
  table->AddColumn(values);
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(eigen, table, observer);
  LB_CHECK(Contains(observer->GetErrorMessage(), "Cannot take a vtkTable as input"));
  vtkNew<vtkMultiBlockDataSet> blocks;
  blocks->SetNumberOfBlocks(2);
  blocks->SetBlock(0, image);
  blocks->SetBlock(1, MakeSphereCloud(500));
  vtkNew<vtkLaplaceBeltramiAreaElements> area;
  RunObserved(area, blocks, observer);
  LB_CHECK(!observer->GetError());
  auto* out = vtkMultiBlockDataSet::SafeDownCast(area->GetOutputDataObject(0));
  LB_CHECK(out && out->GetNumberOfBlocks() == 2);
  auto* first = vtkPointSet::SafeDownCast(out->GetBlock(0));
  LB_CHECK(first && first->GetNumberOfPoints() == 900);
  LB_CHECK(std::abs(Total(first->GetPointData()->GetArray("AreaElement")) - 1.0) < 1e-9);
  return true;
}

// Eigenvectors run twice (20 pairs, then 8): the second output has Eigenvector_000...007 only,
// so a Reconstruction downstream cannot mix in stale ones.
bool TestArrayFamilyReplaced()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> first, second;
  first->SetNumberOfEigenpairs(20);
  first->SetInputData(MakeSphereCloud(1000));
  second->SetNumberOfEigenpairs(8);
  second->SetInputConnection(first->GetOutputPort());
  second->Update();
  vtkPointData* pd = second->GetOutput()->GetPointData();
  LB_CHECK(pd->GetArray("Eigenvector_007") && !pd->GetArray("Eigenvector_008") &&
    !pd->GetArray("Eigenvector_019"));
  LB_CHECK(Values(second->GetOutput())->GetNumberOfTuples() == 8);
  return true;
}

// Area elements made with AVD (recorded in the field data) and an operator set to PBMH: a warning
// naming both, and the PBMH areas are computed, so the eigenvalues equal those of PBMH on the raw
// cloud (to the solver's 1e-9).
bool TestRecordedSettings()
{
  auto cloud = MakeRandomSphereCloud(1500, 2);
  vtkNew<vtkLaplaceBeltramiAreaElements> avd;
  avd->SetAreaMethodToAVD();
  avd->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiEigenvectors> pbmh, direct;
  pbmh->SetAreaMethodToPBMH();
  pbmh->SetNumberOfEigenpairs(5);
  pbmh->SetInputConnection(avd->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> observer;
  pbmh->AddObserver(vtkCommand::WarningEvent, observer);
  pbmh->Update();
  LB_CHECK(Contains(observer->GetWarningMessage(),
    "made with AreaMethod AVD (the input's field data) and this filter's AreaMethod is PBMH"));
  direct->SetAreaMethodToPBMH();
  direct->SetNumberOfEigenpairs(5);
  direct->SetInputData(cloud);
  direct->Update();
  for (vtkIdType k = 1; k < 5; ++k)
  {
    LB_CHECK(vtkMathUtilities::FuzzyCompare(Values(pbmh->GetOutput())->GetComponent(k, 0),
      Values(direct->GetOutput())->GetComponent(k, 0), 1e-9));
  }
  return true;
}

// 10 % uniformly random background points in the bounding box of a unit sphere: most are
// detached (a warning counts them). Those within about two k-th neighbour distances of the
// surface partly stay and add area: measured +6.1 % of 4 pi at the defaults (it was +41 % in the
// report of issue 14, +19 % with the Adaptive placement before the merge looked for the near
// background again, and +10.2 % before those rounds fitted trimmed planes). The bound, 10 %, is
// a guard against a return to the untrimmed rounds, not a derived accuracy: the remaining excess
// is a known limit (lboDimension.h).
bool TestSparseBackground()
{
  auto sphere = MakeRandomSphereCloud(4000, 9);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::array<double, 3>> points;
  for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
  {
    double p[3];
    sphere->GetPoint(i, p);
    points.push_back({ p[0], p[1], p[2] });
  }
  for (int i = 0; i < 400; ++i)
  {
    points.push_back({ u(rng), u(rng), u(rng) });
  }
  vtkNew<vtkLaplaceBeltramiAreaElements> area;
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(area, MakeCloud(points), observer);
  LB_CHECK(!observer->GetError());
  LB_CHECK(Contains(observer->GetWarningMessage(), "lie off the surface their neighbours sample"));
  const double total = Total(area->GetOutput()->GetPointData()->GetArray("AreaElement"));
  std::cout << "sparse background: total area " << total << " (4 pi = " << 4.0 * M_PI << ")\n";
  LB_CHECK(std::abs(total - 4.0 * M_PI) < 0.10 * 4.0 * M_PI);
  return true;
}

// A random strip about two points wide (its area comes out 38 % too large): a warning that its
// points look like a strip; a square patch of the same density gets none.
bool TestNarrowStrip()
{
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 3>> points;
  // 1000 points on 10 x 0.04: spacing sqrt(0.4 / 1000) = 0.02, so the strip is 2 spacings wide.
  for (int i = 0; i < 1000; ++i)
  {
    points.push_back({ 10.0 * u(rng), 0.04 * u(rng), 0.0 });
  }
  vtkNew<vtkLaplaceBeltramiAreaElements> area;
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(area, MakeCloud(points), observer);
  LB_CHECK(Contains(observer->GetWarningMessage(), "look like a strip only a few points wide"));
  // A square patch of the same density gets no such warning.
  points.clear();
  for (int i = 0; i < 1000; ++i)
  {
    points.push_back({ u(rng), u(rng), 0.0 });
  }
  RunObserved(area, MakeCloud(points), observer);
  LB_CHECK(observer->GetWarningMessage().find("do not look like") == std::string::npos);
  return true;
}

// Random settings for every property of every filter, each drawn from NaN, +-inf, 0, -1, +-1e300,
// 1e-300, its default and a value in its range (25 draws per filter, seeded): the filter either
// fails with one error and an empty output, or succeeds with finite arrays and eigenvalues. No
// draw may hang (ctest's timeout) or abort.
bool TestRandomSettings()
{
  auto cloud = MakeRandomSphereCloud(300, 8);
  std::mt19937_64 rng(14);
  const double specials[] = { std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0.0, -1.0,
    1e300, -1e300, 1e-300 };
  // A special (80 %) or the value in range.
  const auto draw = [&](double inRange)
  {
    const std::size_t k = std::uniform_int_distribution<std::size_t>(0, 9)(rng);
    return k < 8 ? specials[k] : inRange;
  };
  const auto drawInt = [&](int inRange)
  {
    const double v = draw(inRange);
    return std::isfinite(v) ? static_cast<int>(std::max(-1e9, std::min(1e9, v))) : inRange;
  };
  const auto cells = [&](vtkLaplaceBeltramiAlgorithm* f)
  {
    f->SetNumberOfNeighbors(drawInt(12));
    f->SetAreaMethod(drawInt(1));
    f->SetRadius(draw(0.3));
    f->SetRadiusFactor(draw(2.0));
  };
  const auto kernel = [&](vtkLaplaceBeltramiOperatorAlgorithm* f)
  {
    cells(f);
    f->SetOperatorType(drawInt(0));
    f->SetKernelWidth(draw(0.02));
    f->SetKernelWidthFactor(draw(1.5));
    f->SetKernelSupport(draw(6.0));
    f->SetAdaptiveKernelWidth(drawInt(1));
    f->SetNormalizeKernel(drawInt(0));
    f->SetCreaseAwareDistance(drawInt(1));
  };
  int failures = 0, successes = 0;
  for (int trial = 0; trial < 25; ++trial)
  {
    vtkNew<vtkLaplaceBeltramiNormals> normals;
    normals->SetNumberOfNeighbors(drawInt(15));
    normals->SetRobustIterations(drawInt(3));
    normals->SetRobustScale(draw(1.0));
    normals->SetOrientation(drawInt(1));
    vtkNew<vtkLaplaceBeltramiAreaElements> area;
    cells(area);
    vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
    kernel(eigen);
    eigen->SetNumberOfEigenpairs(drawInt(6));
    vtkNew<vtkLaplaceBeltramiOperator> op;
    kernel(op);
    op->SetSmoothing(drawInt(1));
    op->SetSmoothingWidthFactor(draw(1.0));
    op->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
    vtkNew<vtkLaplaceBeltramiReconstruction> rec;
    kernel(rec);
    rec->SetNumberOfBases(drawInt(5));
    vtkLaplaceBeltramiFilter* filters[] = { normals, area, eigen, op, rec };
    for (vtkLaplaceBeltramiFilter* filter : filters)
    {
      vtkNew<vtkTest::ErrorObserver> observer;
      RunObserved(filter, cloud, observer);
      auto* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
      if (observer->GetError())
      {
        ++failures;
        LB_CHECK(out->GetNumberOfPoints() == 0);
        continue;
      }
      ++successes;
      LB_CHECK(out->GetNumberOfPoints() == cloud->GetNumberOfPoints());
      for (int a = 0; a < out->GetPointData()->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* array = out->GetPointData()->GetArray(a);
        if (array && !AllFinite(array))
        {
          std::cerr << filter->GetClassName() << ": non-finite '" << array->GetName() << "'\n";
          filter->Print(std::cerr);
          return false;
        }
      }
      LB_CHECK(!Values(out) || AllFinite(Values(out)));
    }
  }
  std::cout << "random settings: " << successes << " runs succeeded, " << failures
            << " refused with an error\n";
  // Both outcomes occur (80 % of the draws are specials; most of them are clamped into range).
  LB_CHECK(successes > 0 && failures > 0);
  return true;
}

long PeakMemoryKB()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// LAPLACEBELTRAMI_MEMORY_LIMIT at 50 MB and 400 000 points: every filter refuses, naming the
// limit, before the neighbour structures are built (the peak memory of the process grows by less
// than 20 MB; building them takes about 200 MB).
bool TestMemoryLimitEveryFilter()
{
  auto cloud = MakeSphereCloud(400000);
  setenv("LAPLACEBELTRAMI_MEMORY_LIMIT", "5e7", 1);
  bool ok = true;
  for (const auto& filter : AllFilters())
  {
    const long before = PeakMemoryKB();
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, cloud, observer);
    const long grown = PeakMemoryKB() - before;
    if (!Contains(observer->GetErrorMessage(), "the limit of 50 MB set by LAPLACEBELTRAMI_MEMORY_LIMIT") ||
      grown > 20000)
    {
      std::cerr << filter->GetClassName() << ": peak memory grew by " << grown << " kB\n";
      ok = false;
    }
  }
  unsetenv("LAPLACEBELTRAMI_MEMORY_LIMIT");
  return ok;
}
}

int TestLaplaceBeltramiHostileInput(int, char*[])
{
  bool ok = true;
  for (const auto& test : { TestNaNSettings, TestExceptionBecomesError, TestSettingsAgainstScale,
         TestExtremeScales, TestActiveNormalsOfAnotherName, TestArrayLengths, TestOperatorSelection,
         TestStrayFarPoint, TestNonSurfaces, TestNonPointSetInputs, TestArrayFamilyReplaced,
         TestRecordedSettings, TestSparseBackground, TestNarrowStrip, TestRandomSettings,
         TestMemoryLimitEveryFilter })
  {
    if (!test())
    {
      ok = false;
    }
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
