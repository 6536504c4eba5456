// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiReconstruction.h"

#include "TestLaplaceBeltramiCloud.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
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

// With spectrum slicing (49 bases = the complete clusters l = 0..6 of the sphere, in slices of 16
// that cut them): the reconstruction from a basis computed inside the filter (no Eigenvector_
// arrays on its input) equals the one from the arrays of vtkLaplaceBeltramiEigenvectors (the same
// computation: 1e-12 of the unit radius), and equals the single-shift one to 1e-7: the projector
// on a complete cluster is unique, and its error is bounded by Davis-Kahan, residual over gap:
// 1e-10 theta / (0.25 theta) (theta_6 - theta_7 = 1/42 - 1/56 relative to 1/42) = 4e-10 per
// vector, times sqrt(49) vectors and |x|_A = sqrt(4 pi / 3) ~ 2 for each coordinate: 6e-9.
bool TestSlicedComputedBasisEqualsStored()
{
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputData(MakeSphereCloud(2000));
  eigen->SetNumberOfEigenpairs(49);
  eigen->SetPairsPerSlice(16);
  vtkNew<vtkLaplaceBeltramiReconstruction> chained, computed, single;
  for (vtkLaplaceBeltramiReconstruction* f : { chained.Get(), computed.Get(), single.Get() })
  {
    f->SetNumberOfBases(49);
    f->SetPairsPerSlice(16);
  }
  single->SetPairsPerSlice(0);
  LB_CHECK(computed->GetPairsPerSlice() == 16);
  chained->SetInputConnection(eigen->GetOutputPort());
  computed->SetInputData(MakeSphereCloud(2000));
  single->SetInputData(MakeSphereCloud(2000));
  chained->Update();
  computed->Update();
  single->Update();
  LB_CHECK(!computed->GetOutput()->GetPointData()->GetArray("Eigenvector_000"));
  double stored = 0.0, shift = 0.0;
  for (vtkIdType i = 0; i < 2000; ++i)
  {
    double a[3], b[3], c[3];
    chained->GetOutput()->GetPoint(i, a);
    computed->GetOutput()->GetPoint(i, b);
    single->GetOutput()->GetPoint(i, c);
    for (int d = 0; d < 3; ++d)
    {
      stored = std::max(stored, std::abs(a[d] - b[d]));
      shift = std::max(shift, std::abs(c[d] - b[d]));
    }
  }
  LB_CHECK(stored < 1e-12);
  LB_CHECK(shift < 1e-7);
  return true;
}
}

int TestLaplaceBeltramiReconstruction(int, char*[])
{
  const bool ok = TestAllBases() && TestReusesEigenvectors() && TestSlicedComputedBasisEqualsStored();
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
