// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiReconstruction.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "TestLaplaceBeltramiCloud.h"
#include "TestLaplaceBeltramiInputs.h"

#include "vtkAbstractArray.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkMathUtilities.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <vector>

namespace
{
// Unit sphere, 4000 points, 16 eigenpairs, each operator: l(l+1) within 5 % for l = 1..3 (the
// heat kernel's bound, see Core.SphereSpectrum; the finite-volume operator is far closer), the
// arrays, the field data and the spectrum table. `creaseAware` turns on the heat kernel's
// crease-aware distance, which on a smooth sphere must not leave that bound (Core.HeatKernel).
bool TestSphereSpectrum(int operatorType, bool creaseAware = false)
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  LB_CHECK(filter->GetNumberOfEigenpairs() == 20);
  LB_CHECK(filter->GetOperatorType() == vtkLaplaceBeltramiEigenvectors::FromInput);
  LB_CHECK(filter->GetAreaMethod() == vtkLaplaceBeltramiEigenvectors::FromInput);
  filter->SetOperatorType(operatorType);
  filter->SetCreaseAwareDistance(creaseAware);
  filter->SetNumberOfEigenpairs(16);
  filter->SetInputData(MakeSphereCloud(4000));
  filter->Update();
  vtkPointSet* out = filter->GetOutput();
  vtkPointData* pd = out->GetPointData();
  LB_CHECK(pd->GetArray("Tag") && pd->GetArray("AreaElement") && pd->GetNormals());
  LB_CHECK(pd->GetArray("BoundaryPoints"));
  vtkAbstractArray* type = out->GetFieldData()->GetAbstractArray("OperatorType");
  LB_CHECK(type && type->GetVariantValue(0).ToString() == filter->GetOperatorTypeAsString());
  vtkAbstractArray* method = out->GetFieldData()->GetAbstractArray("AreaMethod");
  LB_CHECK(method && method->GetVariantValue(0).ToString() == "Adaptive"); // FromInput's default
  LB_CHECK((out->GetFieldData()->GetArray("KernelWidth") != nullptr) ==
    (operatorType == vtkLaplaceBeltramiEigenvectors::HeatKernel));
  if (operatorType == vtkLaplaceBeltramiEigenvectors::HeatKernel)
  {
    // The refinements' settings are recorded: adaptive width and normalisation on by default.
    vtkDataArray* adaptive = out->GetFieldData()->GetArray("AdaptiveKernelWidth");
    vtkDataArray* normalize = out->GetFieldData()->GetArray("NormalizeKernel");
    vtkDataArray* crease = out->GetFieldData()->GetArray("CreaseAwareDistance");
    LB_CHECK(adaptive && adaptive->GetComponent(0, 0) == 1.0);
    LB_CHECK(normalize && normalize->GetComponent(0, 0) == 1.0);
    LB_CHECK(crease && crease->GetComponent(0, 0) == (creaseAware ? 1.0 : 0.0));
  }
  LB_CHECK(pd->GetArray("Eigenvector_000") && pd->GetArray("Eigenvector_015"));
  LB_CHECK(!pd->GetArray("Eigenvector_016"));
  vtkDataArray* values = out->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(values && values->GetNumberOfTuples() == 16);
  LB_CHECK(std::abs(values->GetComponent(0, 0)) < 1e-6 * values->GetComponent(1, 0));
  int k = 1;
  for (int l = 1; l <= 3; ++l)
  {
    for (int m = 0; m < 2 * l + 1; ++m, ++k)
    {
      LB_CHECK(vtkMathUtilities::FuzzyCompare(values->GetComponent(k, 0), l * (l + 1.0), 0.05 * l * (l + 1.0)));
    }
  }
  vtkTable* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  LB_CHECK(table && table->GetNumberOfRows() == 16);
  LB_CHECK(table->GetColumnByName("Index") && table->GetColumnByName("Eigenvalue"));
  LB_CHECK(table->GetValueByName(5, "Eigenvalue").ToDouble() == values->GetComponent(5, 0));

