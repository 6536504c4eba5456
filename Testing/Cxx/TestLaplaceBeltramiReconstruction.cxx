// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiReconstruction.h"

#include "TestLaplaceBeltramiCloud.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <iostream>

namespace
{
// All bases: the reconstruction is the input (see Core.Reconstruction.AllBasesReproduceTheInput).
bool TestAllBases()
{
  auto cloud = MakeSphereCloud(200);
  vtkNew<vtkLaplaceBeltramiReconstruction> filter;
  LB_CHECK(filter->GetNumberOfBases() == 50);
  filter->SetNumberOfBases(200);
  filter->SetInputData(cloud);
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Tag");
  filter->Update();
  vtkPointSet* out = filter->GetOutput();
  vtkDataArray* error = out->GetPointData()->GetArray("ReconstructionError");
  vtkDataArray* tag = out->GetPointData()->GetArray("Tag_Reconstruction");
  LB_CHECK(error && tag && out->GetPointData()->GetArray("Tag"));
  for (vtkIdType i = 0; i < 200; ++i)
  {
    LB_CHECK(error->GetComponent(i, 0) < 1e-9);
    LB_CHECK(std::abs(tag->GetComponent(i, 0) - i) < 1e-8 * 200);
  }
  return true;
}

// Reusing the eigenvectors of an upstream filter gives the same result as computing them.
bool TestReusesEigenvectors()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(MakeSphereCloud(2000));
  eigen->SetNumberOfEigenpairs(10);
  vtkNew<vtkLaplaceBeltramiReconstruction> chained, direct;
  chained->SetNumberOfBases(10);
  direct->SetNumberOfBases(10);
  chained->SetInputConnection(eigen->GetOutputPort());
  direct->SetInputData(MakeSphereCloud(2000));
  chained->Update();
  direct->Update();
  vtkDataArray* a = chained->GetOutput()->GetPointData()->GetArray("ReconstructionError");
  vtkDataArray* b = direct->GetOutput()->GetPointData()->GetArray("ReconstructionError");
  for (vtkIdType i = 0; i < 2000; ++i)
  {
    LB_CHECK(std::abs(a->GetComponent(i, 0) - b->GetComponent(i, 0)) < 1e-8);
  }
  return true;
}
}

int TestLaplaceBeltramiReconstruction(int, char*[])
{
  const bool ok = TestAllBases() && TestReusesEigenvectors();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
