// SPDX-License-Identifier: BSD-3-Clause
// Coincident points, isolated outliers and degenerate points (lboMerge.h).
#include "lboEigensolver.h"
#include "lboMerge.h"
#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace lbo;

namespace
{
double Sum(const std::vector<double>& v)
{
  return std::accumulate(v.begin(), v.end(), 0.0);
}

// The finite-volume spectrum of a merged cloud (degenerate points detached first).
struct Result
{
  std::vector<double> Area; ///< per distinct point
  EigenResult Spectrum;
};

Result Solve(MergedCloud& merged, Index nev)
{
  Result r;
  Cells cells;
  for (int pass = 0; pass < 4; ++pass)
  {
    const Cloud& cloud = merged.GetCloud();
    CellOptions options;
    options.Couplings = true;
    cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
    const std::vector<Index> degenerate = DegenerateCells(cells.Area, cloud.GetSpacing());
    if (degenerate.empty() || !merged.DetachDegenerate(degenerate))
    {
      break;
    }
  }
  r.Area = cells.Area;
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  r.Spectrum = SmallestEigenpairs(merged.GetCloud().FiniteVolumeStiffness(cells),
    Eigen::Map<const Eigen::VectorXd>(cells.Area.data(), merged.GetCloud().Size()), options);
  return r;
}

Points Append(const Points& a, const Points& b)
{
  Points p(3, a.cols() + b.cols());
  p << a, b;
  return p;
}

// Both runs see the same distinct cloud (same points, same order), so they do the same arithmetic:
// only the summation order of the area totals differs (N eps relative).
void ExpectSameAsClean(const Result& clean, const Result& merged, const PointMap& map)
{
  ASSERT_TRUE(clean.Spectrum.Outcome.Ok && merged.Spectrum.Outcome.Ok);
  ASSERT_EQ(clean.Area.size(), merged.Area.size());
  for (Index k = 0; k < clean.Spectrum.Values.size(); ++k)
  {
    EXPECT_DOUBLE_EQ(merged.Spectrum.Values[k], clean.Spectrum.Values[k]) << k;
  }
  EXPECT_NEAR(Sum(ExpandArea(merged.Area, map)), Sum(clean.Area), 1e-12 * Sum(clean.Area));
}
}

// Copies of points (one, two or three extra each) join their original's group: the distinct
// points are the originals, each copy gets an equal share of the cell, and the spectrum is that
// of the clean cloud.
TEST(Merge, ExactCopiesShareTheirCell)
{
  const Points clean = shapes::FibonacciSphere(2000);
  const Points p = Append(Append(clean, clean.leftCols(300)), clean.middleCols(100, 50));
  MergedCloud cleanCloud(clean, 20), merged(p, 20);
  const PointMap& map = merged.GetMap();
  ASSERT_EQ(map.Size(), 2000);
  EXPECT_EQ(merged.GetSummary().Coincident, 350);
  EXPECT_EQ(merged.GetSummary().FirstCoincident, 2000);
  for (Index j = 0; j < 2000; ++j)
  {
    EXPECT_EQ(map.Source[j], j);
  }
  for (Index i = 0; i < p.cols(); ++i)
  {
    const Index original = i < 2000 ? i : (i < 2300 ? i - 2000 : i - 2300 + 100);
    const int copies = 1 + (original < 300) + (original >= 100 && original < 150);
    EXPECT_EQ(map.Target[i], original);
    EXPECT_DOUBLE_EQ(map.Share[i], 1.0 / copies);
  }
  ExpectSameAsClean(Solve(cleanCloud, 10), Solve(merged, 10), map);
}

// Points 1e-8 h apart are one point; 1e-3 h apart they are two (the tolerance is 1e-6 h).
TEST(Merge, NearDuplicatesAreMerged)
{
  const Points clean = shapes::FibonacciSphere(2000);
  const double h = std::sqrt(4.0 * M_PI / 2000.0);
  for (const double offset : { 1e-8, 1e-3 })
  {
    Points p = Append(clean, clean.leftCols(100));
    for (Index i = 2000; i < 2100; ++i)
    {
      p.col(i) += offset * h * Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
    }
    const MergedCloud merged(p, 20);
    EXPECT_EQ(merged.GetMap().Size(), offset < 1e-6 ? 2000 : 2100) << offset;
  }
}

