// SPDX-License-Identifier: BSD-3-Clause
// Correspondence through the eigenbases (lboCorrespondence.h): the exact search, the
// farthest-point subsample, an isometric bend (a flat asymmetric region rolled onto a cylinder,
// both sampled independently), the symmetry warning on an ellipsoid and its landmarks.
#include "lboCorrespondence.h"
#include "lboTestCorrespondence.h"
#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

using namespace lbo;

TEST(Correspondence, NearestRowsIsExact)
{
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  Eigen::MatrixXd q(300, 13), p(517, 13);
  for (Index i = 0; i < q.size(); ++i)
  {
    q.data()[i] = g(rng);
  }
  for (Index i = 0; i < p.size(); ++i)
  {
    p.data()[i] = g(rng);
  }
  const std::vector<Index> nearest = NearestRows(q, p);
  for (Index i = 0; i < q.rows(); ++i)
  {
    Index best = 0;
    for (Index j = 1; j < p.rows(); ++j)
    {
      best = (q.row(i) - p.row(j)).squaredNorm() < (q.row(i) - p.row(best)).squaredNorm() ? j : best;
    }
    ASSERT_EQ(nearest[i], best) << "query " << i;
  }
}

// On a grid the farthest-point samples cover the square: every grid point is within about the
// spacing of the subsample's square lattice, sqrt(2 / count) times the side (a lattice of count
// points has half-diagonal sqrt(1 / (2 count)); FPS guarantees within twice the optimum covering).
TEST(Correspondence, FarthestPointsCover)
{
  const Points p = shapes::UnitSquareGrid(60);
  const Index count = 100;
  const std::vector<Index> s = FarthestPointSubsample(p, count);
  ASSERT_EQ(static_cast<Index>(s.size()), count);
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  double worst = 0.0;
  for (Index i = 0; i < p.cols(); ++i)
  {
    double d = 1e300;
    for (const Index j : s)
    {
      d = std::min(d, (p.col(i) - p.col(j)).norm());
    }
    worst = std::max(worst, d);
  }
  EXPECT_LE(worst, 2.0 * std::sqrt(1.0 / (2.0 * count)));
  EXPECT_EQ(static_cast<Index>(FarthestPointSubsample(p, 0).size()), p.cols());
}

// The target for an isometric bend: mean error at most 2 % of sqrt(area), measured in the
// flat plane, with no landmarks. No symmetry may be reported: the region has none.
TEST(Correspondence, IsometricBend)
{
  const Index n = 8000;
  const correspondence::Sample flat = correspondence::PlanarRegion(n, 11, 0.0);
  const correspondence::Sample rolled = correspondence::PlanarRegion(n, 12, 1.5);
  CorrespondenceOptions options;
  options.NumberOfBasesEnd = 60;
  const correspondence::Outcome o = correspondence::Match(flat, rolled, 60, options);
  ASSERT_TRUE(o.Result.Outcome.Ok) << o.Result.Outcome.Message;
  std::printf("bend: mean error %.3f %%, 95th percentile %.3f %% of sqrt(area)\n",
    100.0 * o.Mean, 100.0 * o.Percentile95);
  EXPECT_LE(o.Mean, 0.02);
  EXPECT_TRUE(o.Result.Warning.empty()) << o.Result.Warning;
}

// An ellipsoid (semi-axes 1, 0.8, 0.6) has three mirror symmetries, and its first eigenfunctions
// are odd under them: the descriptors must see that and warn. Landmark pairs at three asymmetric
// places break every symmetry: no warning then, and the map is within twice what a perfect map
// of one i.i.d. sample onto another scores, 0.5 h / sqrt(area) (the mean distance to the nearest
// point of a Poisson sample of spacing h = sqrt(area / N); area ~ 9.8, N = 3000: 0.9 %).
TEST(Correspondence, SymmetryNeedsLandmarks)
{
  const auto ellipsoid = [](Index n, unsigned seed)
  {
    correspondence::Sample s;
    s.P = shapes::RandomSphere(n, seed);
    s.P.row(1) *= 0.8;
    s.P.row(2) *= 0.6;
    s.Truth = s.P;
    return s;
  };
  const correspondence::Sample a = ellipsoid(3000, 3), b = ellipsoid(3000, 4);
  CorrespondenceOptions options;
  options.NumberOfBasesEnd = 30;
  const correspondence::Outcome plain = correspondence::Match(a, b, 30, options);
  ASSERT_TRUE(plain.Result.Outcome.Ok) << plain.Result.Outcome.Message;
  EXPECT_FALSE(plain.Result.AmbiguousModes.empty());
  EXPECT_FALSE(plain.Result.Warning.empty());
  std::printf("ellipsoid: %zu ambiguous modes; without landmarks mean error %.3f %%\n",
    plain.Result.AmbiguousModes.size(), 100.0 * plain.Mean);
  // Landmarks: the nearest sample of b to three points of a off every symmetry plane.
  for (const Index i : { Index(10), Index(1000), Index(2000) })
  {
    Index best = 0;
    for (Index j = 1; j < b.P.cols(); ++j)
    {
      best = (b.P.col(j) - a.P.col(i)).squaredNorm() < (b.P.col(best) - a.P.col(i)).squaredNorm()
        ? j
        : best;
    }
    options.Landmarks.emplace_back(i, best);
  }
  const correspondence::Outcome marked = correspondence::Match(a, b, 30, options);
  ASSERT_TRUE(marked.Result.Outcome.Ok) << marked.Result.Outcome.Message;
  std::printf("ellipsoid with 3 landmarks: %zu ambiguous modes, mean error %.3f %%\n",
    marked.Result.AmbiguousModes.size(), 100.0 * marked.Mean);
  EXPECT_TRUE(marked.Result.AmbiguousModes.empty());
  EXPECT_TRUE(marked.Result.Warning.empty()) << marked.Result.Warning;
  EXPECT_LE(marked.Mean, 2.0 * 0.5 / std::sqrt(3000.0));
}

TEST(Correspondence, BadInputFails)
{
  const correspondence::Sample a = correspondence::PlanarRegion(500, 1, 0.0);
  const correspondence::Spectrum s = correspondence::Eigenbasis(a.P, 10);
  CorrespondenceOptions options;
  options.NumberOfBasesStart = 5;
  options.NumberOfBasesEnd = 20; // more than the 10 eigenpairs
  const SpectralShape shape{ s.Basis, s.Values, s.Area, a.P };
  EXPECT_FALSE(ComputeCorrespondence(shape, shape, options).Outcome.Ok);
  options.NumberOfBasesEnd = 10;
  options.Landmarks = { { 0, 500 } };
  EXPECT_FALSE(ComputeCorrespondence(shape, shape, options).Outcome.Ok);
  options.Landmarks.clear();
  // A point the filters leave out of the operator has area 0: accepted; a negative area is not.
  std::vector<double> area = s.Area;
  area[0] = 0.0;
  const SpectralShape outlier{ s.Basis, s.Values, area, a.P };
  EXPECT_TRUE(ComputeCorrespondence(outlier, shape, options).Outcome.Ok);
  area[0] = -1e-3;
  EXPECT_FALSE(ComputeCorrespondence(outlier, shape, options).Outcome.Ok);
  options.Abort = [] { return true; };
  const CorrespondenceResult r = ComputeCorrespondence(shape, shape, options);
  EXPECT_FALSE(r.Outcome.Ok);
  EXPECT_TRUE(r.Map.empty());
}
