// SPDX-License-Identifier: BSD-3-Clause
// Geodesic distance by the heat method (lboGeodesic.h) against exact distances: the unit
// sphere's great circles, the flat and the folded square, under refinement.
#include "lboCloud.h"
#include "lboGeodesic.h"
#include "lboTestGeodesicCases.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace lbo;

namespace
{
struct Setup
{
  HeatGeodesics Method;
  double Spacing = 0.0;
};

std::unique_ptr<Setup> Prepare(const Points& p, double factor = 1.0)
{
  auto s = std::make_unique<Setup>();
  const shapes::FiniteVolumeSpectrum op = shapes::FiniteVolumeEigenpairs(p, 0);
  s->Spacing = op.Spacing;
  const Status status = s->Method.Prepare(
    p, op.Normal, op.Stiffness, op.Cell.Area, factor * s->Spacing * s->Spacing);
  EXPECT_TRUE(status.Ok) << status.Message;
  return s;
}

struct Errors
{
  double Mean = 0.0; ///< mean |phi - d| over the points, relative to the largest d
  double Max = 0.0;  ///< largest |phi - d|, relative to the largest d
};

Errors Compare(const Eigen::VectorXd& phi, const Eigen::VectorXd& exact)
{
  Errors e;
  const double scale = exact.maxCoeff();
  e.Mean = (phi - exact).cwiseAbs().mean() / scale;
  e.Max = (phi - exact).cwiseAbs().maxCoeff() / scale;
  return e;
}
}

// The gradient weights are exact on functions linear in the tangent plane (on a plane).
TEST(Geodesic, GradientExactOnLinearFunctions)
{
  const Points p = shapes::UnitSquareGrid(21);
  const auto s = Prepare(p);
  Eigen::VectorXd u(p.cols());
  for (Index i = 0; i < p.cols(); ++i)
  {
    u[i] = 2.0 * p(0, i) - 3.0 * p(1, i);
  }
  const Eigen::Matrix3Xd g = s->Method.Gradient(u);
  for (Index i = 0; i < p.cols(); ++i)
  {
    EXPECT_LT((g.col(i) - Eigen::Vector3d(2.0, -3.0, 0.0)).norm(), 1e-9) << i;
  }
}

// Great-circle distance on the unit sphere from the point nearest the north pole, d = acos(p.s).
// The heat step smooths the distance over about sqrt(t) = h near the source and the normalised
// gradient is first-order, so the error is O(h): quadrupling the points halves h, and the mean
// error must fall at least by 0.5 (1 + 0.25) per step (first order, with a quarter for the
// quadrature noise of the cells), the largest one (at the source and its antipode, where the
// distance is not smooth) must not grow.
TEST(Geodesic, SphereGreatCircleDistanceConverges)
{
  Errors previous{ 1e300, 1e300 };
  double previousH = 0.0;
  for (const Index n : { 2000, 8000, 32000 })
  {
    const Points p = shapes::FibonacciSphere(n);
    const auto s = Prepare(p);
    Eigen::VectorXd phi;
    ASSERT_TRUE(s->Method.Distance({ 0 }, phi).Ok);
    Eigen::VectorXd exact(n);
    for (Index i = 0; i < n; ++i)
    {
      exact[i] = std::acos(std::clamp(p.col(i).dot(p.col(0)), -1.0, 1.0));
    }
    const Errors e = Compare(phi, exact);
    std::printf("sphere %6td points, h = %.4f: mean error %.4f %%, largest %.3f %% of pi\n", n,
      s->Spacing, 100.0 * e.Mean, 100.0 * e.Max);
    if (previousH > 0.0)
    {
      EXPECT_LT(e.Mean, previous.Mean * (s->Spacing / previousH) * 1.25);
      EXPECT_LT(e.Max, previous.Max * 1.05);
    }
    previous = e;
    previousH = s->Spacing;
  }
}

