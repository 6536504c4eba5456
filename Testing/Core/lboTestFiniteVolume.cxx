// SPDX-License-Identifier: BSD-3-Clause
// The finite-volume operator on the local cells, against analytic spectra.
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace lbo;

namespace
{
struct Operator
{
  Cells Cell;
  SparseMatrix S;
};

Operator Build(const Points& p, bool trueSphereNormals = false)
{
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true;
  Operator op;
  op.Cell = cloud.ComputeCells(trueSphereNormals ? shapes::SphereNormals(p) : cloud.ComputeNormals(), options);
  op.S = cloud.FiniteVolumeStiffness(op.Cell);
  return op;
}

EigenResult Spectrum(const Operator& op, Index nev)
{
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  return SmallestEigenpairs(op.S, Eigen::Map<const Eigen::VectorXd>(op.Cell.Area.data(), op.S.rows()), options);
}
}

// S is a symmetric M-matrix with zero row sums; each row holds p and its Voronoi neighbours. A
// planar Delaunay graph has average degree below 6, so with the diagonal about 7 entries per row;
// the symmetrisation can add a few pairs that only one of the two cells sees.
TEST(FiniteVolume, SymmetricMMatrixWithZeroRowSums)
{
  const Operator op = Build(shapes::RandomSphere(3000, 4));
  const SparseMatrix t = op.S.transpose();
  EXPECT_EQ((op.S - t).norm(), 0.0);
  for (int k = 0; k < op.S.outerSize(); ++k)
  {
    double sum = 0.0, diagonal = 0.0;
    for (SparseMatrix::InnerIterator it(op.S, k); it; ++it)
    {
      sum += it.value();
      if (it.row() == it.col())
      {
        diagonal = it.value();
      }
      else
      {
        EXPECT_LT(it.value(), 0.0);
      }
    }
    EXPECT_GT(diagonal, 0.0);
    EXPECT_LE(std::abs(sum), 1e-12 * diagonal);
  }
  EXPECT_LT(static_cast<double>(op.S.nonZeros()) / 3000.0, 8.0);
}

// On a uniform sampling the scheme is second order: a mode of wavelength 2 pi / k sampled at
// spacing h is lowered by about k^2 h^2 / 12 relative (the error of the three-point second
// difference); twice that, lambda h^2 / 6, allows for the irregular cells of a curved sample.
TEST(FiniteVolume, UniformSphereEigenvalues)
{
  const Index n = 8000;
  const EigenResult r = Spectrum(Build(shapes::FibonacciSphere(n)), 36);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  const double h2 = 4.0 * M_PI / static_cast<double>(n);
  EXPECT_LT(std::abs(r.Values[0]), 1e-9);
  Index k = 1;
  for (int l = 1; l <= 5; ++l)
  {
    const double exact = l * (l + 1.0);
    for (int m = 0; m < 2 * l + 1; ++m, ++k)
    {
      EXPECT_NEAR(r.Values[k] / exact, 1.0, exact * h2 / 6.0) << "eigenvalue " << k << ", l = " << l;
    }
  }
}

// Second order on i.i.d. samples too: 4x the points, a quarter of h^2, so the error must fall
// clearly (at least 2.5x of the 4x expected, leaving room for the sampling noise of one seed).
TEST(FiniteVolume, ConvergesOnRandomSpheres)
{
  double previous = 0.0;
  for (const Index n : { 2000, 8000, 32000 })
  {
    const EigenResult r = Spectrum(Build(shapes::RandomSphere(n, 21)), 36);
    ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
    const double error = shapes::SphereEigenvalueErrors(r.Values).second; // the largest
    if (previous > 0.0)
    {
      EXPECT_LT(error, previous / 2.5) << n << " points";
    }
    previous = error;
  }
}