  // A-orthonormality of two eigenvectors.
  vtkDataArray* a = pd->GetArray("AreaElement");
  vtkDataArray* h1 = pd->GetArray("Eigenvector_001");
  vtkDataArray* h2 = pd->GetArray("Eigenvector_002");
  double n11 = 0.0, n12 = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    n11 += a->GetComponent(i, 0) * h1->GetComponent(i, 0) * h1->GetComponent(i, 0);
    n12 += a->GetComponent(i, 0) * h1->GetComponent(i, 0) * h2->GetComponent(i, 0);
  }
  LB_CHECK(std::abs(n11 - 1.0) < 1e-8 && std::abs(n12) < 1e-8);
  return true;
}

// More eigenpairs than points: a warning, and all of them.
bool TestTooManyEigenpairs()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  vtkNew<vtkTest::ErrorObserver> observer;
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  filter->SetNumberOfEigenpairs(50);
  filter->SetInputData(MakeSphereCloud(30));
  filter->Update();
  LB_CHECK(observer->GetWarning());
  vtkDataArray* values = filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(values && values->GetNumberOfTuples() == 30);
  return true;
}

// The Eigensolver setting: Block by default, clamped to its two values, and both solvers give
// the same eigenvalues to 1e-9 of (lambda + 1 / total area) (their convergence tests bound each
// by 1.05e-10 of that scale, see Core.Eigensolver.BlockMatchesSpectra*).
bool TestEigensolverSetting()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  LB_CHECK(filter->GetEigensolver() == vtkLaplaceBeltramiEigenvectors::BLOCK);
  filter->SetEigensolver(7);
  LB_CHECK(filter->GetEigensolver() == vtkLaplaceBeltramiEigenvectors::SPECTRA);
  filter->SetEigensolver(-1);
  LB_CHECK(filter->GetEigensolver() == vtkLaplaceBeltramiEigenvectors::BLOCK);
  filter->SetNumberOfEigenpairs(16);
  filter->SetInputData(MakeSphereCloud(3000));
  filter->Update();
  vtkNew<vtkDoubleArray> block;
  block->DeepCopy(filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues"));
  filter->SetEigensolverToSpectra();
  filter->Update();
  vtkDataArray* spectra = filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(spectra && block->GetNumberOfTuples() == 16 && spectra->GetNumberOfTuples() == 16);
  vtkDataArray* area = filter->GetOutput()->GetPointData()->GetArray("AreaElement");
  double total = 0.0;
  for (vtkIdType i = 0; i < area->GetNumberOfTuples(); ++i)
  {
    total += area->GetComponent(i, 0);
  }
  for (vtkIdType k = 0; k < 16; ++k)
  {
    const double b = block->GetComponent(k, 0), s = spectra->GetComponent(k, 0);
    LB_CHECK(std::abs(b - s) <= 1e-9 * (std::abs(s) + 1.0 / total));
  }
  return true;
}

