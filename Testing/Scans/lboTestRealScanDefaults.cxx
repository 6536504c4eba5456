// SPDX-License-Identifier: BSD-3-Clause
// Real scanned meshes through the filters with every setting at its default, as a user who loads
// a scan and presses Apply gets them: vtkLaplaceBeltramiEigenvectors on the mesh's vertices (a
// cloud of points and nothing else), only NumberOfEigenpairs set. Its AreaElement, Normals and
// Eigenvalues are held against the mesh: its area, the spectrum of its cotan Laplacian with lumped
// mass (k = 1..10) and its vertex normals (Testing/Core/lboTestScans.h, on the mesh's largest
// connected piece).
//
// Bounds: the accuracy the project asks of its defaults on real scans (issue 25): the total area
// within 0.5 % of the mesh's, eigenvalues 1..10 within 1 % on average, at most 0.5 % flipped
// normals. The mesh is a reference where its own error is small: the bunny (its 1839 vertices)
// and the dragon's vrip reconstruction and its 100k decimation (0.26 % below the original's
// area); the coarser decimations are not (Testing/Report measures them). CheckDefaults can also
// take a random share of a mesh's vertices (irregular sampling of a real surface), against the
// whole mesh; those cases do not meet the bounds yet (README, the Adaptive placement) and are
// measured by lboPlacementReport --dragon, not tested.
#include "lboEigensolver.h"
#include "lboTestScans.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>

using namespace lbo;

namespace
{
constexpr Index Pairs = 11; // the constant mode and k = 1..10

Eigen::VectorXd MeshSpectrum(const scans::Reference& reference)
{
  EigenOptions options;
  options.NumberOfEigenpairs = Pairs;
  const EigenResult r = SmallestEigenpairs(reference.Stiffness,
    Eigen::Map<const Eigen::VectorXd>(reference.Mass.data(), reference.Stiffness.rows()), options);
  EXPECT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  return r.Values;
}

// A share of the mesh's vertices (drawn with `seed`; all of them at 1) through the Eigenvectors
// filter at its defaults, against the whole mesh.
void CheckDefaults(const std::string& name, double share = 1.0, unsigned seed = 0)
{
  scans::Mesh mesh;
  if (!scans::ReadMesh(scans::Directory() + "/" + name, mesh))
  {
    GTEST_SKIP() << name << " is not in " << scans::Directory() << " (run .ci/fetch-scans)";
  }
  std::vector<Index> ids(static_cast<std::size_t>(mesh.P.cols()));
  std::iota(ids.begin(), ids.end(), Index(0));
  if (share < 1.0)
  {
    std::mt19937_64 rng(seed);
    std::shuffle(ids.begin(), ids.end(), rng);
    ids.resize(static_cast<std::size_t>(share * static_cast<double>(ids.size())));
    std::sort(ids.begin(), ids.end());
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Index i : ids)
  {
    points->InsertNextPoint(mesh.P(0, i), mesh.P(1, i), mesh.P(2, i));
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkLaplaceBeltramiEigenvectors> filter;
  filter->SetNumberOfEigenpairs(Pairs);
  filter->SetInputData(cloud);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
  vtkDataArray* normals = out->GetPointData()->GetArray("Normals");
  vtkDataArray* values = out->GetFieldData()->GetArray("Eigenvalues");
  ASSERT_TRUE(area && normals && values && values->GetNumberOfTuples() == Pairs);

  const scans::Reference reference = scans::MeshReference(mesh);
  const Eigen::VectorXd exact = MeshSpectrum(reference);
  ASSERT_EQ(exact.size(), Pairs);
  double total = 0.0;
  for (vtkIdType i = 0; i < area->GetNumberOfTuples(); ++i)
  {
    total += area->GetComponent(i, 0);
  }
  double meanError = 0.0, maxError = 0.0;
  for (Index k = 1; k < Pairs; ++k)
  {
    const double e = std::abs(values->GetComponent(k, 0) / exact[k] - 1.0);
    meanError += e / static_cast<double>(Pairs - 1);
    maxError = std::max(maxError, e);
  }
  Normals estimated(3, static_cast<Index>(ids.size())), expected(3, static_cast<Index>(ids.size()));
  for (std::size_t j = 0; j < ids.size(); ++j)
  {
    const Index row = static_cast<Index>(j);
    for (int c = 0; c < 3; ++c)
    {
      estimated(c, row) = normals->GetComponent(static_cast<vtkIdType>(j), c);
    }
    expected.col(row) = reference.VertexNormals.col(ids[j]);
  }
  const double flipped = scans::FlippedFraction(estimated, expected);
  const double areaError = total / reference.Area - 1.0;
  std::printf("%s, %.0f %% of its %ld vertices at the defaults (%s): area %+.3f %%, eigenvalues "
              "1..10 mean %.3f %% max %.3f %%, flipped normals %.3f %%\n",
    name.c_str(), 100.0 * share, static_cast<long>(mesh.P.cols()),
    filter->GetAreaMethodInUseAsString(), 100.0 * areaError, 100.0 * meanError, 100.0 * maxError,
    100.0 * flipped);
  EXPECT_LE(std::abs(areaError), 0.005);
  EXPECT_LE(meanError, 0.01);
  EXPECT_LE(flipped, 0.005);
}
}

TEST(RealScansDefaults, Bunny)
{
  CheckDefaults("bunny_1k8.ply");
}

TEST(RealScansDefaults, Dragon100k)
{
  CheckDefaults("dragon_100k.ply");
}

TEST(RealScansDefaults, Dragon437k)
{
  CheckDefaults("dragon_437k.ply");
}