// Issue 25's target at the filter's defaults: a mean relative error of at most 1 % over the
// points more than 0.3 rad from the highest point, on both 8k unit spheres (Fibonacci and i.i.d.
// random), and on the random ones an error that falls under refinement. Before the fit of log u
// and the ring shift (lboGeodesic.h, steps 2 and 5) they gave 1.9 % and 2.6 %, and the random
// error fell only by 0.80 from 8k to 32k points. The heat method's error is first order in h at
// best on an irregular cloud; the bound asks for at least half of that order: the error must fall
// by 2^(-1/2) per quadrupling of the points (h halves), which the stalled 0.80 does not.
TEST(Geodesic, IrregularSpheresWithinTarget)
{
  double previous = 0.0;
  for (const Index n : { 2000, 8000, 32000 })
  {
    const shapes::GeodesicCase c = shapes::SphereCase(n, true);
    const double e = shapes::FarRelativeError(shapes::HeatDistance(c, 1.0), c.Exact);
    std::printf("random sphere %6td points: mean relative error %.3f %%\n", n, 100.0 * e);
    if (n == 8000)
    {
      EXPECT_LE(e, 0.01);
    }
    if (previous > 0.0)
    {
      EXPECT_LT(e, previous / std::sqrt(2.0)) << n;
    }
    previous = e;
  }
  const shapes::GeodesicCase c = shapes::SphereCase(8000, false);
  const double e = shapes::FarRelativeError(shapes::HeatDistance(c, 1.0), c.Exact);
  std::printf("Fibonacci sphere 8000 points: mean relative error %.3f %%\n", 100.0 * e);
  EXPECT_LE(e, 0.01);
}

// The same target on other shapes, so that nothing is tuned to the sphere: i.i.d. random points
// on the flat unit square and on an open cylinder (flat but curved in space, distances of the
// unrolled cylinder), both with a boundary, 8k points: at most 1 %.
TEST(Geodesic, IrregularFlatShapesWithinTarget)
{
  for (const bool cylinder : { false, true })
  {
    const shapes::GeodesicCase c = shapes::FlatCase(8000, cylinder);
    const double e = shapes::FarRelativeError(shapes::HeatDistance(c, 1.0), c.Exact);
    std::printf("%s 8000 points: mean relative error %.3f %%\n", c.Name.c_str(), 100.0 * e);
    EXPECT_LE(e, 0.01) << c.Name;
  }
}

// The ring's sums over disjoint sets of rows add up to those of all rows (what a distributed run
// relies on), only points on the ring count, and not those whose phi exceeds the chord by more
// than the slack (another sheet), and a ring without points falls back to the given value.
TEST(Geodesic, SourceRingSums)
{
  Points p(3, 6);
  p << 0.0, 1.0, 2.0, 3.0, 10.0, 0.0, //
    0.0, 0.0, 0.0, 0.0, 0.0, 0.0,      //
    0.0, 0.0, 0.0, 0.0, 0.0, 2.0;
  // Point 5 is 2 from the source as the chord goes but 6 along its sheet (phi - lowest = 5.5).
  const Eigen::VectorXd phi = (Eigen::VectorXd(6) << 0.5, 1.5, 2.25, 3.6, 9.0, 6.0).finished();
  Points source(3, 1);
  source << 0.0, 0.0, 0.0;
  const double lowest = 0.5, slack = 1.0;
  const SourceRing all = RingDeviation(p, phi, source, 0.5, 3.0, lowest, slack, {});
  EXPECT_DOUBLE_EQ(all.Count, 3.0); // points 1, 2, 3
  EXPECT_DOUBLE_EQ(all.Shift(-1.0), (0.5 + 0.25 + 0.6) / 3.0);
  const SourceRing a = RingDeviation(p, phi, source, 0.5, 3.0, lowest, slack, { 0, 1 });
  const SourceRing b = RingDeviation(p, phi, source, 0.5, 3.0, lowest, slack, { 2, 3, 4, 5 });
  EXPECT_DOUBLE_EQ(a.Sum + b.Sum, all.Sum);
  EXPECT_DOUBLE_EQ(a.Count + b.Count, all.Count);
  // A slack of 0 keeps only the points whose phi - lowest is at most their chord: 1 and 2.
  EXPECT_DOUBLE_EQ(RingDeviation(p, phi, source, 0.5, 3.0, lowest, 0.0, {}).Count, 2.0);
  // Point 5 (phi - lowest = 5.5 against a chord of 2) stays out with a slack of 3, counts with 4.
  EXPECT_DOUBLE_EQ(RingDeviation(p, phi, source, 0.5, 3.0, lowest, 3.0, {}).Count, 3.0);
  EXPECT_DOUBLE_EQ(RingDeviation(p, phi, source, 0.5, 3.0, lowest, 4.0, {}).Count, 4.0);
  EXPECT_DOUBLE_EQ(
    RingDeviation(p, phi, source, 4.0, 5.0, lowest, slack, {}).Shift(-1.0), -1.0);
}

