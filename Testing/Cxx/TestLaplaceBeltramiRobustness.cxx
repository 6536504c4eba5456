// SPDX-License-Identifier: BSD-3-Clause
// The filters on real-scan oddities: duplicates, outliers, several components, non-manifold
// clouds, holes, tiny and huge scales and offsets, float points, meshes and other point sets, and
// requests too large for the machine.
#include "TestLaplaceBeltramiInputs.h"

#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkMathUtilities.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStructuredGrid.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace
{
vtkSmartPointer<vtkPointSet> Run(vtkLaplaceBeltramiFilter* filter, vtkPointSet* input)
{
  filter->SetInputData(input);
  filter->Update();
  return filter->GetOutput();
}

vtkDataArray* Values(vtkPointSet* out)
{
  return out->GetFieldData()->GetArray("Eigenvalues");
}

// The first `count` eigenvalues of `with` are those of `without`, to the eigensolver's 1e-9.
bool SameEigenvalues(vtkPointSet* with, vtkPointSet* without, vtkIdType count)
{
  for (vtkIdType k = 0; k < count; ++k)
  {
    LB_CHECK(vtkMathUtilities::FuzzyCompare(Values(with)->GetComponent(k, 0),
      Values(without)->GetComponent(k, 0), 1e-9 * (1.0 + Values(without)->GetComponent(k, 0))));
  }
  return true;
}

// The grid (i h, j h) of the unit square, n x n, minus the points within `hole` of its centre.
vtkSmartPointer<vtkPolyData> SquareGrid(int n, double hole = 0.0)
{
  std::vector<std::array<double, 3>> points;
  const double h = 1.0 / (n - 1);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const double x = i * h, y = j * h;
      if (std::hypot(x - 0.5, y - 0.5) >= hole)
      {
        points.push_back({ x, y, 0.0 });
      }
    }
  }
  return MakeCloud(points);
}

// Exact copies of 300 points and near-duplicates (1e-9, 1e-8 h) of 100 more: a warning, every
// input point in the output, each group sharing its cell equally and its values, and the results
// of the clean cloud. The distinct points are the clean cloud up to a translation by the change
// of its bounding box centre (1e-9), so areas agree to round-off (1e-12) and eigenvalues to the
// solver's tolerance (1e-10 relative; 1e-9 is required).
bool TestDuplicates()
{
  auto clean = MakeSphereCloud(2000);
  auto copies =
    AppendCopies(AppendCopies(clean, clean, 0, 300), clean, 500, 100, { 1e-9, 0.0, 0.0 });
  vtkNew<vtkLaplaceBeltramiEigenvectors> a, b;
  a->SetNumberOfEigenpairs(10);
  b->SetNumberOfEigenpairs(10);
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(b, copies, observer);
  LB_CHECK(!observer->GetError());
  LB_CHECK(
    observer->GetWarningMessage().find("400 of the 2400 points coincide") != std::string::npos);
  vtkPointSet* with = b->GetOutput();
  vtkPointSet* without = Run(a, clean);
  LB_CHECK(PassesThrough(copies, with));
  LB_CHECK(SameEigenvalues(with, without, 10));
  vtkDataArray* area = with->GetPointData()->GetArray("AreaElement");
  vtkDataArray* with3 = with->GetPointData()->GetArray("Eigenvector_003");
  vtkDataArray* cleanArea = without->GetPointData()->GetArray("AreaElement");
  LB_CHECK(vtkMathUtilities::FuzzyCompare(Total(area), Total(cleanArea), 1e-12 * Total(cleanArea)));
  for (vtkIdType i = 2000; i < 2400; ++i)
  {
    const vtkIdType original = i < 2300 ? i - 2000 : i - 2300 + 500;
    // Copied, not computed: the same number.
    LB_CHECK(with3->GetComponent(i, 0) == with3->GetComponent(original, 0));
    LB_CHECK(area->GetComponent(i, 0) == area->GetComponent(original, 0));
    LB_CHECK(vtkMathUtilities::FuzzyCompare(2.0 * area->GetComponent(i, 0),
      cleanArea->GetComponent(original, 0), 1e-12 * cleanArea->GetComponent(original, 0)));
  }
  // A-orthonormal over the input points: the shares of each group sum to its cell.
  double norm = 0.0, cross = 0.0;
  vtkDataArray* with4 = with->GetPointData()->GetArray("Eigenvector_004");
  for (vtkIdType i = 0; i < with->GetNumberOfPoints(); ++i)
  {
    norm += area->GetComponent(i, 0) * with3->GetComponent(i, 0) * with3->GetComponent(i, 0);
    cross += area->GetComponent(i, 0) * with3->GetComponent(i, 0) * with4->GetComponent(i, 0);
  }
  LB_CHECK(std::abs(norm - 1.0) < 1e-8 && std::abs(cross) < 1e-8);
  return true;
}