// PairsPerSlice: 0 (automatic) by default, clamped to 0-10000. 60 pairs of a 3000-point sphere in
// slices of 16 against one shift (PairsPerSlice 0: fewer than 500 pairs): the same eigenvalues to
// 1e-9 of (lambda + 1 / total area), as for the two solvers above (both converge to 1.05e-10 of
// that scale); the clusters l = 0..6 (1 + 3 + ... + 13 = 49 pairs, each within 2 % of l(l+1), the
// finite-volume operator's error at 3000 points being below 1 %) complete although slice edges
// cut them; A-orthonormal to 1e-10 (the solver's Gram-Schmidt keeps its basis orthonormal to a few
// ulps times the basis size, far below); and the progress text names the slices.
bool TestPairsPerSlice()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  LB_CHECK(filter->GetPairsPerSlice() == 0);
  filter->SetPairsPerSlice(-3);
  LB_CHECK(filter->GetPairsPerSlice() == 0);
  filter->SetPairsPerSlice(20000);
  LB_CHECK(filter->GetPairsPerSlice() == 10000);
  filter->SetPairsPerSlice(0);
  filter->SetNumberOfEigenpairs(60);
  filter->SetInputData(MakeSphereCloud(3000));
  filter->Update();
  vtkNew<vtkDoubleArray> single;
  single->DeepCopy(filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues"));
  filter->SetPairsPerSlice(16);
  bool sliceText = false;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&sliceText);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
      if (text && std::strstr(text, "slice 3"))
      {
        *static_cast<bool*>(data) = true;
      }
    });
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->Update();
  LB_CHECK(sliceText);
  vtkPointSet* out = filter->GetOutput();
  vtkDataArray* sliced = out->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(sliced && sliced->GetNumberOfTuples() == 60 && single->GetNumberOfTuples() == 60);
  vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
  const vtkIdType n = out->GetNumberOfPoints();
  double total = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    total += area->GetComponent(i, 0);
  }
  for (vtkIdType k = 0; k < 60; ++k)
  {
    const double a = sliced->GetComponent(k, 0), b = single->GetComponent(k, 0);
    LB_CHECK(std::abs(a - b) <= 1e-9 * (std::abs(b) + 1.0 / total));
  }
  int k = 1;
  for (int l = 1; l <= 6; ++l)
  {
    for (int m = 0; m < 2 * l + 1; ++m, ++k)
    {
      LB_CHECK(std::abs(sliced->GetComponent(k, 0) - l * (l + 1.0)) < 0.02 * l * (l + 1.0));
    }
  }
  LB_CHECK(sliced->GetComponent(49, 0) > 1.02 * 42.0);
  // A-orthonormality of every pair.
  std::vector<vtkDataArray*> h(60);
  for (int j = 0; j < 60; ++j)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", j);
    h[j] = out->GetPointData()->GetArray(name);
    LB_CHECK(h[j]);
  }
  double worst = 0.0;
  for (int j = 0; j < 60; ++j)
  {
    for (int l = j; l < 60; ++l)
    {
      double dot = 0.0;
      for (vtkIdType i = 0; i < n; ++i)
      {
        dot += area->GetComponent(i, 0) * h[j]->GetComponent(i, 0) * h[l]->GetComponent(i, 0);
      }
      worst = std::max(worst, std::abs(dot - (j == l ? 1.0 : 0.0)));
    }
  }
  LB_CHECK(worst < 1e-10);
  return true;
}

