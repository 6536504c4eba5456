// SPDX-License-Identifier: BSD-3-Clause
// BoundaryCondition (vtkLaplaceBeltramiSpectralAlgorithm) through the filters: the Dirichlet
// eigenvectors are 0 on the BoundaryPoints, no eigenvalue is zero on a surface with a boundary,
// a closed surface keeps its zero with a warning, the setting is recorded and decides whether an
// input eigenbasis is reused, and Reconstruction and the implicit heat flow refuse it.
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiReconstruction.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "TestLaplaceBeltramiCloud.h"
#include "TestLaplaceBeltramiInputs.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace
{
// n i.i.d. points in the unit disk and a rim on the unit circle at their mean spacing.
vtkSmartPointer<vtkPolyData> MakeDiskCloud(int n)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < n; ++i)
  {
    const double r = std::sqrt(u(rng)), phi = 2.0 * M_PI * u(rng);
    points.push_back({ r * std::cos(phi), r * std::sin(phi), 0.0 });
  }
  const int rim = static_cast<int>(std::lround(2.0 * M_PI / std::sqrt(M_PI / n)));
  for (int j = 0; j < rim; ++j)
  {
    const double phi = 2.0 * M_PI * j / rim;
    points.push_back({ std::cos(phi), std::sin(phi), 0.0 });
  }
  return MakeCloud(points);
}

std::string Recorded(vtkPointSet* out)
{
  vtkAbstractArray* a = out->GetFieldData()->GetAbstractArray("BoundaryCondition");
  return a ? a->GetVariantValue(0).ToString() : std::string();
}

bool TestDefaultsAndClamp()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  LB_CHECK(filter->GetBoundaryCondition() == vtkLaplaceBeltramiEigenvectors::Neumann);
  filter->SetBoundaryCondition(7);
  LB_CHECK(filter->GetBoundaryCondition() == vtkLaplaceBeltramiEigenvectors::Dirichlet);
  filter->SetBoundaryConditionToNeumann();
  LB_CHECK(std::string(filter->GetBoundaryConditionAsString()) == "Neumann");
  return true;
}

// Both operators: every eigenvector is 0 on every boundary point, the first eigenvalue is far
// from 0 (the disk's lowest Dirichlet eigenvalue is j_01^2 = 5.78; 1 is below any discretisation
// of it and far above round-off), and the setting is recorded.
bool TestDirichletDisk(int operatorType)
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  filter->SetOperatorType(operatorType);
  filter->SetBoundaryConditionToDirichlet();
  filter->SetNumberOfEigenpairs(8);
  filter->SetInputData(MakeDiskCloud(1500));
  filter->Update();
  vtkPointSet* out = filter->GetOutput();
  vtkDataArray* boundary = out->GetPointData()->GetArray("BoundaryPoints");
  vtkDataArray* values = out->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(boundary && values && values->GetNumberOfTuples() == 8);
  LB_CHECK(values->GetComponent(0, 0) > 1.0);
  LB_CHECK(Recorded(out) == "Dirichlet");
  vtkIdType flagged = 0;
  for (int k = 0; k < 8; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    vtkDataArray* h = out->GetPointData()->GetArray(name);
    LB_CHECK(h);
    double interior = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      if (boundary->GetComponent(i, 0) != 0.0)
      {
        LB_CHECK(h->GetComponent(i, 0) == 0.0);
        flagged += k == 0 ? 1 : 0;
      }
      else
      {
        interior = std::max(interior, std::abs(h->GetComponent(i, 0)));
      }
    }
    LB_CHECK(interior > 0.0);
  }
  LB_CHECK(flagged >= 137); // the rim's 137 points at least (points next to it may be flagged too)
  return true;
}

// The heat kernel on the input's AreaElement needs no cells for its operator; under Dirichlet
// the cells are built for the boundary flags all the same, and the input's areas stay the mass.
bool TestHeatKernelOnGivenAreas()
{
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputData(MakeDiskCloud(1500));
  areas->Update();
  vtkNew<vtkPolyData> withAreas;
  withAreas->ShallowCopy(areas->GetOutput());
  withAreas->GetPointData()->RemoveArray("BoundaryPoints");
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  filter->SetOperatorTypeToHeatKernel();
  filter->SetBoundaryConditionToDirichlet();
  filter->SetNumberOfEigenpairs(4);
  filter->SetInputData(withAreas);
  filter->Update();
  vtkPointSet* out = filter->GetOutput();
  vtkDataArray* boundary = out->GetPointData()->GetArray("BoundaryPoints");
  vtkDataArray* h = out->GetPointData()->GetArray("Eigenvector_003");
  vtkDataArray* values = out->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(boundary && h && values && values->GetComponent(0, 0) > 1.0);
  vtkDataArray* given = withAreas->GetPointData()->GetArray("AreaElement");
  vtkDataArray* used = out->GetPointData()->GetArray("AreaElement");
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    LB_CHECK(boundary->GetComponent(i, 0) == 0.0 || h->GetComponent(i, 0) == 0.0);
    LB_CHECK(used->GetComponent(i, 0) == given->GetComponent(i, 0));
  }
  return true;
}