// Five outliers two radii off the unit sphere (50 spacings): a warning, area 0 and the nearest
// point's values for them, and the spectrum (to the solver's tolerance) and total area (to
// round-off) of the clean sphere.
bool TestOutliers()
{
  auto clean = MakeSphereCloud(2000);
  auto outliers = MakeRandomSphereCloud(5, 4, 3.0);
  auto cloud = AppendCopies(clean, outliers, 0, 5);
  vtkNew<vtkLaplaceBeltramiEigenvectors> a, b;
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(b, cloud, observer);
  LB_CHECK(observer->GetWarningMessage().find("5 of the 2005 points are isolated outliers") !=
    std::string::npos);
  vtkPointSet* with = b->GetOutput();
  vtkPointSet* without = Run(a, clean);
  LB_CHECK(PassesThrough(cloud, with));
  LB_CHECK(SameEigenvalues(with, without, 20));
  vtkDataArray* area = with->GetPointData()->GetArray("AreaElement");
  vtkDataArray* h5 = with->GetPointData()->GetArray("Eigenvector_005");
  LB_CHECK(vtkMathUtilities::FuzzyCompare(
    Total(area), Total(without->GetPointData()->GetArray("AreaElement")), 1e-12 * 4.0 * M_PI));
  for (vtkIdType i = 2000; i < 2005; ++i)
  {
    LB_CHECK(area->GetComponent(i, 0) == 0.0);
    double p[3];
    cloud->GetPoint(i, p);
    vtkIdType nearest = 0;
    double best = VTK_DOUBLE_MAX;
    for (vtkIdType j = 0; j < 2000; ++j)
    {
      double q[3];
      clean->GetPoint(j, q);
      const double d2 = vtkMath::Distance2BetweenPoints(p, q);
      nearest = d2 < best ? j : nearest;
      best = std::min(best, d2);
    }
    LB_CHECK(h5->GetComponent(i, 0) == h5->GetComponent(nearest, 0));
  }
  return true;
}

// A filament (a line of 99 points) sticking out of a random sphere: points whose neighbours lie
// on a line through them get no cell; they are detached with a warning, get area 0 and their
// nearest point's values, and every filter still gives finite results (for the eigenvectors:
// positive masses, one zero eigenvalue, as the stub that remains is attached to the sphere).
bool TestFilament()
{
  auto sphere = MakeRandomSphereCloud(2000, 8);
  std::vector<std::array<double, 3>> line;
  for (int i = 1; i < 100; ++i)
  {
    line.push_back({ 0.0, 0.0, 1.0 + 0.02 * i });
  }
  auto cloud = AppendCopies(sphere, MakeCloud(line), 0, 99);
  for (const auto& filter : AllFilters())
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
    RunObserved(filter, cloud, observer);
    LB_CHECK(!observer->GetError());
    vtkPointSet* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
    LB_CHECK(out->GetNumberOfPoints() == 2099);
    for (int a = 0; a < out->GetPointData()->GetNumberOfArrays(); ++a)
    {
      LB_CHECK(
        out->GetPointData()->GetArray(a) == nullptr || AllFinite(out->GetPointData()->GetArray(a)));
    }
    if (vtkDataArray* area = out->GetPointData()->GetArray("AreaElement"))
    {
      LB_CHECK(observer->GetWarningMessage().find("no two-dimensional neighbourhood") !=
        std::string::npos);
      LB_CHECK(area->GetRange()[0] == 0.0 && area->GetComponent(2098, 0) == 0.0);
    }
    if (vtkDataArray* values = Values(out))
    {
      LB_CHECK(std::abs(values->GetComponent(0, 0)) < 1e-9 && values->GetComponent(1, 0) > 0.1);
    }
  }
  return true;
}

