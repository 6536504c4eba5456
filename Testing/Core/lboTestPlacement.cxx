// SPDX-License-Identifier: BSD-3-Clause
// The Adaptive placement (lboPlacement.h): the chord on clean samples, the corrected projection
// on noise across the surface, against analytic areas.
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboPlacement.h"
#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <cmath>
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
// round-off against the curvature, and every neighbour is placed at the chord, lengthened by
// (kappa_t^2 - K) c^2 / 24, which vanishes on a sphere up to the fit's own error: the quartic
// terms it misses move its curvatures by a relative O(h^2) (h = 0.056 here), so the change is
// of order (h kappa)^4 / 24 = 4e-7 of a distance, 1e-6 of an area. The cells are Geodesic's to that.
TEST(Placement, CleanSphereIsTheChord)
{
  const Points p = shapes::FibonacciSphere(4000);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  const std::vector<double> chord = Areas(cloud, normals, AreaMethod::Geodesic);
  const std::vector<double> adaptive = Areas(cloud, normals, AreaMethod::Adaptive);
  for (Index i = 0; i < p.cols(); ++i)
  {
    EXPECT_NEAR(adaptive[i] / chord[i], 1.0, 1e-6) << i;
  }
}

// The chord's curvature correction on exact quadrics (lboPlacement.h). Along a cylinder's curved
// direction (z = kappa x^2 / 2, K = 0) the chord c = (2 / kappa) sin(kappa s / 2) falls short of
// the arc s by (kappa s)^2 / 24; c (1 + kappa^2 c^2 / 24) leaves -29 / 1920 (kappa s)^4 of it, so
// within 0.016 (kappa s)^4 for kappa s <= 0.5 (where the correction, 1 %, stays below the cap).
// Along the straight direction, and in every direction of a sphere (kappa_t^2 = K, where the
// chord's cap is exact), the chord is kept as it is.
TEST(Placement, CurvedChord)
{
  const double kappa = 2.0;
  const Eigen::Vector3d cylinder(0.5 * kappa, 0.0, 0.0);
  const Eigen::Vector3d sphere(0.5 * kappa, 0.0, 0.5 * kappa);
  for (const double ks : { 0.05, 0.1, 0.2, 0.3, 0.5 })
  {
    const double s = ks / kappa;
    const Eigen::Vector3d v(std::sin(ks) / kappa, 0.0, (1.0 - std::cos(ks)) / kappa);
    const Eigen::Vector2d t(v.x(), 0.0);
    EXPECT_LE(std::abs(CurvedChord(cylinder, v, t) / s - 1.0), 0.016 * std::pow(ks, 4)) << ks;
    EXPECT_GT(s - v.norm(), 0.9 * ks * ks / 24.0 * s) << ks; // what the plain chord misses
    const Eigen::Vector3d straight(0.0, s, 0.0);
    EXPECT_DOUBLE_EQ(CurvedChord(cylinder, straight, Eigen::Vector2d(0.0, s)), s) << ks;
    for (const double angle : { 0.0, 0.7, 2.0 })
    {
      const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));
      const Eigen::Vector3d w(direction.x() * v.x(), direction.y() * v.x(), v.z());
      EXPECT_NEAR(CurvedChord(sphere, w, direction * v.x()) / w.norm(), 1.0, 1e-14) << ks << " " << angle;
    }
  }
  // Past the cap the quadric is no reliable curvature: at most 5 % longer than the chord.
  const Eigen::Vector3d far(std::sin(2.0) / kappa, 0.0, (1.0 - std::cos(2.0)) / kappa);
  EXPECT_NEAR(CurvedChord(cylinder, far, Eigen::Vector2d(far.x(), 0.0)) / far.norm(), 1.0 + CurvatureCap, 1e-14);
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