// A group of three exact copies and a near-duplicate: the four share the cell equally.
TEST(Merge, MixedGroupsShareEqually)
{
  const Points clean = shapes::FibonacciSphere(500);
  Points p = Append(clean, Points(3, 3));
  p.col(500) = clean.col(7);
  p.col(501) = clean.col(7);
  p.col(502) = clean.col(7) + Eigen::Vector3d(1e-12, 0.0, 0.0);
  const MergedCloud merged(p, 20);
  const PointMap& map = merged.GetMap();
  ASSERT_EQ(map.Size(), 500);
  for (const Index i : { 7, 500, 501, 502 })
  {
    EXPECT_EQ(map.Target[i], 7);
    EXPECT_DOUBLE_EQ(map.Share[i], 0.25);
  }
}

TEST(Merge, IdenticalPointsAreOne)
{
  const Points p = Eigen::Vector3d(0.5, -2.0, 3.0).replicate(1, 50);
  const MergedCloud merged(p, 20);
  EXPECT_EQ(merged.GetMap().Size(), 1);
  EXPECT_EQ(merged.GetSummary().Coincident, 49);
}

// Clouds without duplicates or outliers map to themselves: regular, i.i.d. random, noisy (5 %),
// bounded (a random square) and graded ones, for the smallest and the default neighbour counts
// (their largest ratios, 1.9 at k = 20 and 5.9 at k = 3, are below OutlierFactor).
TEST(Merge, OrdinaryCloudsAreUnchanged)
{
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  Points square(3, 4000), noisy = shapes::RandomSphere(4000, 4), graded(3, 4000);
  for (Index i = 0; i < 4000; ++i)
  {
    square.col(i) = Eigen::Vector3d(u(rng), u(rng), 0.0);
    noisy.col(i) *= 1.0 + noise(rng);
    graded.col(i) = Eigen::Vector3d(std::pow(u(rng), 3.0), u(rng), 0.0); // density ~ x^(-2/3)
  }
  const Points clouds[] = { shapes::FibonacciSphere(3000), shapes::RandomSphere(4000, 3), noisy,
    square, graded, shapes::UnitSquareGrid(40) };
  for (const Index k : { 3, 5, 20 })
  {
    for (const Points& p : clouds)
    {
      const MergedCloud merged(p, k);
      EXPECT_TRUE(merged.GetMap().IsIdentity())
        << "k = " << k << ", " << merged.GetSummary().Outliers << " outliers, " << merged.GetSummary().Background << " background";
    }
  }
}

// Outliers two radii away (50 spacings) are detached: each takes its nearest surface point and no
// area, and the spectrum is the clean sphere's.
TEST(Merge, IsolatedOutliersAreDetached)
{
  const Points clean = shapes::FibonacciSphere(2000);
  const Points outliers = 3.0 * shapes::RandomSphere(6, 4);
  const Points p = Append(clean, outliers);
  MergedCloud cleanCloud(clean, 20), merged(p, 20);
  const PointMap& map = merged.GetMap();
  EXPECT_EQ(merged.GetSummary().Outliers, 6);
  EXPECT_EQ(merged.GetSummary().FirstOutlier, 2000);
  ASSERT_EQ(map.Size(), 2000);
  for (Index i = 2000; i < p.cols(); ++i)
  {
    Index nearest = 0;
    (clean.colwise() - p.col(i)).colwise().squaredNorm().minCoeff(&nearest);
    EXPECT_EQ(map.Target[i], nearest);
    EXPECT_EQ(map.Share[i], 0.0);
  }
  ExpectSameAsClean(Solve(cleanCloud, 10), Solve(merged, 10), map);
}

// A far cluster of fewer points than the neighbour count is detached; a larger one is a
// component of its own, with its own zero eigenvalue.
TEST(Merge, SmallClustersAreOutliersLargeOnesComponents)
{
  const Points sphere = shapes::FibonacciSphere(2000);
  const Points small =
    (0.05 * shapes::FibonacciSphere(8)).colwise() + Eigen::Vector3d(4.0, 0.0, 0.0);
  const MergedCloud a(Append(sphere, small), 20);
  EXPECT_EQ(a.GetSummary().Outliers, 8);
  const Points large =
    (0.3 * shapes::FibonacciSphere(300)).colwise() + Eigen::Vector3d(4.0, 0.0, 0.0);
  MergedCloud b(Append(sphere, large), 20);
  EXPECT_EQ(b.GetSummary().Outliers, 0);
  const Result r = Solve(b, 3);
  ASSERT_TRUE(r.Spectrum.Outcome.Ok) << r.Spectrum.Outcome.Message;
  // Two zeros, to the solver's accuracy (about 1e-10 |sigma|, sigma = -1 / total area, see
  // lboEigensolver.h), against the unit sphere's lambda_1 = 2.
  EXPECT_LT(std::abs(r.Spectrum.Values[1]), 1e-8 * r.Spectrum.Values[2]);
}