// On a grid of the unit square, the cells are squares (halves on the edges, quarters at the
// corners) and the couplings those of the five-point stencil with Neumann boundary, whose
// spectrum is known exactly: (4 / h^2)(sin^2(i pi h / 2) + sin^2(j pi h / 2)), i, j >= 0, which
// tends to pi^2 (i^2 + j^2).
TEST(FiniteVolume, SquareGridNeumannSpectrum)
{
  const Index n = 41;
  const double h = 1.0 / static_cast<double>(n - 1);
  const Operator op = Build(shapes::UnitSquareGrid(n));
  double total = 0.0;
  for (const double a : op.Cell.Area)
  {
    total += a;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  std::vector<double> exact;
  for (int i = 0; i < 8; ++i)
  {
    for (int j = 0; j < 8; ++j)
    {
      const double si = std::sin(i * M_PI * h / 2.0), sj = std::sin(j * M_PI * h / 2.0);
      exact.push_back(4.0 / (h * h) * (si * si + sj * sj));
    }
  }
  std::sort(exact.begin(), exact.end());
  const EigenResult r = Spectrum(op, 20);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  EXPECT_NEAR(r.Values[0], 0.0, 1e-9);
  for (Index k = 1; k < 20; ++k)
  {
    EXPECT_NEAR(r.Values[k] / exact[k], 1.0, 1e-9) << "eigenvalue " << k;
  }
}

// A strongly non-uniform sampling (density 1 + 4.5 (1 + z), ten times denser at one pole): the
// second-order bound lambda h^2 / 6 of the uniform test, with h^2 the area per point where the
// sampling is sparsest, 5.5 times the mean (4 pi / N).
TEST(FiniteVolume, NonUniformSphereEigenvalues)
{
  const Index n = 8000;
  const EigenResult r = Spectrum(Build(shapes::NonUniformSphere(n, 8)), 36);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  const double h2 = 5.5 * 4.0 * M_PI / static_cast<double>(n);
  Index k = 1;
  for (int l = 1; l <= 5; ++l)
  {
    const double exact = l * (l + 1.0);
    for (int m = 0; m < 2 * l + 1; ++m, ++k)
    {
      EXPECT_NEAR(r.Values[k] / exact, 1.0, exact * h2 / 6.0) << "eigenvalue " << k;
    }
  }
}

// Folding is an isometry: the spectrum of the folded square should be that of the flat one. Only
// the row of cells along the crease changes, a fraction h = 1/100 of the area, so a moderate fold
// (30 degrees) may move the eigenvalues by at most about h relative; at 120 degrees the
// anisotropic placement of AVD keeps the cells across the crease far better than the plain
// projection of PBMH (the paper's Figs. 8-9).
TEST(FiniteVolume, FoldedSquareIsometry)
{
  const Index n = 101;
  const double h = 1.0 / static_cast<double>(n - 1);
  const auto drift = [&](double degrees, AreaMethod method) {
    std::vector<Eigen::VectorXd> values;
    for (const double angle : { 0.0, degrees })
    {
      const Points p = shapes::FoldedSquare(n, angle * M_PI / 180.0);
      const Cloud cloud(p, 20);
      CellOptions options;
      options.Method = method;
      options.Couplings = true;
      Operator op;
      op.Cell = cloud.ComputeCells(cloud.ComputeNormals(), options);
      op.S = cloud.FiniteVolumeStiffness(op.Cell);
      values.push_back(Spectrum(op, 11).Values);
    }
    double worst = 0.0;
    for (Index k = 1; k < 11; ++k)
    {
      worst = std::max(worst, std::abs(values[1][k] / values[0][k] - 1.0));
    }
    return worst;
  };
  EXPECT_LT(drift(30.0, AreaMethod::AVD), h);
  EXPECT_LT(drift(120.0, AreaMethod::AVD), drift(120.0, AreaMethod::PBMH) / 2.0);
}

// Free rims sampled with no row on them (issue 29): sunflower spirals of the annulus 1/2 <= r <= 1
// (a concave inner rim) and of the disk, first seven non-zero Neumann eigenvalues against the
// analytic ones, at the filters' default placement. The interior is second order, lambda h^2 / 6
// as above (at most 0.12 % for lambda_7 at 9k points, 0.3 % at 4k); the rest is the rim's first
// order error, the cells ending within a fraction of h of the true rim. The target bounds
// the sum: every one within 0.6 %, as close as the disk's own were (the spiral's rim samples,
// half a spacing deep where it meets the rim between two of them, left the annulus 2.1 % off).
TEST(FiniteVolume, SunflowerRimsNeumannSpectrum)
{
  const auto largest = [](const Points& p, const double* exact) {
    const Cloud cloud(p, 20);
    CellOptions options;
    options.Method = AreaMethod::Adaptive;
    options.Couplings = true;
    Operator op;
    op.Cell = cloud.ComputeCells(cloud.ComputeNormals(), options);
    op.S = cloud.FiniteVolumeStiffness(op.Cell);
    const EigenResult r = Spectrum(op, 8);
    EXPECT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
    double worst = 0.0;
    for (Index k = 1; k <= 7; ++k)
    {
      worst = std::max(worst, std::abs(r.Values[k] / exact[k - 1] - 1.0));
    }
    return worst;
  };
  for (const Index n : { 4000, 9000 })
  {
    EXPECT_LT(largest(shapes::SunflowerAnnulus(n, 0.5), shapes::HalfAnnulusNeumann), 0.006)
      << "annulus, " << n << " points";
    EXPECT_LT(largest(shapes::SunflowerAnnulus(n, 0.0), shapes::DiskNeumann), 0.006)
      << "disk, " << n << " points";
  }
}
