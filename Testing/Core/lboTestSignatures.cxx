// SPDX-License-Identifier: BSD-3-Clause
// Point signatures (lboSignatures.h): HKS asymptotics on the sphere, rigid motion and scale
// invariance with the scale law, isometric folded squares.
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboSignatures.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cstdio>

using namespace lbo;

namespace
{
struct Pairs
{
  std::vector<double> Area;
  EigenResult Spectrum;
  double Spacing = 0.0;
};

Pairs Eigenpairs(const Points& p, Index m)
{
  shapes::FiniteVolumeSpectrum s = shapes::FiniteVolumeEigenpairs(p, m);
  return { std::move(s.Cell.Area), std::move(s.Pairs), s.Spacing };
}

// Largest |a - b| over the largest |b|.
double RelativeMax(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// An ellipsoid (semi-axes 1, 0.8, 0.6: simple eigenvalues) of 2000 Fibonacci points.
Points Ellipsoid(Index n)
{
  Points p = shapes::FibonacciSphere(n);
  p.row(1) *= 0.8;
  p.row(2) *= 0.6;
  return p;
}
}

// The unit sphere (Fibonacci, 8000 points, 100 bases = l <= 9), K = 1:
// 4 pi t K_t(x, x) = 1 + t / 3 + t^2 / 15 + 4 t^3 / 315 + O(t^4) (the exact sum over l of
// (2l + 1) exp(-l (l + 1) t) / (4 pi), Mulholland's expansion). Errors of the mean over the
// points: the truncation, at most exp(-lambda_100 t) (l >= 10: lambda >= 110); the
// finite-volume eigenvalues, lowered by about lambda h^2 / 6 (Core.FiniteVolume.*), which raises
// 4 pi t HKS by t h^2 / 6 sum_l (2l + 1) lambda_l^2 exp(-lambda_l t) / sum_l (2l + 1)
// exp(-lambda_l t), about h^2 / (3 t) (the sum is 2 / t^2 in the continuum); and the series
// beyond t^2, 4 t^3 / 315 (doubled for the rest). The curvature term K t / 3 must exceed twice
// their sum, so that the test sees K.
TEST(Signatures, HeatKernelAsymptoticsOnSphere)
{
  const Index n = 8000;
  const Pairs s = Eigenpairs(shapes::FibonacciSphere(n), 100);
  ASSERT_TRUE(s.Spectrum.Outcome.Ok) << s.Spectrum.Outcome.Message;
  const double h2 = s.Spacing * s.Spacing;
  for (const double t : { 0.1, 0.15, 0.2 })
  {
    const Eigen::VectorXd times = Eigen::VectorXd::Constant(1, t);
    const Eigen::MatrixXd hks = HeatKernelSignature(s.Spectrum.Vectors, s.Spectrum.Values, times);
    const double mean = 4.0 * M_PI * t * hks.mean();
    const double expected = 1.0 + t / 3.0 + t * t / 15.0;
    const double bound = std::exp(-110.0 * t) + h2 / (3.0 * t) + 8.0 * t * t * t / 315.0;
    std::printf(
      "HKS t = %.2f: 4 pi t HKS = %.5f (1 + K t / 3 + t^2 / 15 = %.5f, bound %.2g), pointwise "
      "spread %.2g\n",
      t,
      mean,
      expected,
      bound,
      4.0 * M_PI * t * (hks.maxCoeff() - hks.minCoeff()));
    EXPECT_NEAR(mean, expected, bound) << "t = " << t;
    EXPECT_LT(2.0 * bound, t / 3.0); // the curvature term is resolved
  }
}

// Rigid motion: the operator is built from distances and angles only, so every signature is the
// same to round-off amplified by the eigenvectors' condition (1 / relative gap, at most 100 on
// this ellipsoid's first 30 modes): 1e-8. Scale by s = 3: the law of lboSignatures.h, to the same
// tolerance; the default times scale by s^2 and the energies shift by -2 ln s.
TEST(Signatures, RigidMotionAndScale)
{
  const Points p = Ellipsoid(2000);
  const Eigen::Matrix3d r =
    Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  const Points moved = (r * p).colwise() + Eigen::Vector3d(5.0, -3.0, 2.0);
  const double scale = 3.0;
  const Points scaled = scale * p;
  const Index m = 30;
  const Pairs a = Eigenpairs(p, m), b = Eigenpairs(moved, m), c = Eigenpairs(scaled, m);
  ASSERT_TRUE(a.Spectrum.Outcome.Ok && b.Spectrum.Outcome.Ok && c.Spectrum.Outcome.Ok);
  const auto all = [&](const Pairs& x, Eigen::VectorXd& times, Eigen::VectorXd& energies,
                     Eigen::MatrixXd& hks, Eigen::MatrixXd& wks, Eigen::MatrixXd& gps)
  {
    times = DefaultHeatTimes(x.Spectrum.Values, 8);
    double sigma = 0.0;
    energies = DefaultWaveEnergies(x.Spectrum.Values, 50, sigma);
    hks = HeatKernelSignature(x.Spectrum.Vectors, x.Spectrum.Values, times);
    wks = WaveKernelSignature(x.Spectrum.Vectors, x.Spectrum.Values, energies, sigma);
    gps = GlobalPointSignature(x.Spectrum.Vectors, x.Spectrum.Values, 10).cwiseAbs();
  };
  Eigen::VectorXd ta, tb, tc, ea, eb, ec;
  Eigen::MatrixXd ha, hb, hc, wa, wb, wc, ga, gb, gc;
  all(a, ta, ea, ha, wa, ga);
  all(b, tb, eb, hb, wb, gb);
  all(c, tc, ec, hc, wc, gc);
  ASSERT_EQ(ga.cols(), 10);
  const double tolerance = 1e-8;
  EXPECT_LT(RelativeMax(tb, ta), tolerance);
  EXPECT_LT(RelativeMax(hb, ha), tolerance);
  EXPECT_LT(RelativeMax(wb, wa), tolerance);
  EXPECT_LT(RelativeMax(gb, ga), tolerance);
  EXPECT_LT(RelativeMax(tc / (scale * scale), ta), tolerance);
  EXPECT_LT((ec.array() + 2.0 * std::log(scale) - ea.array()).abs().maxCoeff(), tolerance);
  EXPECT_LT(RelativeMax(hc * scale * scale, ha), tolerance);
  EXPECT_LT(RelativeMax(wc * scale * scale, wa), tolerance);
  EXPECT_LT(RelativeMax(gc, ga), tolerance);
  std::printf("rigid motion: HKS %.2g, WKS %.2g, GPS %.2g; scale 3: HKS %.2g, WKS %.2g, GPS %.2g\n",
    RelativeMax(hb, ha), RelativeMax(wb, wa), RelativeMax(gb, ga), RelativeMax(hc * 9.0, ha),
    RelativeMax(wc * 9.0, wa), RelativeMax(gc, ga));
}

// The folded square is isometric to the flat one. Only the row of cells along the crease
// changes, a fraction h of the area, and Core.FiniteVolume.FoldedSquareIsometry bounds the
// eigenvalue drift at 30 degrees by h; HKS(x, t) moves by t delta-lambda h^2 per mode, at most
// t lambda h exp(-t lambda) <= h / e relative to that mode's share, so the whole HKS by at most h
// relative (A-weighted L2 over the points, at the default times).
TEST(Signatures, FoldedSquaresAreIsometric)
{
  const Index n = 51;
  const double h = 1.0 / static_cast<double>(n - 1);
  const Pairs flat = Eigenpairs(shapes::FoldedSquare(n, 0.0), 20);
  const Pairs folded = Eigenpairs(shapes::FoldedSquare(n, 30.0 * M_PI / 180.0), 20);
  ASSERT_TRUE(flat.Spectrum.Outcome.Ok && folded.Spectrum.Outcome.Ok);
  const Eigen::VectorXd times = DefaultHeatTimes(flat.Spectrum.Values, 8);
  const Eigen::MatrixXd a = HeatKernelSignature(flat.Spectrum.Vectors, flat.Spectrum.Values, times);
  const Eigen::MatrixXd b =
    HeatKernelSignature(folded.Spectrum.Vectors, folded.Spectrum.Values, times);
  const Eigen::Map<const Eigen::VectorXd> w(flat.Area.data(), n * n);
  double worst = 0.0;
  for (Index j = 0; j < times.size(); ++j)
  {
    const Eigen::VectorXd d = a.col(j) - b.col(j);
    const double e = std::sqrt(d.dot(w.asDiagonal() * d) / a.col(j).dot(w.asDiagonal() * a.col(j)));
    worst = std::max(worst, e);
  }
  std::printf("folded square 30 deg: HKS relative L2 difference %.3g (bound h = %.3g)\n", worst, h);
  EXPECT_LT(worst, h);
}