// A filament sticking out of a sphere: its points have collinear neighbourhoods and cells of zero
// area. They are detached, so every remaining mass is positive and the solve succeeds with one
// zero eigenvalue (the rest stays connected).
TEST(Merge, FilamentPointsAreDetached)
{
  const Points sphere = shapes::FibonacciSphere(2000);
  Points filament(3, 100);
  for (Index i = 0; i < 100; ++i)
  {
    filament.col(i) = Eigen::Vector3d(0.0, 0.0, 1.0 + 0.02 * static_cast<double>(i + 1));
  }
  MergedCloud merged(Append(sphere, filament), 20);
  const Result r = Solve(merged, 4);
  EXPECT_GT(merged.GetSummary().Degenerate, 50);
  EXPECT_GE(merged.GetSummary().FirstDegenerate, 2000);
  for (const double a : r.Area)
  {
    EXPECT_GT(a, 0.0);
  }
  ASSERT_TRUE(r.Spectrum.Outcome.Ok) << r.Spectrum.Outcome.Message;
  EXPECT_TRUE(r.Spectrum.Vectors.allFinite());
  EXPECT_GT(r.Spectrum.Values[1], 1e-6);
}

// Expanding and reducing: the shares of each distinct point sum to 1, so reduce(expand(v)) = v and
// the summed expanded areas are the distinct areas.
TEST(Merge, ReduceUndoesExpand)
{
  Points p = Append(shapes::FibonacciSphere(300), shapes::FibonacciSphere(300).leftCols(40));
  p = Append(p, Eigen::Vector3d(0.0, 0.0, 5.0));
  const MergedCloud merged(p, 10);
  const PointMap& map = merged.GetMap();
  ASSERT_EQ(map.Size(), 300);
  const Eigen::MatrixXd v = Eigen::MatrixXd::Random(map.Size(), 2);
  EXPECT_LT((ReduceRows(ExpandRows(v, map), map) - v).cwiseAbs().maxCoeff(), 1e-15);
  std::vector<double> area(static_cast<std::size_t>(map.Size()));
  for (std::size_t j = 0; j < area.size(); ++j)
  {
    area[j] = 1.0 + static_cast<double>(j);
  }
  const std::vector<double> back = SumArea(ExpandArea(area, map), map);
  for (std::size_t j = 0; j < area.size(); ++j)
  {
    EXPECT_NEAR(back[j], area[j], 1e-15 * area[j]);
  }
}

// The spread of points on a segment of length L: L / sqrt(12) along it, nothing across it.
TEST(Merge, PrincipalExtentsOfASegment)
{
  Points p(3, 1001);
  for (Index i = 0; i <= 1000; ++i)
  {
    p.col(i) = Eigen::Vector3d(1.0, 2.0, 2.0) * (static_cast<double>(i) / 1000.0) / 3.0;
  }
  const Eigen::Vector3d e = PrincipalExtents(p);
  // The discrete uniform spread: L sqrt((n + 1) / (12 (n - 1))) for n points.
  EXPECT_NEAR(e[0], std::sqrt(1002.0 / (12.0 * 1000.0)), 1e-12);
  EXPECT_LT(e[1], 1e-7); // the square root of a round-off-sized variance (eps = 2e-16)
}