// Two unit spheres 1 apart (12 spacings, beyond the reach of cells and kernel): two zero
// eigenvalues, whose eigenvectors are constant on each sphere, then l = 1 of both, six times:
// within 1 % of 2 for the finite-volume operator (0.2 % measured at 2000 points) and 2.5 % for
// the heat kernel (its smoothing bias lambda t / 3 is 0.4 % at t = h^2, plus quadrature noise).
bool TestComponents()
{
  auto a = MakeSphereCloud(2000);
  auto b = MakeSphereCloud(2000);
  for (vtkIdType i = 0; i < 2000; ++i)
  {
    double p[3];
    b->GetPoint(i, p);
    b->GetPoints()->SetPoint(i, p[0] + 3.0, p[1], p[2]);
  }
  auto both = AppendCopies(a, b, 0, 2000);
  for (const int type :
    { vtkLaplaceBeltramiEigenvectors::FiniteVolume, vtkLaplaceBeltramiEigenvectors::HeatKernel })
  {
    vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
    filter->SetOperatorType(type);
    filter->SetNumberOfEigenpairs(8);
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(filter, both, observer);
    LB_CHECK(!observer->GetError() && !observer->GetWarning());
    vtkPointSet* out = filter->GetOutput();
    vtkDataArray* values = Values(out);
    LB_CHECK(values && values->GetNumberOfTuples() == 8);
    // Zero to the solver's accuracy, about 1e-10 |sigma| (lboEigensolver.h).
    LB_CHECK(
      std::abs(values->GetComponent(0, 0)) < 1e-9 && std::abs(values->GetComponent(1, 0)) < 1e-9);
    for (vtkIdType k = 2; k < 8; ++k)
    {
      LB_CHECK(
        vtkMathUtilities::FuzzyCompare(values->GetComponent(k, 0), 2.0, type == 1 ? 0.02 : 0.05));
    }
    for (const char* name : { "Eigenvector_000", "Eigenvector_001" })
    {
      vtkDataArray* h = out->GetPointData()->GetArray(name);
      for (const vtkIdType first : { 0, 2000 })
      {
        double low = VTK_DOUBLE_MAX, high = -VTK_DOUBLE_MAX;
        for (vtkIdType i = first; i < first + 2000; ++i)
        {
          low = std::min(low, h->GetComponent(i, 0));
          high = std::max(high, h->GetComponent(i, 0));
        }
        // Constant to the accuracy of a null vector, sqrt(1e-10) relative.
        LB_CHECK(high - low < 1e-5 * std::max(std::abs(high), std::abs(low)) + 1e-5);
      }
    }
  }
  return true;
}

