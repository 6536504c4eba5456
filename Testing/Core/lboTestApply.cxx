// SPDX-License-Identifier: BSD-3-Clause
// Delta f pointwise (the paper's Table 1) and spectral reconstruction (Eq. 18).
#include "lboApply.h"
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <gtest/gtest.h>

using namespace lbo;

namespace
{
// Relative A-weighted L2 error of the columns of `computed` against `exact`.
Eigen::VectorXd RelativeL2(const Eigen::MatrixXd& computed, const Eigen::MatrixXd& exact, const std::vector<double>& area)
{
  const Eigen::Map<const Eigen::VectorXd> a(area.data(), static_cast<Index>(area.size()));
  Eigen::VectorXd out(exact.cols());
  for (Index c = 0; c < exact.cols(); ++c)
  {
    const Eigen::VectorXd e = computed.col(c) - exact.col(c);
    out[c] = std::sqrt(e.dot(a.asDiagonal() * e) / exact.col(c).dot(a.asDiagonal() * exact.col(c)));
  }
  return out;
}
}

// f = x and f = x^2 on the unit sphere: Delta x = -2x is the l = 1 harmonic, Delta x^2 = 2 - 6x^2 =
// -6 (x^2 - 1/3) the l = 2 one. The smoothed finite-volume result carries two errors: the
// Gaussian average of width t_s = h^2 damps a degree-l harmonic as the heat flow does, by
// 1 - exp(-lambda t_s) ~ lambda h^2, and the scheme itself lowers it by about lambda h^2 / 6 (see
// Core.FiniteVolume.UniformSphereEigenvalues). The bound is the sum, 7/6 lambda h^2.
TEST(Apply, SmoothedFiniteVolumeOnUniformSphere)
{
  const Index n = 8000;
  const Points p = shapes::FibonacciSphere(n);
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true;
  const Cells cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
  const SparseMatrix s = cloud.FiniteVolumeStiffness(cells);
  Eigen::MatrixXd f(n, 2), exact(n, 2);
  for (Index i = 0; i < n; ++i)
  {
    const double x = p(0, i);
    f.row(i) << x, x * x;
    exact.row(i) << -2.0 * x, 2.0 - 6.0 * x * x;
  }
  const double h = Median(cloud.GetSpacing());
  const Eigen::MatrixXd smoothed = GaussianSmooth(cloud.GetSearch(), cells.Area, h * h, 9.0, ApplyLaplacian(s, cells.Area, f));
  const Eigen::VectorXd error = RelativeL2(smoothed, exact, cells.Area);
  EXPECT_LT(error[0], 7.0 / 6.0 * 2.0 * h * h);
  EXPECT_LT(error[1], 7.0 / 6.0 * 6.0 * h * h);
}

// The operator annihilates constants: Delta 1 = 0 up to round-off, for both operators.
TEST(Apply, ConstantsAreHarmonic)
{
  const Points p = shapes::RandomSphere(2000, 3);
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true;
  const Cells cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(2000, 1);
  EXPECT_LT(ApplyLaplacian(cloud.FiniteVolumeStiffness(cells), cells.Area, one).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(ApplyLaplacian(cloud.HeatKernelStiffness(cells.Area), cells.Area, one).cwiseAbs().maxCoeff(), 1e-9);
}

namespace
{
struct Basis
{
  Cells Cell;
  EigenResult Spectrum;
};

Basis Eigenbasis(const Points& p, Index m)
{
  shapes::FiniteVolumeSpectrum s = shapes::FiniteVolumeEigenpairs(p, m);
  return { std::move(s.Cell), std::move(s.Pairs) };
}
}

// With all N A-orthonormal bases the projection is the identity (to round-off).
TEST(Reconstruction, AllBasesReproduceTheInput)
{
  const Points p = shapes::RandomSphere(300, 12);
  const Basis b = Eigenbasis(p, 300);
  ASSERT_TRUE(b.Spectrum.Outcome.Ok) << b.Spectrum.Outcome.Message;
  const Eigen::MatrixXd x = p.transpose();
  EXPECT_LT((Reconstruct(b.Spectrum.Vectors, b.Cell.Area, x) - x).cwiseAbs().maxCoeff(), 1e-9);
}

// Projections on nested subspaces: the A-norm of the residual cannot grow as bases are added. On
// the unit sphere the coordinates are l = 1 harmonics, so four bases (l <= 1) already hold them
// up to the leakage into l >= 2, a few per cent (see Core.SphereSpectrum.FirstEigenspaceIsTheCoordinates).
TEST(Reconstruction, ErrorFallsAsBasesAreAdded)
{
  const Points p = shapes::RandomSphere(3000, 13);
  const Basis b = Eigenbasis(p, 100);
  ASSERT_TRUE(b.Spectrum.Outcome.Ok) << b.Spectrum.Outcome.Message;
  const Eigen::Map<const Eigen::VectorXd> a(b.Cell.Area.data(), p.cols());
  const Eigen::MatrixXd x = p.transpose();
  double previous = 1e300;
  for (const Index m : { 1, 4, 10, 50, 100 })
  {
    const Eigen::MatrixXd r = Reconstruct(b.Spectrum.Vectors.leftCols(m), b.Cell.Area, x) - x;
    const double residual = std::sqrt((r.transpose() * a.asDiagonal() * r).trace());
    EXPECT_LE(residual, previous * (1.0 + 1e-12)) << m << " bases";
    previous = residual;
    if (m == 4)
    {
      EXPECT_LT(residual / std::sqrt((x.transpose() * a.asDiagonal() * x).trace()), 0.1);
    }
  }
}