// The merge is the same whatever the schedule (here: ranges of 7 points run last to first),
// including its parallel near-duplicate scan and background test, and the neighbourhoods it keeps
// are those of its current neighbour structures.
TEST(Merge, ScheduleDoesNotChangeTheMerge)
{
  const ParallelFor backwards = [](Index n, const RangeFunction& kernel)
  {
    for (Index end = n; end > 0; end -= std::min<Index>(end, 7))
    {
      kernel(std::max<Index>(end - 7, 0), end);
    }
    return true;
  };
  const Points clean = shapes::RandomSphere(3000, 11);
  const double h = std::sqrt(4.0 * M_PI / 3000.0);
  Points p = Append(Append(clean, clean.leftCols(40)), clean.middleCols(100, 30));
  for (Index i = 3040; i < 3070; ++i)
  {
    p.col(i) += 1e-8 * h * Eigen::Vector3d(0.3, 1.0, -0.2).normalized();
  }
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> box(-3.0, 3.0);
  Points background(3, 200);
  for (Index i = 0; i < background.cols(); ++i)
  {
    background.col(i) = Eigen::Vector3d(box(rng), box(rng), box(rng));
  }
  p = Append(p, background);
  MergedCloud serial(p, 20);
  MergedCloud scheduled(p, 20, backwards);
  EXPECT_EQ(serial.GetMap().Target, scheduled.GetMap().Target);
  EXPECT_EQ(serial.GetMap().Share, scheduled.GetMap().Share);
  EXPECT_EQ(serial.GetSummary().Background, scheduled.GetSummary().Background);
  EXPECT_GT(serial.GetSummary().Background, 0);
  EXPECT_EQ(serial.GetMap().Size(),
    3200 - serial.GetSummary().Outliers - serial.GetSummary().Background);

  const KnnGraph& graph = scheduled.GetCloud().GetGraph();
  const std::vector<Neighborhood> fresh = Neighborhoods(scheduled.GetPoints(), graph);
  const std::vector<Neighborhood>& kept = scheduled.GetNeighborhoods();
  ASSERT_EQ(kept.size(), fresh.size());
  for (std::size_t i = 0; i < kept.size(); ++i)
  {
    EXPECT_EQ(kept[i].Variances, fresh[i].Variances);
    EXPECT_EQ(kept[i].Offset, fresh[i].Offset);
  }
  EXPECT_EQ(BackgroundOutliers(graph, fresh), BackgroundOutliers(graph, fresh, backwards));

  // The parallel scan finds the near pairs that the grouping merges, and none after the merge.
  const Points nearPairs = Append(clean, p.middleCols(3040, 30));
  const Cloud withPairs(nearPairs, 20);
  const double tolerance = DuplicateTolerance;
  EXPECT_TRUE(
    HasNearDuplicates(withPairs.GetGraph(), withPairs.GetSpacing(), tolerance, backwards));
  EXPECT_EQ(NearDuplicates(withPairs.GetGraph(), withPairs.GetSpacing(), tolerance).Size(), 3000);
  EXPECT_FALSE(
    HasNearDuplicates(graph, scheduled.GetCloud().GetSpacing(), tolerance, backwards));
}

// 10 % uniform background in the bounding box of an 8000-point random sphere (spacing
// h = 0.040, k-th neighbour distance r = 2.55 h): the questionable case. The rounds
// after the first look for background with half the off-plane factor (0.3 r, about 0.8 h) on
// planes fitted without the neighbours far off the first fit, so a background point more than
// 2 h from the sphere is found unless its neighbours hold several others: at most 1 % of the
// background may remain there (measured with seeds 4 and 5: 5 of 800 each; 38 and 30 with the
// untrimmed planes of the earlier rounds). No sphere point is detached (the trimmed fit sees
// the sphere's own plane), and the area left to the kept points off the sphere stays below the
// share they would hold as ordinary samples of it, twice over.
TEST(Merge, NearSurfaceBackgroundRounds)
{
  for (const unsigned seed : { 4u, 5u })
  {
    const Index n = 8000, background = 800;
    Points p(3, n + background);
    p.leftCols(n) = shapes::RandomSphere(n, 9 + seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Index i = n; i < p.cols(); ++i)
    {
      p.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    MergedCloud merged(p, 20);
    const Points& kept = merged.GetPoints();
    const double h = std::sqrt(4.0 * M_PI / static_cast<double>(n));
    Index far = 0, near = 0, onSphere = 0;
    for (Index i = 0; i < kept.cols(); ++i)
    {
      const double distance = std::abs(kept.col(i).norm() - 1.0);
      far += distance > 2.0 * h;
      near += distance > 1e-9 && distance <= 2.0 * h;
      onSphere += distance <= 1e-9;
    }
    EXPECT_EQ(onSphere, n) << "seed " << seed;
    EXPECT_LE(far, background / 100) << "seed " << seed;
    const Cells cells = merged.GetCloud().ComputeCells(merged.GetCloud().ComputeNormals());
    double off = 0.0;
    for (Index i = 0; i < kept.cols(); ++i)
    {
      off += std::abs(kept.col(i).norm() - 1.0) > 1e-9 ? cells.Area[i] : 0.0;
    }
    EXPECT_LT(off, 2.0 * static_cast<double>(far + near) * 4.0 * M_PI / static_cast<double>(n))
      << "seed " << seed << ": " << far << " far and " << near << " near background points kept";
  }
}
