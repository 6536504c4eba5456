// SPDX-License-Identifier: BSD-3-Clause
// vtkLaplaceBeltramiSpectralFilter: defaults, outputs, the heat flow on the sphere by both
// methods, reuse of upstream eigenpairs, bad settings and input. The accuracy of the transfers
// (denoising factor, band gain, implicit vs spectral) is checked in Core.Spectral.*.
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "TestLaplaceBeltramiInputs.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>

namespace
{
bool TestDefaults()
{
  vtkNew<vtkLaplaceBeltramiSpectralFilter> filter;
  LB_CHECK(filter->GetMethod() == vtkLaplaceBeltramiSpectralFilter::Spectral);
  LB_CHECK(filter->GetTransfer() == vtkLaplaceBeltramiSpectralFilter::LowPass);
  LB_CHECK(filter->GetNumberOfBases() == 100);
  LB_CHECK(
    filter->GetCutoff() == 0.0 && filter->GetBandLow() == 0.0 && filter->GetBandHigh() == 0.0);
  LB_CHECK(filter->GetTaperWidth() == 0.5 && filter->GetGain() == 2.0 && filter->GetTime() == 0.0);
  LB_CHECK(filter->GetImplicitSteps() == 1);
  filter->SetTaperWidth(2.0);
  LB_CHECK(filter->GetTaperWidth() == 0.95);
  filter->SetGain(-1.0);
  LB_CHECK(filter->GetGain() == 0.0);
  return true;
}

// The mean radius of the filtered points.
double MeanRadius(vtkPointSet* out)
{
  double sum = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    sum += std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  }
  return sum / out->GetNumberOfPoints();
}

// Heat flow of the unit sphere's coordinates (l = 1, lambda_1 = 2 within 0.3 % at 2000
// Fibonacci points, Core.FiniteVolume.*): the radius becomes exp(-2 t) spectrally and
// (1 + 2 t / m)^-m implicitly, each within 2 t 0.003 of the value (the eigenvalue error) plus
// 1e-3 for the coordinates' share beyond l = 1 (their leakage, a few 1e-4 at this size).
bool TestHeatOnSphere()
{
  auto cloud = MakeSphereCloud(2000);
  const double t = 0.1;
  vtkNew<vtkLaplaceBeltramiSpectralFilter> spectral, implicit;
  spectral->SetInputData(cloud);
  spectral->SetTransferToHeat();
  spectral->SetTime(t);
  spectral->SetNumberOfBases(16);
  spectral->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
  spectral->Update();
  implicit->SetInputData(cloud);
  implicit->SetMethodToImplicit();
  implicit->SetTransferToHeat();
  implicit->SetTime(t);
  implicit->SetImplicitSteps(4);
  implicit->Update();
  const double rs = MeanRadius(spectral->GetOutput());
  const double ri = MeanRadius(implicit->GetOutput());
  const double tolerance = 2.0 * t * 0.003 + 1e-3;
  std::cout << "heat t = 0.1: spectral radius " << rs << " (exp(-2t) = " << std::exp(-2.0 * t)
            << "), implicit " << ri << " ((1+2t/4)^-4 = " << std::pow(1.0 + 0.5 * t, -4.0)
            << "), tolerance " << tolerance << "\n";
  LB_CHECK(std::abs(rs - std::exp(-2.0 * t)) < tolerance);
  LB_CHECK(std::abs(ri - std::pow(1.0 + 2.0 * t / 4.0, -4.0)) < tolerance);
  vtkPointSet* out = spectral->GetOutput();
  LB_CHECK(PassesThrough(cloud, out, true));
  vtkDataArray* d = out->GetPointData()->GetArray("Displacement");
  LB_CHECK(d && d->GetNumberOfComponents() == 3);
  for (vtkIdType i = 0; i < 2000; i += 97)
  {
    double p[3], q[3];
    cloud->GetPoint(i, p);
    out->GetPoint(i, q);
    for (int c = 0; c < 3; ++c)
    {
      LB_CHECK(std::abs(d->GetComponent(i, c) - (q[c] - p[c])) < 1e-12);
    }
  }
  LB_CHECK(out->GetPointData()->GetArray("Tag_Filtered"));
  vtkDataArray* transfer = out->GetFieldData()->GetArray("TransferFunction");
  LB_CHECK(transfer && transfer->GetNumberOfTuples() == 16);
  LB_CHECK(std::abs(transfer->GetComponent(0, 0) - 1.0) < 1e-9);
  LB_CHECK(implicit->GetOutput()->GetFieldData()->GetArray("HeatTime"));
  return true;
}

// Eigenpairs from an upstream filter give the same result as computing them.
bool TestReusesEigenpairs()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(MakeSphereCloud(1500));
  eigen->SetNumberOfEigenpairs(30);
  vtkNew<vtkLaplaceBeltramiSpectralFilter> chained, direct;
  chained->SetNumberOfBases(30);
  direct->SetNumberOfBases(30);
  chained->SetInputConnection(eigen->GetOutputPort());
  direct->SetInputData(MakeSphereCloud(1500));
  chained->Update();
  direct->Update();
  vtkDataArray* a = chained->GetOutput()->GetPointData()->GetArray("Displacement");
  vtkDataArray* b = direct->GetOutput()->GetPointData()->GetArray("Displacement");
  LB_CHECK(a && b);
  for (vtkIdType i = 0; i < 1500; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      LB_CHECK(std::abs(a->GetComponent(i, c) - b->GetComponent(i, c)) < 1e-8);
    }
  }
  return true;
}

// The implicit method with another transfer, an empty band, and unusable input: one error and
// an empty output; empty input: an empty output and no message.
bool TestBadInput()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkLaplaceBeltramiSpectralFilter> filter;
  filter->SetMethodToImplicit();
  RunObserved(filter, MakeSphereCloud(500), observer);
  LB_CHECK(observer->GetError() &&
    observer->GetErrorMessage().find("Implicit method computes the heat flow only") !=
      std::string::npos);
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);

  filter->SetMethodToSpectral();
  filter->SetTransferToBandGain();
  filter->SetBandLow(100.0);
  filter->SetBandHigh(50.0);
  filter->SetNumberOfBases(10);
  RunObserved(filter, MakeSphereCloud(500), observer);
  LB_CHECK(
    observer->GetError() && observer->GetErrorMessage().find("is empty") != std::string::npos);
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);

  vtkNew<vtkLaplaceBeltramiSpectralFilter> plain;
  RunObserved(plain, MakeCloud({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }), observer);
  LB_CHECK(observer->GetError() && plain->GetOutput()->GetNumberOfPoints() == 0);
  vtkNew<vtkPolyData> empty;
  RunObserved(plain, empty, observer);
  LB_CHECK(!observer->GetError() && !observer->GetWarning());
  return true;
}
}

int TestLaplaceBeltramiSpectralFilter(int, char*[])
{
  const bool ok = TestDefaults() && TestHeatOnSphere() && TestReusesEigenpairs() && TestBadInput();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
