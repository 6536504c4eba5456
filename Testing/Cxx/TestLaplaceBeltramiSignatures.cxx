// SPDX-License-Identifier: BSD-3-Clause
// vtkLaplaceBeltramiSignatures: defaults, array shapes and field data, the scale law and rigid
// motions through the filter, reuse of upstream eigenpairs, bad settings. The asymptotics and
// the isometry are checked in Core.Signatures.*.
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiSignatures.h"

#include "TestLaplaceBeltramiInputs.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>

namespace
{
// An ellipsoid (semi-axes 1, 0.8, 0.6: simple eigenvalues) of Fibonacci points, scaled by
// `scale`, turned by `angle` about the axis (1, 2, -0.5) and moved by `shift`.
vtkSmartPointer<vtkPolyData> Ellipsoid(vtkIdType n, double scale, double angle, double shift)
{
  auto cloud = MakeSphereCloud(n);
  double axis[3] = { 1.0, 2.0, -0.5 };
  const double length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& a : axis)
  {
    a /= length;
  }
  const double c = std::cos(angle), s = std::sin(angle);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    cloud->GetPoint(i, p);
    p[0] *= scale;
    p[1] *= 0.8 * scale;
    p[2] *= 0.6 * scale;
    // Rodrigues: p c + (k x p) s + k (k . p) (1 - c)
    const double dot = axis[0] * p[0] + axis[1] * p[1] + axis[2] * p[2];
    const double cross[3] = { axis[1] * p[2] - axis[2] * p[1], axis[2] * p[0] - axis[0] * p[2],
      axis[0] * p[1] - axis[1] * p[0] };
    double q[3];
    for (int k = 0; k < 3; ++k)
    {
      q[k] = p[k] * c + cross[k] * s + axis[k] * dot * (1.0 - c) + shift;
    }
    cloud->GetPoints()->SetPoint(i, q);
  }
  return cloud;
}

vtkSmartPointer<vtkPointSet> Signatures(vtkPolyData* cloud)
{
  vtkNew<vtkLaplaceBeltramiSignatures> filter;
  filter->SetInputData(cloud);
  filter->SetNumberOfEigenpairs(30);
  filter->SetNumberOfTimes(6);
  filter->SetNumberOfEnergies(40);
  filter->SetNumberOfGPSComponents(8);
  filter->Update();
  return filter->GetOutput();
}

// Largest |a * factor - b| over the largest |b|, over all components (|.| of GPS: signs).
double Difference(vtkDataArray* a, vtkDataArray* b, double factor, bool absolute)
{
  double worst = 0.0, scale = 0.0;
  for (vtkIdType i = 0; i < b->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < b->GetNumberOfComponents(); ++c)
    {
      double x = a->GetComponent(i, c) * factor, y = b->GetComponent(i, c);
      if (absolute)
      {
        x = std::abs(x);
        y = std::abs(y);
      }
      worst = std::max(worst, std::abs(x - y));
      scale = std::max(scale, std::abs(y));
    }
  }
  return worst / scale;
}

bool TestDefaults()
{
  vtkNew<vtkLaplaceBeltramiSignatures> filter;
  LB_CHECK(filter->GetNumberOfEigenpairs() == 100 && filter->GetNumberOfTimes() == 16);
  LB_CHECK(filter->GetMinimumTime() == 0.0 && filter->GetMaximumTime() == 0.0);
  LB_CHECK(filter->GetNumberOfEnergies() == 100 && filter->GetNumberOfGPSComponents() == 20);
  filter->SetNumberOfEigenpairs(1);
  LB_CHECK(filter->GetNumberOfEigenpairs() == 2);
  return true;
}