// Two square grids (41 x 41 on [-0.5, 0.5]^2) crossing at right angles along x, sharing that
// line's points (merged as duplicates). Far from the crossing (9 h: beyond a cell's reach,
// 2 delta = 5.2 h on this grid, plus a neighbour's r_k = 2.2 h) every interior cell is the exact
// grid cell h^2; near it the normals mix both
// planes, which affects at most the band within r_k = 2.6 h of the line, 13 % of each plane: the
// total is within 13 % of 2. The operator is connected (one zero eigenvalue) and finite.
bool TestNonManifold()
{
  std::vector<std::array<double, 3>> points;
  const double h = 1.0 / 40.0;
  for (int i = 0; i <= 40; ++i)
  {
    for (int j = 0; j <= 40; ++j)
    {
      points.push_back({ i * h - 0.5, j * h - 0.5, 0.0 });
      points.push_back({ i * h - 0.5, 0.0, j * h - 0.5 });
    }
  }
  auto cloud = MakeCloud(points);
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  filter->SetNumberOfEigenpairs(6);
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(filter, cloud, observer);
  LB_CHECK(!observer->GetError());
  LB_CHECK(
    observer->GetWarningMessage().find("41 of the 3362 points coincide") != std::string::npos);
  vtkPointSet* out = filter->GetOutput();
  vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
  LB_CHECK(AllFinite(area) && area->GetRange()[0] > 0.0);
  LB_CHECK(std::abs(Total(area) - 2.0) < 0.13 * 2.0);
  vtkDataArray* boundary = out->GetPointData()->GetArray("BoundaryPoints");
  for (vtkIdType k = 0; k < cloud->GetNumberOfPoints(); ++k)
  {
    const int i = static_cast<int>(k / 2 / 41), j = static_cast<int>((k / 2) % 41);
    const double off = std::abs(j * h - 0.5); // distance from the crossing line
    if (off > 9.0 * h && i > 0 && i < 40 && j > 0 && j < 40)
    {
      LB_CHECK(vtkMathUtilities::FuzzyCompare(area->GetComponent(k, 0), h * h, 1e-12 * h * h));
      LB_CHECK(boundary->GetComponent(k, 0) == 0.0);
    }
    // Edge points are boundary points, except near the crossing, where their k nearest neighbours
    // (a half disk of radius sqrt(2) r_k = 3.2 h) reach the other plane and can tilt the normal
    // along the edge.
    if ((i == 0 || i == 40 || j == 0 || j == 40) && off > 4.0 * h)
    {
      LB_CHECK(boundary->GetComponent(k, 0) == 1.0);
    }
  }
  vtkDataArray* values = Values(out);
  LB_CHECK(std::abs(values->GetComponent(0, 0)) < 1e-9 && values->GetComponent(1, 0) > 1.0);
  for (vtkIdType k = 1; k < 6; ++k)
  {
    LB_CHECK(values->GetComponent(k - 1, 0) <= values->GetComponent(k, 0));
  }
  for (vtkIdType k = 0; k < 6; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", static_cast<int>(k));
    LB_CHECK(AllFinite(out->GetPointData()->GetArray(name)));
  }
  return true;
}

// A surface with boundary (the unit square, 61 x 61): exact areas (total 1) and the edge points
// flagged. With a hole of radius R = 15 h: the cells are finite and positive, and those of the
// hole's rim reach into the hole (the rim is concave, so its points are not on the hull of their
// neighbours and their cells are bounded by the delta-disk, lboCells.h): the total lies between
// the area outside R + h (what the rim points' own Voronoi regions leave out at most) and the
// area outside R - delta, delta = 3 h_p <= 4.25 h (a rim point's k nearest neighbours fill at
// least half a disk, so h_p <= sqrt(2) h). The operator stays connected with one zero.
bool TestBoundaryAndHoles()
{
  const double h = 1.0 / 60.0;
  vtkNew<vtkLaplaceBeltramiAreaElements> square;
  vtkPointSet* out = Run(square, SquareGrid(61));
  LB_CHECK(vtkMathUtilities::FuzzyCompare(
    Total(out->GetPointData()->GetArray("AreaElement")), 1.0, 1e-12));
  LB_CHECK(Total(out->GetPointData()->GetArray("BoundaryPoints")) == 4 * 60);

  const double radius = 15.0 * h;
  vtkNew<vtkLaplaceBeltramiEigenvectors> holed;
  holed->SetNumberOfEigenpairs(6);
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(holed, SquareGrid(61, radius), observer);
  LB_CHECK(!observer->GetError() && !observer->GetWarning());
  out = holed->GetOutput();
  vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
  LB_CHECK(AllFinite(area) && area->GetRange()[0] > 0.0);
  const double total = Total(area);
  LB_CHECK(total > 1.0 - M_PI * (radius + h) * (radius + h));
  LB_CHECK(total < 1.0 - M_PI * (radius - 4.25 * h) * (radius - 4.25 * h));
  vtkDataArray* values = Values(out);
  LB_CHECK(std::abs(values->GetComponent(0, 0)) < 1e-9 && values->GetComponent(1, 0) > 1.0);
  return true;
}

