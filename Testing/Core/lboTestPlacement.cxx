// SPDX-License-Identifier: BSD-3-Clause
// The Adaptive placement (lboPlacement.h): the chord on clean samples, the corrected projection
// on noise across the surface, against analytic areas.
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboPlacement.h"
#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace lbo;

namespace
{
double Sum(const std::vector<double>& v)
{
  return std::accumulate(v.begin(), v.end(), 0.0);
}

std::vector<double> Areas(const Cloud& cloud, const Normals& normals, AreaMethod method)
{
  CellOptions options;
  options.Method = method;
  return cloud.ComputeAreaElements(normals, options);
}

double AreaError(const Points& p, AreaMethod method, double exact)
{
  const Cloud cloud(p, 20);
  return Sum(Areas(cloud, cloud.ComputeNormals(), method)) / exact - 1.0;
}

// The finite-volume eigenvalues l = 1..5 of the unit sphere: mean relative error.
double SphereEigenvalueError(const Cloud& cloud, const Normals& normals, AreaMethod method)
{
  CellOptions options;
  options.Method = method;
  options.Couplings = true;
  const Cells cells = cloud.ComputeCells(normals, options);
  EigenOptions eigen;
  eigen.NumberOfEigenpairs = 36;
  const EigenResult r = SmallestEigenpairs(cloud.FiniteVolumeStiffness(cells),
    Eigen::Map<const Eigen::VectorXd>(cells.Area.data(), cloud.Size()), eigen);
  EXPECT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  return shapes::SphereEigenvalueErrors(r.Values).first;
}

// 1 % of the radius in spacings of an n-point unit sphere (NoisySphere's unit).
double OnePercent(Index n)
{
  return 0.01 / std::sqrt(4.0 * M_PI / static_cast<double>(n));
}
}

// On a clean sampling of a smooth surface the quadric fits to the quartic terms, the residual is
// round-off against the curvature, and every neighbour is placed at the chord: the cells are
// Geodesic's, to round-off.
TEST(Placement, CleanSphereIsTheChord)
{
  const Points p = shapes::FibonacciSphere(4000);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  const std::vector<double> chord = Areas(cloud, normals, AreaMethod::Geodesic);
  const std::vector<double> adaptive = Areas(cloud, normals, AreaMethod::Adaptive);
  for (Index i = 0; i < p.cols(); ++i)
  {
    EXPECT_NEAR(adaptive[i] / chord[i], 1.0, 1e-12) << i;
  }
}

// The unit sphere. The chord falls short of the geodesic s by s^3 / 24, so a cell loses a
// relative s^2 / 12 of its area: h^2 / 12 = 1.3e-4 for the bounding neighbours at s ~ h of the
// Fibonacci sampling (h^2 = 4 pi / 8000), the project's 1e-4 target on it with the cells'
// mixture of s below and above h; up to s ~ 2 h, h^2 / 3 = 5.2e-4, on an i.i.d. cloud.
TEST(Placement, UnitSphereArea)
{
  EXPECT_LE(std::abs(AreaError(shapes::FibonacciSphere(8000), AreaMethod::Adaptive, 4.0 * M_PI)), 1e-4);
  EXPECT_LE(std::abs(AreaError(shapes::RandomSphere(8000, 11), AreaMethod::Adaptive, 4.0 * M_PI)),
    4.0 * M_PI / 8000.0 / 3.0);
}

// The 8000-point unit sphere with isotropic Gaussian noise of 1 % of the radius (a quarter of a
// spacing). The chord measures the noise across the surface (+12 %); the projection on p's PCA
// plane keeps sigma^2 times q's leverage of it, which overestimates the area by about sigma^2 / S
// (S the plane's tangential second moments, about 34 h^2 over 21 points: 0.18 %), as AVD does.
// The Adaptive placement removes that part; what remains is the projection's curvature deficit,
// s^2 / 4 for s ~ h (0.04 %), and the noise's own scatter. So the area is within the project's
// 0.2 % and closer than AVD's on the same cloud, and the eigenvalues l = 1..5 of the
// finite-volume operator are no worse than AVD's.
TEST(Placement, NoisySphere)
{
  for (const unsigned seed : { 9u, 10u })
  {
    const Points p = shapes::NoisySphere(8000, OnePercent(8000), seed);
    const Cloud cloud(p, 20);
    const Normals normals = cloud.ComputeNormals();
    const double adaptive = Sum(Areas(cloud, normals, AreaMethod::Adaptive)) / (4.0 * M_PI) - 1.0;
    const double avd = Sum(Areas(cloud, normals, AreaMethod::AVD)) / (4.0 * M_PI) - 1.0;
    EXPECT_LE(std::abs(adaptive), 0.002) << seed;
    EXPECT_LT(std::abs(adaptive), std::abs(avd)) << seed;
    EXPECT_LE(SphereEigenvalueError(cloud, normals, AreaMethod::Adaptive),
      SphereEigenvalueError(cloud, normals, AreaMethod::AVD))
      << seed;
  }
}

