// SPDX-License-Identifier: BSD-3-Clause
#include "lboCloud.h"
#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <thread>

using namespace lbo;

TEST(Neighbors, KnnExcludesSelfAndIsSorted)
{
  const Points p = shapes::RandomSphere(2000, 1);
  NeighborSearch search(p);
  const KnnGraph g = BuildKnnGraph(search, 12);
  ASSERT_EQ(g.K, 12);
  ASSERT_EQ(g.Size(), 2000);
  for (Index i = 0; i < g.Size(); ++i)
  {
    std::set<Index> seen;
    for (Index j = 0; j < g.K; ++j)
    {
      EXPECT_NE(g.Row(i)[j], i);
      seen.insert(g.Row(i)[j]);
      if (j > 0)
      {
        EXPECT_LE(g.Dist2[i * g.K + j - 1], g.Dist2[i * g.K + j]);
      }
    }
    EXPECT_EQ(seen.size(), 12u);
  }
}

TEST(Neighbors, KnnMatchesBruteForce)
{
  const Points p = shapes::RandomSphere(500, 2);
  NeighborSearch search(p);
  const KnnGraph g = BuildKnnGraph(search, 8);
  for (Index i = 0; i < p.cols(); i += 37)
  {
    std::vector<double> d2(static_cast<std::size_t>(p.cols()));
    for (Index j = 0; j < p.cols(); ++j)
    {
      d2[j] = j == i ? 1e300 : (p.col(j) - p.col(i)).squaredNorm();
    }
    std::sort(d2.begin(), d2.end());
    EXPECT_NEAR(g.FarthestDist2(i), d2[7], 1e-14);
  }
}

// The pruned search gives exactly the largest k-th distance of the graph, on a cloud whose
// largest one is a lone point far out and with coincident points (the point itself need not come
// first), serially and on threads.
TEST(Neighbors, LargestKthDistanceEqualsGraph)
{
  Points p = shapes::RandomSphere(3000, 3);
  p.col(17) *= 1.5; // a point off the sphere: the largest k-th distance
  for (Index j = 100; j < 130; ++j)
  {
    p.col(j) = p.col(99); // 31 coincident points: their 12-th distance is 0
  }
  NeighborSearch search(p);
  for (const Index k : { Index(1), Index(12), Index(40) })
  {
    const KnnGraph g = BuildKnnGraph(search, k);
    double largest = 0.0;
    for (Index i = 0; i < g.Size(); ++i)
    {
      largest = std::max(largest, g.FarthestDist2(i));
    }
    EXPECT_EQ(LargestKthDistance(search, k), std::sqrt(largest)) << "k = " << k;
    const ParallelFor threads = [](Index n, const RangeFunction& body) {
      std::thread a(body, 0, n / 3);
      std::thread b(body, n / 3, 2 * n / 3);
      body(2 * n / 3, n);
      a.join();
      b.join();
      return true;
    };
    EXPECT_EQ(LargestKthDistance(search, k, threads), std::sqrt(largest)) << "k = " << k;
  }
  EXPECT_EQ(search.CountCloser(p.col(99), 1e-30, 100), 31); // point 99 and its 30 copies
  EXPECT_EQ(search.CountCloser(p.col(99), 1e-30, 5), 5);
}

// On a square grid most points have several neighbours at the k-th distance. The rows must not
// depend on the k-d tree's order of visit: the same grid with far points added (another tree, as
// a rank's piece is another tree than the whole cloud's) gives the grid points the same rows.
TEST(Neighbors, TiesAtTheCutDoNotDependOnTheTree)
{
  const Index side = 40;
  Points grid(3, side * side);
  for (Index i = 0; i < side * side; ++i)
  {
    // Integer coordinates: the distances are exact, so equal ones are equal.
    grid.col(i) = Eigen::Vector3d(static_cast<double>(i % side), static_cast<double>(i / side), 0.0);
  }
  Points more(3, grid.cols() + 700);
  more.leftCols(grid.cols()) = grid;
  more.rightCols(700) = shapes::RandomSphere(700, 5).array() + 300.0;
  NeighborSearch a(grid), b(more);
  for (const Index k : { Index(6), Index(10), Index(16) }) // cuts inside the rings 4+4, 4, 8
  {
    const KnnGraph ga = BuildKnnGraph(a, k), gb = BuildKnnGraph(b, k);
    Index ties = 0, differing = 0;
    for (Index i = 0; i < grid.cols(); ++i)
    {
      std::vector<double> d2;
      for (Index j = 0; j < grid.cols(); ++j)
      {
        d2.push_back((grid.col(j) - grid.col(i)).squaredNorm());
      }
      std::sort(d2.begin(), d2.end());
      ties += d2[k] == d2[k + 1] ? 1 : 0; // d2[0] is the point itself
      for (Index j = 0; j < k; ++j)
      {
        differing += ga.Row(i)[j] != gb.Row(i)[j] ? 1 : 0;
        EXPECT_EQ(ga.Dist2[i * k + j], d2[j + 1]);
      }
    }
    EXPECT_GT(ties, grid.cols() / 2) << "k = " << k; // the test has ties to break
    EXPECT_EQ(differing, 0) << "k = " << k;
  }
}

TEST(Neighbors, KClampedToPointCount)
{
  const Points p = shapes::FibonacciSphere(6);
  NeighborSearch search(p);
  EXPECT_EQ(BuildKnnGraph(search, 20).K, 5);
}

// A disk of radius r holds about pi r^2 / h^2 points, up to the points near its rim: the band of
// width h around the rim holds 2 pi r / h of them, and at most half of that band can fall on the
// wrong side, so for k = 20 (r = 2.6 h) the count k + 1/2 is off by at most about pi r / h = 8
// points: 40 % in r_k^2, 20 % in h_p at any single point. The rim errors average out over many
// points: for the median 5 % is allowed.
TEST(Neighbors, SpacingOfUniformSphere)
{
  const Index n = 8000;
  const Points p = shapes::FibonacciSphere(n);
  const Cloud cloud(p, 20);
  const double expected = std::sqrt(4.0 * M_PI / static_cast<double>(n));
  EXPECT_NEAR(Median(cloud.GetSpacing()) / expected, 1.0, 0.05);
  for (const double h : cloud.GetSpacing())
  {
    EXPECT_NEAR(h / expected, 1.0, 0.20);
  }
}

TEST(Neighbors, SpacingScalesWithCloud)
{
  const Points p = shapes::RandomSphere(3000, 3);
  const Points q = 1e3 * p;
  const Cloud a(p, 20), b(q, 20);
  for (std::size_t i = 0; i < a.GetSpacing().size(); ++i)
  {
    EXPECT_NEAR(b.GetSpacing()[i] / (1e3 * a.GetSpacing()[i]), 1.0, 1e-12);
  }
}