// Rigid motion: the same arrays to 1e-8 (Core.Signatures.RigidMotionAndScale); scale by 3: the
// scale law of the class description, times x 9 and energies - 2 ln 3.
bool TestInvariance()
{
  auto a = Signatures(Ellipsoid(2000, 1.0, 0.0, 0.0));
  auto b = Signatures(Ellipsoid(2000, 1.0, 0.7, 4.0));
  auto c = Signatures(Ellipsoid(2000, 3.0, 0.0, 0.0));
  for (const char* name : { "HeatKernelSignature", "WaveKernelSignature", "GlobalPointSignature" })
  {
    vtkDataArray* x = a->GetPointData()->GetArray(name);
    vtkDataArray* y = b->GetPointData()->GetArray(name);
    vtkDataArray* z = c->GetPointData()->GetArray(name);
    LB_CHECK(x && y && z && x->GetNumberOfTuples() == 2000);
    const bool gps = std::string(name) == "GlobalPointSignature";
    const double rigid = Difference(y, x, 1.0, gps);
    const double scale = Difference(z, x, gps ? 1.0 : 9.0, gps);
    std::cout << name << ": rigid motion " << rigid << ", scale 3 " << scale << "\n";
    LB_CHECK(rigid < 1e-8 && scale < 1e-8);
  }
  LB_CHECK(a->GetPointData()->GetArray("HeatKernelSignature")->GetNumberOfComponents() == 6);
  LB_CHECK(a->GetPointData()->GetArray("WaveKernelSignature")->GetNumberOfComponents() == 40);
  LB_CHECK(a->GetPointData()->GetArray("GlobalPointSignature")->GetNumberOfComponents() == 8);
  vtkDataArray* ta = a->GetFieldData()->GetArray("HeatKernelTimes");
  vtkDataArray* tc = c->GetFieldData()->GetArray("HeatKernelTimes");
  vtkDataArray* ea = a->GetFieldData()->GetArray("WaveKernelEnergies");
  vtkDataArray* ec = c->GetFieldData()->GetArray("WaveKernelEnergies");
  LB_CHECK(ta && tc && ea && ec && ta->GetNumberOfTuples() == 6 && ea->GetNumberOfTuples() == 40);
  LB_CHECK(std::abs(tc->GetComponent(0, 0) / (9.0 * ta->GetComponent(0, 0)) - 1.0) < 1e-8);
  LB_CHECK(std::abs(ec->GetComponent(0, 0) + 2.0 * std::log(3.0) - ea->GetComponent(0, 0)) < 1e-8);
  LB_CHECK(PassesThrough(MakeSphereCloud(2000), a, true));
  return true;
}

// Eigenpairs from an upstream filter give the same signatures as computing them.
bool TestReusesEigenpairs()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(MakeSphereCloud(1500));
  eigen->SetNumberOfEigenpairs(25);
  vtkNew<vtkLaplaceBeltramiSignatures> chained, direct;
  chained->SetNumberOfEigenpairs(25);
  direct->SetNumberOfEigenpairs(25);
  chained->SetInputConnection(eigen->GetOutputPort());
  direct->SetInputData(MakeSphereCloud(1500));
  chained->Update();
  direct->Update();
  vtkDataArray* a = chained->GetOutput()->GetPointData()->GetArray("HeatKernelSignature");
  vtkDataArray* b = direct->GetOutput()->GetPointData()->GetArray("HeatKernelSignature");
  LB_CHECK(a && b && Difference(a, b, 1.0, false) < 1e-9);
  return true;
}

bool TestBadSettings()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkLaplaceBeltramiSignatures> filter;
  filter->SetNumberOfEigenpairs(10);
  filter->SetMinimumTime(2.0);
  filter->SetMaximumTime(1.0);
  RunObserved(filter, MakeSphereCloud(500), observer);
  LB_CHECK(observer->GetError() &&
    observer->GetErrorMessage().find("MinimumTime must not exceed") != std::string::npos);
  LB_CHECK(filter->GetOutput()->GetNumberOfPoints() == 0);
  vtkNew<vtkPolyData> empty;
  RunObserved(filter, empty, observer);
  LB_CHECK(!observer->GetError() && !observer->GetWarning());
  return true;
}
}

int TestLaplaceBeltramiSignatures(int, char*[])
{
  const bool ok = TestDefaults() && TestInvariance() && TestReusesEigenpairs() && TestBadSettings();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