// Folded squares, on the regular 101 x 101 grid and on one jittered by up to 0.2 spacings (the
// same surface): each face is flat and clean, so the placement is the chord, exact on a face and
// short of the unfolded distance across the crease by less than the projections are. Within the
// project's 0.2 % at 30, 70 and 120 degrees (AVD loses 0.5 % at 120 degrees).
TEST(Placement, FoldedSquareArea)
{
  for (const double degrees : { 30.0, 70.0, 120.0 })
  {
    const double angle = degrees * M_PI / 180.0;
    EXPECT_LE(std::abs(AreaError(shapes::FoldedSquare(101, angle), AreaMethod::Adaptive, 1.0)), 0.002)
      << degrees;
    EXPECT_LE(std::abs(AreaError(shapes::JitteredFoldedSquare(101, angle, 0.2, 5), AreaMethod::Adaptive, 1.0)),
      0.002)
      << degrees << " jittered";
  }
}

// Cones with samples at the rim: README's (a ring on the rim) and the golden-angle spiral, area-
// uniform up to the rim. Rim cells stop at the samples' hull; within the project's 0.35 %.
TEST(Placement, RimConeArea)
{
  const double exact = M_PI * std::sqrt(2.0);
  EXPECT_LE(std::abs(AreaError(shapes::RimCone(8000), AreaMethod::Adaptive, exact)), 0.0035);
  EXPECT_LE(std::abs(AreaError(shapes::FibonacciCone(8000), AreaMethod::Adaptive, exact)), 0.0035);
}

// Every quantity the placement compares is a ratio of lengths (residuals to spacings, leverages,
// normal turns to their noise), so scaling a noisy cloud by s scales every area by s^2, to
// round-off.
TEST(Placement, Scale)
{
  const Points p = shapes::NoisyRandomSphere(3000, 0.01, 21);
  const Cloud a(p, 20);
  const std::vector<double> reference = Areas(a, a.ComputeNormals(), AreaMethod::Adaptive);
  for (const double s : { 37.0, 1e-4 })
  {
    const Points q = s * p;
    const Cloud b(q, 20);
    const std::vector<double> scaled = Areas(b, b.ComputeNormals(), AreaMethod::Adaptive);
    for (Index i = 0; i < p.cols(); ++i)
    {
      EXPECT_NEAR(scaled[i] / (s * s * reference[i]), 1.0, 1e-9) << s << " point " << i;
    }
  }
}

// The noise analysis on its own: on the noisy sphere the residual variance of the quadric is an
// unbiased estimate of the noise across the surface, sigma^2 = (1 % R)^2, so its mean over the
// points is within a few percent of it (8000 fits of 15 degrees of freedom, correlated, and the
// tangential noise moving the fit's abscissae); the pooled ratio of the 12- and 20-neighbour
// residuals is near 1 there. On a clean sphere the residual is the quartic term, below 1e-3 of
// the spacing.
TEST(Placement, NoiseAnalysis)
{
  const Points noisy = shapes::NoisySphere(8000, OnePercent(8000), 9);
  const Cloud cloud(noisy, 20);
  const Normals normals = cloud.ComputeNormals();
  const std::vector<double> tolerance =
    SheetTolerance(noisy, cloud.GetGraph(), normals, cloud.GetSpacing());
  const PlacementNoise noise =
    AnalyzeNoise(noisy, cloud.GetGraph(), normals, tolerance, cloud.GetSpacing());
  double variance = 0.0;
  std::vector<double> ratio;
  for (const PointNoise& point : noise.Points)
  {
    variance += point.Variance / 8000.0;
    ratio.push_back(point.Ratio);
  }
  EXPECT_NEAR(variance / 1e-4, 1.0, 0.05);
  EXPECT_NEAR(Median(ratio), 1.0, 0.05);
  const Points clean = shapes::FibonacciSphere(8000);
  const Cloud cc(clean, 20);
  const Normals nc = cc.ComputeNormals();
  const PlacementNoise none = AnalyzeNoise(
    clean, cc.GetGraph(), nc, SheetTolerance(clean, cc.GetGraph(), nc, cc.GetSpacing()), cc.GetSpacing());
  for (Index i = 0; i < clean.cols(); ++i)
  {
    EXPECT_LT(none.Points[i].Resolution, 1e-3) << i;
  }
}