// A closed sphere has no boundary point: its zero stays, with a warning saying so.
bool TestClosedSurfaceWarns()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  filter->SetBoundaryConditionToDirichlet();
  filter->SetNumberOfEigenpairs(4);
  RunObserved(filter, MakeSphereCloud(1000), observer);
  LB_CHECK(!observer->GetError());
  LB_CHECK(observer->GetWarning() &&
    observer->GetWarningMessage().find("no boundary points") != std::string::npos);
  vtkDataArray* values = filter->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  LB_CHECK(values && std::abs(values->GetComponent(0, 0)) < 1e-8 * values->GetComponent(1, 0));
  return true;
}

// A Neumann basis upstream is not the Dirichlet filter's: it is computed again, with a warning
// naming the setting; a Dirichlet basis upstream is reused by a Dirichlet filter, silently.
bool TestReuse()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> neumann;
  neumann->SetNumberOfEigenpairs(10);
  neumann->SetInputData(MakeDiskCloud(1500));
  neumann->Update();
  LB_CHECK(Recorded(neumann->GetOutput()) == "Neumann");
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkLaplaceBeltramiSignatures> signatures;
  signatures->SetBoundaryConditionToDirichlet();
  signatures->SetNumberOfEigenpairs(10);
  RunObserved(signatures, neumann->GetOutput(), observer);
  LB_CHECK(!observer->GetError());
  LB_CHECK(observer->GetWarning() &&
    observer->GetWarningMessage().find("BoundaryCondition Neumann") != std::string::npos);
  LB_CHECK(Recorded(signatures->GetOutput()) == "Dirichlet");

  vtkNew<vtkLaplaceBeltramiEigenvectors> dirichlet;
  dirichlet->SetBoundaryConditionToDirichlet();
  dirichlet->SetNumberOfEigenpairs(10);
  dirichlet->SetInputData(MakeDiskCloud(1500));
  dirichlet->Update();
  RunObserved(signatures, dirichlet->GetOutput(), observer);
  LB_CHECK(!observer->GetError() && !observer->GetWarning());
  // and the Neumann filter does not take the Dirichlet basis
  signatures->SetBoundaryConditionToNeumann();
  RunObserved(signatures, dirichlet->GetOutput(), observer);
  LB_CHECK(observer->GetWarning() &&
    observer->GetWarningMessage().find("BoundaryCondition Dirichlet") != std::string::npos);
  return true;
}

bool TestRefusals()
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkLaplaceBeltramiReconstruction> reconstruction;
  reconstruction->SetBoundaryConditionToDirichlet();
  reconstruction->SetNumberOfBases(10);
  RunObserved(reconstruction, MakeDiskCloud(500), observer);
  LB_CHECK(observer->GetError() &&
    observer->GetErrorMessage().find("BoundaryCondition is Dirichlet") != std::string::npos);
  LB_CHECK(reconstruction->GetOutput()->GetNumberOfPoints() == 0);

  vtkNew<vtkLaplaceBeltramiSpectralFilter> implicit;
  implicit->SetBoundaryConditionToDirichlet();
  implicit->SetMethodToImplicit();
  implicit->SetTransferToHeat();
  RunObserved(implicit, MakeDiskCloud(500), observer);
  LB_CHECK(observer->GetError() &&
    observer->GetErrorMessage().find("cannot honour BoundaryCondition Dirichlet") !=
      std::string::npos);
  LB_CHECK(implicit->GetOutput()->GetNumberOfPoints() == 0);
  return true;
}
}

int TestLaplaceBeltramiBoundaryCondition(int, char*[])
{
  const bool ok = TestDefaultsAndClamp() &&
    TestDirichletDisk(vtkLaplaceBeltramiEigenvectors::FiniteVolume) &&
    TestDirichletDisk(vtkLaplaceBeltramiEigenvectors::HeatKernel) && TestHeatKernelOnGivenAreas() &&
    TestClosedSurfaceWarns() &&
    TestReuse() && TestRefusals();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