// Scale and offset: for s = 1e-6 and 1e6 areas scale by s^2 and eigenvalues by 1/s^2 (to the
// solver's 1e-10 and a rounding of the cells, as in Core.ScaleAndOffset.ScaleLaw); a cloud
// translated by 1e6 s gives the results of the same points translated back exactly (the filters
// centre the cloud on its bounding box first, so both see the same coordinates up to a rounding
// of that centre: areas to 1e-12, eigenvalues to the solver's tolerance).
bool TestScaleAndOffset()
{
  auto unit = MakeRandomSphereCloud(3000, 21);
  vtkNew<vtkLaplaceBeltramiEigenvectors> reference;
  reference->SetNumberOfEigenpairs(8);
  vtkSmartPointer<vtkPointSet> base = Run(reference, unit);
  vtkDataArray* baseArea = base->GetPointData()->GetArray("AreaElement");
  for (const double s : { 1e-6, 1e6 })
  {
    auto scaled = MakeRandomSphereCloud(3000, 21, s);
    auto moved = MakeRandomSphereCloud(3000, 21, s, { 1e6 * s, -1e6 * s, 1e6 * s });
    auto back = MakeRandomSphereCloud(3000, 21);
    for (vtkIdType i = 0; i < 3000; ++i)
    {
      double p[3];
      moved->GetPoint(i, p);
      back->GetPoints()->SetPoint(i, p[0] - 1e6 * s, p[1] + 1e6 * s, p[2] - 1e6 * s);
    }
    vtkNew<vtkLaplaceBeltramiEigenvectors> a, b, c;
    for (auto* f : { a.Get(), b.Get(), c.Get() })
    {
      f->SetNumberOfEigenpairs(8);
    }
    vtkPointSet* outScaled = Run(a, scaled);
    vtkPointSet* outMoved = Run(b, moved);
    vtkPointSet* outBack = Run(c, back);
    vtkDataArray* areaScaled = outScaled->GetPointData()->GetArray("AreaElement");
    vtkDataArray* areaMoved = outMoved->GetPointData()->GetArray("AreaElement");
    vtkDataArray* areaBack = outBack->GetPointData()->GetArray("AreaElement");
    for (vtkIdType i = 0; i < 3000; ++i)
    {
      LB_CHECK(vtkMathUtilities::FuzzyCompare(areaScaled->GetComponent(i, 0) / (s * s),
        baseArea->GetComponent(i, 0), 1e-12 * baseArea->GetComponent(i, 0)));
      LB_CHECK(vtkMathUtilities::FuzzyCompare(areaMoved->GetComponent(i, 0),
        areaBack->GetComponent(i, 0), 1e-12 * areaBack->GetComponent(i, 0)));
    }
    for (vtkIdType k = 1; k < 8; ++k)
    {
      const double v = Values(base)->GetComponent(k, 0);
      LB_CHECK(
        vtkMathUtilities::FuzzyCompare(Values(outScaled)->GetComponent(k, 0) * s * s, v, 1e-9 * v));
      const double w = Values(outBack)->GetComponent(k, 0);
      LB_CHECK(vtkMathUtilities::FuzzyCompare(Values(outMoved)->GetComponent(k, 0), w, 1e-9 * w));
    }
  }
  return true;
}

// float32 points are read as the doubles they are: the results equal those of the same values
// stored as float64 (both runs do the same arithmetic on the same numbers).
bool TestFloatPoints()
{
  auto doubles = MakeRandomSphereCloud(2000, 5, 1.0, { 10.0, 20.0, 30.0 });
  auto floats = MakeRandomSphereCloud(2000, 5);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(2000);
  for (vtkIdType i = 0; i < 2000; ++i)
  {
    double p[3];
    doubles->GetPoint(i, p);
    points->SetPoint(i, p);
    points->GetPoint(i, p); // rounded to float
    doubles->GetPoints()->SetPoint(i, p);
  }
  floats->SetPoints(points);
  LB_CHECK(vtkFloatArray::SafeDownCast(floats->GetPoints()->GetData()));
  vtkNew<vtkLaplaceBeltramiEigenvectors> a, b;
  vtkPointSet* fromFloat = Run(a, floats);
  vtkPointSet* fromDouble = Run(b, doubles);
  for (const char* name : { "AreaElement", "Normals", "Eigenvector_007" })
  {
    vtkDataArray* x = fromFloat->GetPointData()->GetArray(name);
    vtkDataArray* y = fromDouble->GetPointData()->GetArray(name);
    LB_CHECK(x && y && x->GetNumberOfValues() == y->GetNumberOfValues());
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      LB_CHECK(x->GetVariantValue(v).ToDouble() == y->GetVariantValue(v).ToDouble());
    }
  }
  return true;
}