// Settings that flow down a chain: AreaMethod and OperatorType at their default FromInput take
// what the areas upstream were recorded with, without the mismatch warning and with the same
// eigenvalues (to the solver's 1e-9) as a filter given that method directly; a named method still
// recomputes with the warning (TestLaplaceBeltramiHostileInput, TestRecordedSettings).
bool TestSettingsFromInput()
{
  auto cloud = MakeSphereCloud(1500);
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetAreaMethodToGeodesic();
  areas->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiEigenvectors> chained, direct;
  chained->SetNumberOfEigenpairs(6);
  chained->SetInputConnection(areas->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> observer;
  chained->AddObserver(vtkCommand::WarningEvent, observer);
  chained->Update();
  LB_CHECK(!observer->GetWarning());
  LB_CHECK(chained->GetAreaMethod() == vtkLaplaceBeltramiEigenvectors::FromInput);
  LB_CHECK(chained->GetAreaMethodInUse() == vtkLaplaceBeltramiEigenvectors::Geodesic);
  vtkFieldData* fd = chained->GetOutput()->GetFieldData();
  LB_CHECK(fd->GetAbstractArray("AreaMethod")->GetVariantValue(0).ToString() == "Geodesic");
  direct->SetAreaMethodToGeodesic();
  direct->SetNumberOfEigenpairs(6);
  direct->SetInputData(cloud);
  direct->Update();
  vtkDataArray* a = chained->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  vtkDataArray* b = direct->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  for (vtkIdType k = 1; k < 6; ++k)
  {
    LB_CHECK(vtkMathUtilities::FuzzyCompare(a->GetComponent(k, 0), b->GetComponent(k, 0), 1e-9));
  }
  // The heat kernel chosen on an upstream eigenbasis is what the next filter uses.
  vtkNew<vtkLaplaceBeltramiEigenvectors> heat, next;
  heat->SetOperatorTypeToHeatKernel();
  heat->SetNumberOfEigenpairs(6);
  heat->SetInputData(cloud);
  next->SetNumberOfEigenpairs(6);
  next->SetInputConnection(heat->GetOutputPort());
  next->Update();
  LB_CHECK(next->GetOperatorTypeInUse() == vtkLaplaceBeltramiEigenvectors::HeatKernel);
  LB_CHECK(next->GetOutput()->GetFieldData()->GetArray("KernelWidth") != nullptr);
  return true;
}

// FromInput for the neighbourhood settings: NumberOfNeighbors and Radius default to what the
// input's arrays were recorded with (field data of those names), so Eigenvectors after Area
// Elements with k = 30 and Radius 0.25 use them without a warning and give the eigenvalues (to
// the solver's 1e-9) of a filter given them directly (the same normals, areas and operator); a
// named value other than the record recomputes with the warning; with nothing recorded the
// defaults are k = 20 and Radius 0, the same computation as those values named.
bool TestNeighbourhoodFromInput()
{
  auto cloud = MakeSphereCloud(1500);
  const auto eigenvalues = [](vtkLaplaceBeltramiEigenvectors* f)
  { return f->GetOutput()->GetFieldData()->GetArray("Eigenvalues"); };
  const auto same = [&](vtkLaplaceBeltramiEigenvectors* a, vtkLaplaceBeltramiEigenvectors* b)
  {
    vtkDataArray* x = eigenvalues(a);
    vtkDataArray* y = eigenvalues(b);
    bool equal = x && y && x->GetNumberOfTuples() == 6 && y->GetNumberOfTuples() == 6;
    for (vtkIdType k = 1; equal && k < 6; ++k)
    {
      equal = vtkMathUtilities::FuzzyCompare(x->GetComponent(k, 0), y->GetComponent(k, 0), 1e-9);
    }
    return equal;
  };
  const auto recorded = [](vtkAlgorithm* f, const char* name)
  {
    vtkDataArray* a =
      vtkPolyData::SafeDownCast(f->GetOutputDataObject(0))->GetFieldData()->GetArray(name);
    return a ? a->GetComponent(0, 0) : -2.0;
  };
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetNumberOfNeighbors(30);
  areas->SetRadius(0.25); // about 2.7 spacings of 1500 points on the unit sphere
  areas->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiEigenvectors> chained, direct;
  LB_CHECK(chained->GetNumberOfNeighbors() == vtkLaplaceBeltramiEigenvectors::FromInput);
  LB_CHECK(chained->GetRadius() == vtkLaplaceBeltramiEigenvectors::FromInput);
  chained->SetNumberOfEigenpairs(6);
  chained->SetInputConnection(areas->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> quiet;
  chained->AddObserver(vtkCommand::WarningEvent, quiet);
  chained->Update();
  LB_CHECK(!quiet->GetWarning());
  LB_CHECK(chained->GetNumberOfNeighborsInUse() == 30);
  LB_CHECK(chained->GetRadiusInUse() == 0.25);
  LB_CHECK(recorded(chained, "NumberOfNeighbors") == 30.0 && recorded(chained, "Radius") == 0.25);
  direct->SetNumberOfNeighbors(30);
  direct->SetRadius(0.25);
  direct->SetNumberOfEigenpairs(6);
  direct->SetInputData(cloud);
  direct->Update();
  LB_CHECK(same(chained, direct));

  // A named k or Radius other than the record: the areas are recomputed, with the warning.
  vtkNew<vtkLaplaceBeltramiEigenvectors> namedK, namedRadius;
  namedK->SetNumberOfNeighbors(20);
  namedK->SetNumberOfEigenpairs(6);
  namedK->SetInputConnection(areas->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> kWarning;
  namedK->AddObserver(vtkCommand::WarningEvent, kWarning);
  namedK->Update();
  LB_CHECK(Contains(kWarning->GetWarningMessage(),
    "made with NumberOfNeighbors 30 (the input's field data) and this filter's NumberOfNeighbors "
    "is 20"));
  LB_CHECK(namedK->GetNumberOfNeighborsInUse() == 20);
  LB_CHECK(recorded(namedK, "NumberOfNeighbors") == 20.0);
  namedRadius->SetRadius(0.0);
  namedRadius->SetNumberOfEigenpairs(6);
  namedRadius->SetInputConnection(areas->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> radiusWarning;
  namedRadius->AddObserver(vtkCommand::WarningEvent, radiusWarning);
  namedRadius->Update();
  LB_CHECK(Contains(radiusWarning->GetWarningMessage(),
    "made with Radius 0.25 (the input's field data) and this filter's Radius is 0"));
  LB_CHECK(namedRadius->GetNumberOfNeighborsInUse() == 30);
  LB_CHECK(recorded(namedRadius, "Radius") == 0.0);

  // Nothing recorded: today's defaults, k = 20 and Radius 0.
  vtkNew<vtkLaplaceBeltramiEigenvectors> unrecorded, named;
  unrecorded->SetNumberOfEigenpairs(6);
  unrecorded->SetInputData(cloud);
  unrecorded->Update();
  LB_CHECK(unrecorded->GetNumberOfNeighborsInUse() == 20 && unrecorded->GetRadiusInUse() == 0.0);
  named->SetNumberOfNeighbors(20);
  named->SetRadius(0.0);
  named->SetNumberOfEigenpairs(6);
  named->SetInputData(cloud);
  named->Update();
  LB_CHECK(same(unrecorded, named));

  // RadiusFactor (with Radius 0) flows down the same way; 3 when nothing is recorded.
  LB_CHECK(unrecorded->GetRadiusFactorInUse() == 3.0 && recorded(unrecorded, "RadiusFactor") == 3.0);
  vtkNew<vtkLaplaceBeltramiAreaElements> wider;
  wider->SetRadiusFactor(4.0);
  wider->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiEigenvectors> factorChained, factorDirect, factorNamed;
  LB_CHECK(factorChained->GetRadiusFactor() == vtkLaplaceBeltramiEigenvectors::FromInput);
  factorChained->SetNumberOfEigenpairs(6);
  factorChained->SetInputConnection(wider->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> factorQuiet;
  factorChained->AddObserver(vtkCommand::WarningEvent, factorQuiet);
  factorChained->Update();
  LB_CHECK(!factorQuiet->GetWarning());
  LB_CHECK(factorChained->GetRadiusFactorInUse() == 4.0);
  factorDirect->SetRadiusFactor(4.0);
  factorDirect->SetNumberOfEigenpairs(6);
  factorDirect->SetInputData(cloud);
  factorDirect->Update();
  LB_CHECK(same(factorChained, factorDirect));
  factorNamed->SetRadiusFactor(3.0);
  factorNamed->SetNumberOfEigenpairs(6);
  factorNamed->SetInputConnection(wider->GetOutputPort());
  vtkNew<vtkTest::ErrorObserver> factorWarning;
  factorNamed->AddObserver(vtkCommand::WarningEvent, factorWarning);
  factorNamed->Update();
  LB_CHECK(Contains(factorWarning->GetWarningMessage(),
    "made with RadiusFactor 4 (the input's field data) and this filter's RadiusFactor is 3"));
  LB_CHECK(recorded(factorNamed, "RadiusFactor") == 3.0);

  // The k of the Normals flows on too, to a filter that records no cells of its own upstream.
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetNumberOfNeighbors(12);
  normals->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiAreaElements> after;
  after->SetInputConnection(normals->GetOutputPort());
  after->Update();
  LB_CHECK(after->GetNumberOfNeighborsInUse() == 12);
  LB_CHECK(recorded(after, "NumberOfNeighbors") == 12.0);
  // The setters: FromInput, or a value clamped to its range (-2 is not FromInput).
  vtkNew<vtkLaplaceBeltramiAreaElements> clamp;
  clamp->SetNumberOfNeighbors(-2);
  LB_CHECK(clamp->GetNumberOfNeighbors() == 3);
  clamp->SetRadius(-0.5);
  LB_CHECK(clamp->GetRadius() == 0.0);
  clamp->SetRadiusToFromInput();
  clamp->SetNumberOfNeighborsToFromInput();
  LB_CHECK(clamp->GetRadius() == -1.0 && clamp->GetNumberOfNeighbors() == -1);
  clamp->SetRadiusFactor(0.5);
  LB_CHECK(clamp->GetRadiusFactor() == 1.0);
  clamp->SetRadiusFactor(50.0);
  LB_CHECK(clamp->GetRadiusFactor() == 20.0);
  clamp->SetRadiusFactorToFromInput();
  LB_CHECK(clamp->GetRadiusFactor() == -1.0);
  return true;
}

// EigenvectorPrecision. Float rounds each double value once to nearest: |float(x) - x| <=
// 2^-24 |x| for x in float's normal range (eigenvector entries here are about 1 / sqrt(4 pi)).
constexpr double FloatRounding = 0x1p-24;

// The Eigenvectors filter's output on `cloud` with `pairs` pairs at the given precision.
vtkSmartPointer<vtkPolyData> EigenvectorsAt(vtkPolyData* cloud, int pairs, int precision)
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  filter->SetNumberOfEigenpairs(pairs);
  filter->SetEigenvectorPrecision(precision);
  filter->SetInputData(cloud);
  filter->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(filter->GetOutput());
  return out;
}

// The setting is Double by default and clamped to its two values; the solve is the same double
// solve (deterministic, TestLaplaceBeltramiDeterminism), so the eigenvalues agree to the last
// bits (1e-15 relative) and every Float entry is its Double entry rounded (bound above), also at
// a coincident point, which is written through the point map; the arrays have the chosen type
// and the setting is recorded in the field data.
bool TestEigenvectorPrecision()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  LB_CHECK(filter->GetEigenvectorPrecision() == vtkLaplaceBeltramiEigenvectors::Double);
  filter->SetEigenvectorPrecision(5);
  LB_CHECK(filter->GetEigenvectorPrecision() == vtkLaplaceBeltramiEigenvectors::Float);
  filter->SetEigenvectorPrecision(-1);
  LB_CHECK(filter->GetEigenvectorPrecision() == vtkLaplaceBeltramiEigenvectors::Double);
  auto cloud = MakeSphereCloud(2000);
  double p[3];
  cloud->GetPoint(7, p);
  cloud->GetPoints()->InsertNextPoint(p); // point 2000 coincides with point 7
  cloud->GetPointData()->GetArray("Tag")->InsertNextTuple1(2000.0);
  const int pairs = 12;
  auto d = EigenvectorsAt(cloud, pairs, vtkLaplaceBeltramiEigenvectors::Double);
  auto f = EigenvectorsAt(cloud, pairs, vtkLaplaceBeltramiEigenvectors::Float);
  const vtkIdType n = cloud->GetNumberOfPoints();
  LB_CHECK(d->GetNumberOfPoints() == n && f->GetNumberOfPoints() == n);
  vtkDataArray* ld = d->GetFieldData()->GetArray("Eigenvalues");
  vtkDataArray* lf = f->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(ld && lf && ld->GetNumberOfTuples() == pairs && lf->GetNumberOfTuples() == pairs);
  for (int k = 0; k < pairs; ++k)
  {
    const double a = ld->GetComponent(k, 0), b = lf->GetComponent(k, 0);
    LB_CHECK(std::abs(a - b) <= 1e-15 * std::max(std::abs(a), 1.0));
  }
  for (int k = 0; k < pairs; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    auto* hd = vtkDoubleArray::SafeDownCast(d->GetPointData()->GetArray(name));
    auto* hf = vtkFloatArray::SafeDownCast(f->GetPointData()->GetArray(name));
    LB_CHECK(hd && hf && hd->GetNumberOfTuples() == n && hf->GetNumberOfTuples() == n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double x = hd->GetValue(i);
      LB_CHECK(std::abs(static_cast<double>(hf->GetValue(i)) - x) <= FloatRounding * std::abs(x));
    }
    const double twin = hd->GetValue(7);
    LB_CHECK(std::abs(hd->GetValue(2000) - twin) <= 1e-15 * std::abs(twin));
    LB_CHECK(std::abs(static_cast<double>(hf->GetValue(2000)) - twin) <=
      FloatRounding * std::abs(twin));
  }
  const auto recorded = [](vtkPolyData* out)
  {
    auto* a = vtkStringArray::SafeDownCast(
      out->GetFieldData()->GetAbstractArray("EigenvectorPrecision"));
    return a && a->GetNumberOfValues() == 1 ? a->GetValue(0) : std::string();
  };
  LB_CHECK(recorded(d) == "Double" && recorded(f) == "Float");
  return true;
}

// The largest |a - b| over the components of two arrays of the same shape, and whether every
// |a - b| is within bound(i, c, |b|).
template <class Bound>
bool WithinBound(vtkDataArray* a, vtkDataArray* b, const Bound& bound, double& largest)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      const double x = a->GetComponent(i, c), y = b->GetComponent(i, c);
      largest = std::max(largest, std::abs(x - y));
      if (!(std::abs(x - y) <= bound(i, c, std::abs(y))))
      {
        std::cerr << a->GetName() << "(" << i << ", " << c << "): " << x << " against " << y
                  << ", bound " << bound(i, c, std::abs(y)) << std::endl;
        return false;
      }
    }
  }
  return true;
}

