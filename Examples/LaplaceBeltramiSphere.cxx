// SPDX-License-Identifier: BSD-3-Clause
// A C++ pipeline: a point cloud on the unit sphere -> vtkLaplaceBeltramiEigenvectors (which
// estimates normals and AVD area elements itself) -> eigenvalues printed against l(l+1), and the
// result written as a .vtp file.
//
// usage: LaplaceBeltramiSphere [output.vtp] [number of points]
#include "vtkLaplaceBeltramiEigenvectors.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char* argv[])
{
  const vtkIdType n = argc > 2 ? std::atol(argv[2]) : 8000;

  // Fibonacci-spiral points: a near-uniform sampling of the unit sphere.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / static_cast<double>(n);
    const double r = std::sqrt(1.0 - z * z);
    points->InsertNextPoint(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);

  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(cloud);
  eigen->SetNumberOfEigenpairs(36);
  eigen->Update();

  vtkDataArray* values = eigen->GetOutput()->GetFieldData()->GetArray("Eigenvalues");
  if (!values)
  {
    std::fprintf(stderr, "no eigenvalues were computed\n");
    return EXIT_FAILURE;
  }
  std::printf("  k   l   eigenvalue   l(l+1)   error\n");
  double worst = 0.0;
  for (vtkIdType k = 0; k < values->GetNumberOfTuples(); ++k)
  {
    const int l = static_cast<int>(std::floor(std::sqrt(static_cast<double>(k))));
    const double exact = l * (l + 1.0);
    const double value = values->GetComponent(k, 0);
    const double error = k > 0 ? value / exact - 1.0 : value;
    worst = k > 0 ? std::max(worst, std::abs(error)) : worst;
    std::printf("%3d %3d %12.6f %8.1f %+8.3f%s\n", static_cast<int>(k), l, value, exact,
      k > 0 ? 100.0 * error : error, k > 0 ? " %" : "");
  }
  std::printf("largest relative error for l = 1..5: %.3f %%\n", 100.0 * worst);

  if (argc > 1)
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(argv[1]);
    writer->SetDataModeToBinary(); // this VTK build cannot read back appended-data files
    writer->SetInputConnection(eigen->GetOutputPort());
    if (writer->Write() != 1)
    {
      return EXIT_FAILURE;
    }
  }
  // Accuracy checks belong to the tests; this example fails only when something is broken.
  return worst < 0.05 ? EXIT_SUCCESS : EXIT_FAILURE;
}