// Meshes and other point sets: the output is a vtkPolyData with the input's points, surface
// cells and point data (a vtkSphereSource's own Normals are valid and used), with the arrays
// added: the triangles of the sphere and of the same mesh as an unstructured grid, and the quads of
// a structured sheet, are one polygon each.
bool TestPointSetTypes()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(40);
  sphere->SetPhiResolution(40);
  sphere->Update();
  // The same triangles as an unstructured grid.
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(sphere->GetOutput()->GetPoints());
  grid->GetPointData()->ShallowCopy(sphere->GetOutput()->GetPointData());
  for (vtkIdType c = 0; c < sphere->GetOutput()->GetNumberOfCells(); ++c)
  {
    vtkNew<vtkIdList> ids;
    sphere->GetOutput()->GetCellPoints(c, ids);
    grid->InsertNextCell(sphere->GetOutput()->GetCellType(c), ids);
  }
  // A curved sheet (part of a cylinder of radius 1) as a 30 x 20 structured grid.
  vtkNew<vtkStructuredGrid> sheet;
  sheet->SetDimensions(30, 20, 1);
  vtkNew<vtkPoints> points;
  for (int j = 0; j < 20; ++j)
  {
    for (int i = 0; i < 30; ++i)
    {
      points->InsertNextPoint(std::cos(0.05 * i), std::sin(0.05 * i), 0.05 * j);
    }
  }
  sheet->SetPoints(points);
  vtkPointSet* inputs[] = { sphere->GetOutput(), grid, sheet };
  for (vtkPointSet* input : inputs)
  {
    // The point index as "Tag": the geodesic distance's sources (AllFilters).
    vtkNew<vtkIdTypeArray> tag;
    tag->SetName("Tag");
    tag->SetNumberOfTuples(input->GetNumberOfPoints());
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      tag->SetValue(i, i);
    }
    input->GetPointData()->AddArray(tag);
    for (const auto& filter : AllFilters())
    {
      vtkNew<vtkTest::ErrorObserver> observer;
      RunObserved(filter, input, observer);
      LB_CHECK(!observer->GetError());
      vtkPointSet* out = vtkPointSet::SafeDownCast(filter->GetOutputDataObject(0));
      LB_CHECK(out && out->IsA("vtkPolyData"));
      LB_CHECK(vtkPolyData::SafeDownCast(out)->GetNumberOfPolys() == input->GetNumberOfCells());
      // The normals filter's job is to replace "Normals"; the reconstruction's to move the points.
      const bool normals = filter->IsA("vtkLaplaceBeltramiNormals") != 0;
      LB_CHECK(PassesThrough(input, out, MovesPoints(filter),
        normals ? std::vector<std::string>{ "Normals" } : std::vector<std::string>{}));
      LB_CHECK(AllFinite(out->GetPointData()->GetNormals()));
    }
  }
  return true;
}

// An unstructured grid's surface on its own points: a hexahedron gives its 6 boundary faces, the
// triangles of a sphere mesh stay, a vertex cell stays, a point used by no cell keeps its place
// (all point data in order), and every output cell carries its input cell's data.
bool TestVolumeCells()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(30);
  sphere->SetPhiResolution(30);
  sphere->Update();
  vtkPolyData* mesh = sphere->GetOutput();
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->DeepCopy(mesh->GetPoints());
  const vtkIdType n = points->GetNumberOfPoints();
  // A small cube far from the sphere, and one point that no cell uses, in the middle.
  for (int c = 0; c < 8; ++c)
  {
    points->InsertNextPoint(5.0 + 0.1 * (c & 1), 0.1 * ((c >> 1) & 1), 0.1 * (c >> 2));
  }
  points->InsertNextPoint(0.0, 0.0, 0.0);
  grid->SetPoints(points);
  vtkNew<vtkIntArray> tag;
  tag->SetName("CellTag");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    grid->InsertNextCell(mesh->GetCellType(c), ids);
    tag->InsertNextValue(1);
  }
  const vtkIdType hex[8] = { n, n + 1, n + 3, n + 2, n + 4, n + 5, n + 7, n + 6 };
  grid->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  tag->InsertNextValue(2);
  const vtkIdType vertex = n;
  grid->InsertNextCell(VTK_VERTEX, 1, &vertex);
  tag->InsertNextValue(3);
  grid->GetCellData()->AddArray(tag);
  vtkNew<vtkIdTypeArray> index;
  index->SetName("Index");
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    index->InsertNextValue(i);
  }
  grid->GetPointData()->AddArray(index);
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  vtkSmartPointer<vtkPointSet> out = Run(normals, grid);
  auto* poly = vtkPolyData::SafeDownCast(out);
  LB_CHECK(poly && PassesThrough(grid, poly, false, { "Normals" }));
  LB_CHECK(poly->GetNumberOfPolys() == mesh->GetNumberOfCells() + 6);
  LB_CHECK(poly->GetNumberOfVerts() == 1);
  vtkDataArray* tags = poly->GetCellData()->GetArray("CellTag");
  LB_CHECK(tags && tags->GetNumberOfTuples() == poly->GetNumberOfCells());
  vtkNew<vtkIdList> cell;
  vtkIdType faces = 0;
  for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
  {
    poly->GetCellPoints(c, cell);
    const int expected = poly->GetCellType(c) == VTK_VERTEX ? 3 : cell->GetId(0) >= n ? 2 : 1;
    LB_CHECK(tags->GetComponent(c, 0) == expected);
    faces += expected == 2 ? 1 : 0;
  }
  LB_CHECK(faces == 6);
  return true;
}