// `consumer` run on the output `basis` of the Eigenvectors filter.
vtkSmartPointer<vtkPolyData> Consume(vtkLaplaceBeltramiSpectralAlgorithm* consumer, vtkPolyData* basis)
{
  consumer->SetInputData(basis);
  consumer->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(vtkPolyData::SafeDownCast(consumer->GetOutputDataObject(0)));
  return out;
}

// Reconstruction, SpectralFilter (LowPass) and Signatures read a Float basis (they do not compute
// their own: their results differ from those on the Double basis, which an own computation,
// deterministic, would not) within the bounds of its rounding, h~ = h + e, |e| <= u |h|,
// u = 2^-24, to first order (u^2 terms and the double evaluation's K eps terms are below 1e-6 of
// it: the 1.01 margin):
// - Reconstruction and LowPass, f' = sum_k T_k c_k h_k with c_k = <f, h_k>_A and 0 <= T_k <= 1:
//   |c~_k - c_k| <= u ||f||_A ||h_k||_A = u ||f||_A (Cauchy-Schwarz, A-orthonormal h_k) and
//   |c_k| <= ||f||_A, so |f~'(i) - f'(i)| <= 2 u ||f||_A sum_k |h_k(i)|. f is a centred
//   coordinate of the unit sphere: |f| <= 2 (the centre lies in the cloud's box), so
//   ||f||_A <= 2 sqrt(sum A).
// - HKS and WKS, sums of w_k h_k(x)^2 with weights w_k >= 0 of the eigenvalues alone (equal in
//   both): relative 2u + u^2; GPS, h_k(x) / sqrt(lambda_k): relative u.
bool TestFloatBasisConsumers()
{
  auto cloud = MakeSphereCloud(2000);
  const int pairs = 12;
  auto d = EigenvectorsAt(cloud, pairs, vtkLaplaceBeltramiEigenvectors::Double);
  auto f = EigenvectorsAt(cloud, pairs, vtkLaplaceBeltramiEigenvectors::Float);
  const vtkIdType n = d->GetNumberOfPoints();
  vtkDataArray* area = d->GetPointData()->GetArray("AreaElement");
  double total = 0.0;
  std::vector<double> sumAbs(n, 0.0); // sum_k |h_k(i)|
  for (vtkIdType i = 0; i < n; ++i)
  {
    total += area->GetComponent(i, 0);
  }
  for (int k = 0; k < pairs; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    vtkDataArray* h = d->GetPointData()->GetArray(name);
    for (vtkIdType i = 0; i < n; ++i)
    {
      sumAbs[i] += std::abs(h->GetComponent(i, 0));
    }
  }
  const double margin = 1.01;
  const auto projection = [&](vtkIdType i, int, double)
  { return margin * 2.0 * FloatRounding * 2.0 * std::sqrt(total) * sumAbs[i]; };
  const auto points = [](vtkPolyData* out) { return out->GetPoints()->GetData(); };

  vtkNew<vtkLaplaceBeltramiReconstruction> rd, rf;
  rd->SetNumberOfBases(pairs);
  rf->SetNumberOfBases(pairs);
  auto recD = Consume(rd, d), recF = Consume(rf, f);
  double largest = 0.0;
  LB_CHECK(WithinBound(points(recF), points(recD), projection, largest));
  LB_CHECK(largest > 0.0);

  vtkNew<vtkLaplaceBeltramiSpectralFilter> sd, sf;
  sd->SetNumberOfBases(pairs);
  sf->SetNumberOfBases(pairs);
  auto lowD = Consume(sd, d), lowF = Consume(sf, f);
  largest = 0.0;
  LB_CHECK(WithinBound(points(lowF), points(lowD), projection, largest));
  LB_CHECK(largest > 0.0);

  vtkNew<vtkLaplaceBeltramiSignatures> gd, gf;
  gd->SetNumberOfEigenpairs(pairs);
  gf->SetNumberOfEigenpairs(pairs);
  auto sigD = Consume(gd, d), sigF = Consume(gf, f);
  const auto squares = [&](vtkIdType, int, double y)
  { return margin * (2.0 * FloatRounding + FloatRounding * FloatRounding) * y; };
  const auto ratios = [&](vtkIdType, int, double y) { return margin * FloatRounding * y; };
  largest = 0.0;
  LB_CHECK(WithinBound(sigF->GetPointData()->GetArray("HeatKernelSignature"),
    sigD->GetPointData()->GetArray("HeatKernelSignature"), squares, largest));
  LB_CHECK(WithinBound(sigF->GetPointData()->GetArray("WaveKernelSignature"),
    sigD->GetPointData()->GetArray("WaveKernelSignature"), squares, largest));
  LB_CHECK(WithinBound(sigF->GetPointData()->GetArray("GlobalPointSignature"),
    sigD->GetPointData()->GetArray("GlobalPointSignature"), ratios, largest));
  LB_CHECK(largest > 0.0);
  return true;
}

bool TestEmptyInput()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  vtkNew<vtkPolyData> empty;
  filter->SetInputData(empty);
  filter->Update();
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  LB_CHECK(vtkTable::SafeDownCast(filter->GetOutputDataObject(1)));
  return true;
}
}

int TestLaplaceBeltramiEigenvectors(int, char*[])
{
  const bool ok = TestSphereSpectrum(vtkLaplaceBeltramiEigenvectors::FiniteVolume) &&
    TestSphereSpectrum(vtkLaplaceBeltramiEigenvectors::HeatKernel) &&
    TestSphereSpectrum(vtkLaplaceBeltramiEigenvectors::HeatKernel, true) && TestTooManyEigenpairs() &&
    TestEigensolverSetting() && TestPairsPerSlice() && TestSettingsFromInput() &&
    TestNeighbourhoodFromInput() && TestEigenvectorPrecision() && TestFloatBasisConsumers() &&
    TestEmptyInput();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