// New sources reuse the factorizations: the same as a freshly prepared solver.
TEST(Geodesic, NewSourcesReuseTheFactorizations)
{
  const Points p = shapes::RandomSphere(3000, 31);
  const auto a = Prepare(p);
  Eigen::VectorXd first, second, fresh;
  ASSERT_TRUE(a->Method.Distance({ 5 }, first).Ok);
  ASSERT_TRUE(a->Method.Distance({ 17, 2000 }, second).Ok);
  const auto b = Prepare(p);
  ASSERT_TRUE(b->Method.Distance({ 17, 2000 }, fresh).Ok);
  EXPECT_LT((second - fresh).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((first - second).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_FALSE(a->Method.Distance({}, fresh).Ok);
}

// The flat square from its centre (exact: the Euclidean distance) and the square folded by 30
// and 70 degrees along x = 1/2 (an isometry: the same intrinsic distances, from the unfolded
// coordinates). The flat error must halve with h (first order, plus a quarter as above); the
// folded squares may differ from the flat one only through the row of cells at the crease, a
// fraction h of the points, each off by at most its spacing: mean error within h of the flat one.
TEST(Geodesic, FlatAndFoldedSquares)
{
  double previous = 0.0, previousH = 0.0;
  for (const Index n : { 51, 101, 201 })
  {
    const double h = 1.0 / static_cast<double>(n - 1);
    const Index centre = (n / 2) * n + n / 4; // (1/2, about 1/4): on the crease line x = 1/2
    double flat = 0.0;
    for (const double degrees : { 0.0, 30.0, 70.0 })
    {
      const Points p = shapes::FoldedSquare(n, degrees * M_PI / 180.0);
      const auto s = Prepare(p);
      Eigen::VectorXd phi;
      ASSERT_TRUE(s->Method.Distance({ centre }, phi).Ok);
      const Eigen::Vector2d source(0.5, p(1, centre));
      Eigen::VectorXd exact(p.cols());
      for (Index i = 0; i < p.cols(); ++i)
      {
        exact[i] = (Eigen::Vector2d(shapes::UnfoldedCoordinate(p.col(i)), p(1, i)) - source).norm();
      }
      const Errors e = Compare(phi, exact);
      double inner = 0.0;
      int count = 0;
      for (Index i = 0; i < p.cols(); ++i)
      {
        const double u = shapes::UnfoldedCoordinate(p.col(i));
        if (std::min({ u, 1.0 - u, p(1, i), 1.0 - p(1, i) }) > 0.2)
        {
          inner += std::abs(phi[i] - exact[i]);
          ++count;
        }
      }
      inner /= count * exact.maxCoeff();
      std::printf("square %td x %td folded %2.0f deg: mean error %.4f %% (interior %.4f %%), "
                  "largest %.3f %%\n",
        n,
        n,
        degrees,
        100.0 * e.Mean,
        100.0 * inner,
        100.0 * e.Max);
      if (degrees == 0.0)
      {
        flat = e.Mean;
        if (previousH > 0.0)
        {
          EXPECT_LT(flat, previous * (h / previousH) * 1.25);
        }
        previous = flat;
        previousH = h;
      }
      else
      {
        EXPECT_LT(e.Mean, flat + h) << degrees << " degrees";
      }
    }
  }
}
