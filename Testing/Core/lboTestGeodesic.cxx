// SPDX-License-Identifier: BSD-3-Clause
// Geodesic distance by the heat method (lboGeodesic.h) against exact distances: the unit
// sphere's great circles, the flat and the folded square, under refinement.
#include "lboCloud.h"
#include "lboGeodesic.h"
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
