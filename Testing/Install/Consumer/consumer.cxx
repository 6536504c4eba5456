// SPDX-License-Identifier: BSD-3-Clause
// Built against an installed LaplaceBeltrami: the first 9 eigenvalues of 3000 Fibonacci points on
// the unit sphere, which must be l(l+1) = 0, 2 (x3), 6 (x5) within 5 % (the Python plugin test
// uses the same bound for this cloud; the finite-volume error here is about 0.3 %).
#include "vtkLaplaceBeltramiEigenvectors.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdio>

int main()
{
  const int n = 3000;
  const double pi = 3.14159265358979323846;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = pi * (3.0 - std::sqrt(5.0)) * i;
    points->InsertNextPoint(r * std::cos(phi), r * std::sin(phi), z);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(cloud);
  eigen->SetNumberOfEigenpairs(9);
  eigen->Update();
  vtkDataArray* values = eigen->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  if (!values || values->GetNumberOfTuples() != 9)
  {
    std::printf("FAIL: no 9 eigenvalues\n");
    return 1;
  }
  const double exact[9] = { 0, 2, 2, 2, 6, 6, 6, 6, 6 };
  int failures = std::fabs(values->GetComponent(0, 0)) < 1e-6 ? 0 : 1;
  for (int j = 1; j < 9; ++j)
  {
    const double error = std::fabs(values->GetComponent(j, 0) / exact[j] - 1.0);
    std::printf("eigenvalue %d: %.6f (exact %g, error %.3f %%)\n", j, values->GetComponent(j, 0),
      exact[j], 100.0 * error);
    failures += error < 0.05 ? 0 : 1;
  }
  std::printf("%s\n", failures ? "FAIL" : "PASS");
  return failures ? 1 : 0;
}