// A request over the memory the filters may use (capped here by LAPLACEBELTRAMI_MEMORY_LIMIT, as
// the physical memory of any machine cannot be exceeded in a test): refused up front, with the
// amount, and an empty output. 1000 eigenpairs of 4000 points need about 119 MB (spectrum
// slicing, 250 pairs per slice: accepted pairs (1250 columns) 40 MB and output arrays 32 MB, one
// slice's basis of 2 per + 16 and 3 per columns 41 MB, operator and factors 6 MB;
// lboMemory.h), 1000 bases of the Reconstruction (no output arrays) 87 MB; the heat kernel of
// width 100 on the unit sphere couples all 4000 x 4000 pairs (770 MB); the limit is 80 MB.
bool TestMemoryRefusal()
{
  auto cloud = MakeSphereCloud(4000);
  setenv("LAPLACEBELTRAMI_MEMORY_LIMIT", "8e7", 1);
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetNumberOfEigenpairs(1000);
  vtkNew<vtkLaplaceBeltramiReconstruction> reconstruction;
  reconstruction->SetNumberOfBases(1000);
  vtkNew<vtkLaplaceBeltramiOperator> op;
  op->SetOperatorTypeToHeatKernel();
  op->SetKernelWidth(100.0);
  const std::pair<vtkLaplaceBeltramiFilter*, const char*> cases[] = {
    { eigen, "1000 eigenpairs of 4000 points need about 119 MB" },
    { reconstruction, "1000 bases of 4000 points need about 87 MB" },
    { op, "choose a smaller KernelWidth" }
  };
  bool ok = true;
  for (const auto& test : cases)
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    RunObserved(test.first, cloud, observer);
    const std::string message = observer->GetErrorMessage();
    if (message.find(test.second) == std::string::npos ||
      message.find("the limit of 80 MB set by LAPLACEBELTRAMI_MEMORY_LIMIT") ==
        std::string::npos ||
      test.first->GetOutput()->GetNumberOfPoints() != 0)
    {
      std::cerr << "memory refusal: '" << message << "'\n";
      ok = false;
    }
  }
  unsetenv("LAPLACEBELTRAMI_MEMORY_LIMIT");
  // Without the cap, 20 eigenpairs of the same cloud (a few MB) run.
  eigen->SetNumberOfEigenpairs(20);
  vtkNew<vtkTest::ErrorObserver> observer;
  RunObserved(eigen, cloud, observer);
  LB_CHECK(!observer->GetError() && Values(eigen->GetOutput())->GetNumberOfTuples() == 20);
  return ok;
}
}

int TestLaplaceBeltramiRobustness(int, char*[])
{
  const bool ok = TestDuplicates() && TestOutliers() && TestFilament() && TestComponents() &&
    TestNonManifold() && TestBoundaryAndHoles() && TestScaleAndOffset() && TestFloatPoints() &&
    TestPointSetTypes() && TestVolumeCells() && TestMemoryRefusal();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
