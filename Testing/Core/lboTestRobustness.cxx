// SPDX-License-Identifier: BSD-3-Clause
// The core on hard input: cancelling and failing eigensolves, the memory estimate, tiny and huge
// scales and large offsets.
#include "lboCloud.h"
#include "lboDimension.h"
#include "lboEigensolver.h"
#include "lboMemory.h"
#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <random>

using namespace lbo;

namespace
{

struct Spectrum
{
  std::vector<double> Area;
  EigenResult Result;
};

Spectrum Solve(const Points& p, bool heatKernel, Index nev = 10)
{
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true;
  const Cells cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
  const SparseMatrix s =
    heatKernel ? cloud.HeatKernelStiffness(cells.Area) : cloud.FiniteVolumeStiffness(cells);
  EigenOptions eigen;
  eigen.NumberOfEigenpairs = nev;
  return { cells.Area,
    SmallestEigenpairs(s, Eigen::Map<const Eigen::VectorXd>(cells.Area.data(), p.cols()), eigen) };
}
}

// The abort callback is polled before every solve: the solve stops at the first poll that says
// so, with the outcome "cancelled".
TEST(EigensolverRobustness, AbortStopsAtTheNextSolve)
{
  EigenOptions options;
  options.NumberOfEigenpairs = 10;
  int polls = 0;
  options.Abort = [&polls]() { return ++polls > 5; };
  const EigenResult r =
    SmallestEigenpairs(shapes::PathLaplacian(3000), Eigen::VectorXd::Ones(3000), options);
  EXPECT_FALSE(r.Outcome.Ok);
  EXPECT_EQ(r.Outcome.Message, "cancelled");
  EXPECT_EQ(polls, 6);
}

// Out of restarts: the message says how many pairs converged and how many restarts were made,
// for both solvers (the block solver with a basis of only two blocks beyond the wanted pairs).
TEST(EigensolverRobustness, NonConvergenceSaysWhatWasReached)
{
  for (const EigensolverType type : { EigensolverType::Block, EigensolverType::Spectra })
  {
    EigenOptions options;
    options.NumberOfEigenpairs = 12;
    options.MaxIterations = 1;
    options.Tolerance = 1e-15;
    options.Eigensolver = type;
    options.MaxBasis = 12 + 16;
    const EigenResult r =
      SmallestEigenpairs(shapes::PathLaplacian(3000), Eigen::VectorXd::Ones(3000), options);
    ASSERT_FALSE(r.Outcome.Ok);
    EXPECT_NE(r.Outcome.Message.find("converged on"), std::string::npos) << r.Outcome.Message;
    EXPECT_NE(r.Outcome.Message.find("of 12 eigenpairs in"), std::string::npos) << r.Outcome.Message;
    EXPECT_NE(r.Outcome.Message.find("(limit 1"), std::string::npos) << r.Outcome.Message;
  }
}

// A zero, negative or NaN mass, or one of the wrong size, is refused, on both paths.
TEST(EigensolverRobustness, RejectsBadMass)
{
  for (const Index n : { 50, 3000 })
  {
    const SparseMatrix s = shapes::PathLaplacian(n);
    for (const double bad : { 0.0, -1.0, std::nan("") })
    {
      Eigen::VectorXd mass = Eigen::VectorXd::Ones(n);
      mass[n / 2] = bad;
      EXPECT_FALSE(SmallestEigenpairs(s, mass).Outcome.Ok) << n << " " << bad;
    }
    EXPECT_FALSE(SmallestEigenpairs(s, Eigen::VectorXd::Ones(n - 1)).Outcome.Ok);
  }
}

// Scaling by s: areas times s^2 and eigenvalues times 1/s^2, at s = 1e-6 and 1e6 and for both
// operators. s p is s times p up to one rounding (relative 1e-16, which moves the cells by about
// that much: 1e-12 with a margin for near-degenerate Voronoi vertices); the solver converges to
// 1e-10 relative, which was 1e-4 at s = 1e-6 before the mass was normalised.
TEST(ScaleAndOffset, ScaleLaw)
{
  const Points p = shapes::RandomSphere(3000, 9);
  for (const bool heat : { false, true })
  {
    const Spectrum base = Solve(p, heat);
    ASSERT_TRUE(base.Result.Outcome.Ok);
    for (const double s : { 1e-6, 1e6 })
    {
      const Spectrum scaled = Solve(s * p, heat);
      ASSERT_TRUE(scaled.Result.Outcome.Ok) << scaled.Result.Outcome.Message;
      for (std::size_t i = 0; i < base.Area.size(); ++i)
      {
        EXPECT_NEAR(scaled.Area[i] / (s * s * base.Area[i]), 1.0, 1e-12) << "point " << i;
      }
      for (Index k = 1; k < 10; ++k)
      {
        EXPECT_NEAR(scaled.Result.Values[k] * s * s / base.Result.Values[k], 1.0, 1e-9)
          << s << " " << k;
      }
    }
  }
}

// A cloud translated by 1e6 (times its scale) gives the results of the same points translated
// back: the offset costs nothing beyond the rounding of the translated coordinates themselves.
// q - T is exact (Sterbenz), so both clouds hold the same geometry; differences of nearby points
// are exact in both, and what remains is the round-off of sums like the PCA centroid, relative
// eps |T| / h = 2.2e-16 1.7e6 / 0.065 = 6e-9 in the worst case (measured: 5e-15).
TEST(ScaleAndOffset, LargeOffsets)
{
  const Points p = shapes::RandomSphere(3000, 9);
  for (const double s : { 1e-6, 1.0, 1e6 })
  {
    const Eigen::Vector3d offset = 1e6 * s * Eigen::Vector3d(1.0, -1.0, 1.0);
    const Points q = (s * p).colwise() + offset;
    const Points back = q.colwise() - offset;
    for (const bool heat : { false, true })
    {
      const Spectrum a = Solve(q, heat), b = Solve(back, heat);
      ASSERT_TRUE(a.Result.Outcome.Ok && b.Result.Outcome.Ok);
      for (std::size_t i = 0; i < a.Area.size(); ++i)
      {
        EXPECT_NEAR(a.Area[i] / b.Area[i], 1.0, 1e-8) << "point " << i;
      }
      for (Index k = 1; k < 10; ++k)
      {
        EXPECT_NEAR(a.Result.Values[k] / b.Result.Values[k], 1.0, 1e-8) << s << " " << k;
      }
    }
  }
}

// Thousands of eigenvectors of a million points: every part as lboMemory.h states it.
TEST(Memory, MillionPointsThousandsOfEigenpairs)
{
  const MemoryEstimate m = EstimateEigenMemory(
    1000000, 2000, FiniteVolumeEntriesPerRow, 1000000, EigensolverType::Spectra);
  EXPECT_DOUBLE_EQ(m.Vectors, 8.0 * 2000 * 3e6);
  EXPECT_DOUBLE_EQ(m.Basis, 8.0 * 1e6 * 4001);
  // The block solver's basis with one shift: 2 nev columns and two blocks of 8.
  EXPECT_DOUBLE_EQ(EstimateEigenMemory(1000000, 2000, FiniteVolumeEntriesPerRow, 1000000,
                     EigensolverType::Block, 1000000).Basis, 8.0 * 1e6 * 4016);
  // Spectrum slicing (automatic above 500 pairs, 250 per slice): one slice's basis (2 per and
  // two blocks) and 3 per columns of locked pairs and Ritz vectors; the accepted pairs (nev + per
  // columns) and the output arrays.
  const MemoryEstimate sliced = EstimateEigenMemory(1000000, 2000, FiniteVolumeEntriesPerRow, 1000000);
  EXPECT_DOUBLE_EQ(sliced.Basis, 8.0 * 1e6 * (500 + 16 + 750));
  EXPECT_DOUBLE_EQ(sliced.Vectors, 8.0 * 1e6 * (2250 + 2000));
  EXPECT_DOUBLE_EQ(m.Operator, 48.0 * 1e6 * FiniteVolumeEntriesPerRow);
  EXPECT_NEAR(m.Factorization, 10.0 * 0.6 * 8.0 * 1e6 * std::log2(1e6), 1.0);
  EXPECT_GT(m.Total(), 80e9);
  // Twenty pairs of the same cloud fit in a few GB.
  EXPECT_LT(EstimateEigenMemory(1000000, 20, FiniteVolumeEntriesPerRow, 1000000,
              EigensolverType::Spectra).Total(), 3e9);
  // The block solver's larger basis (84 + 16 columns, 0.8 GB) still fits in a few GB.
  EXPECT_LT(EstimateEigenMemory(1000000, 20, FiniteVolumeEntriesPerRow, 1000000).Total(), 4e9);
}

// Small problems and nev >= N / 2 take the dense path: three N x N matrices.
TEST(Memory, DensePath)
{
  EXPECT_DOUBLE_EQ(EstimateEigenMemory(400, 5, 8.0, 400).Factorization, 3.0 * 8.0 * 400 * 400);
  EXPECT_DOUBLE_EQ(EstimateEigenMemory(20000, 10000, 8.0, 20000).Factorization, 3.0 * 8.0 * 4e8);
  EXPECT_DOUBLE_EQ(EstimateEigenMemory(20000, 10000, 8.0, 20000).Basis, 0.0);
}

// The heat kernel's entries per row: the points in the disk of radius^2 4 t s_c, 4 pi s_c t / h^2
// of them on a flat sampling of spacing h, plus the diagonal. On the unit sphere the cap within
// chord r has area pi r^2 exactly (Archimedes), so the count is off only by the spacing estimate
// h (within 5 %, see Core.Neighbors.SpacingOfUniformSphere): 10 % in h^2.
TEST(Memory, HeatKernelEntriesPerRow)
{
  const Points p = shapes::FibonacciSphere(8000);
  const Cloud cloud(p, 20);
  const double h = Median(cloud.GetSpacing());
  const double t = h * h;
  const std::vector<double> area(8000, 4.0 * M_PI / 8000.0);
  const SparseMatrix s = cloud.HeatKernelStiffness(area);
  const double measured = static_cast<double>(s.nonZeros()) / 8000.0;
  EXPECT_NEAR(HeatKernelEntriesPerRow(t, 9.0, h, 8000) / measured, 1.0, 0.1);
  EXPECT_EQ(HeatKernelEntriesPerRow(1e9, 9.0, h, 8000), 8000.0);
}

TEST(Memory, PhysicalMemoryAndFormat)
{
  EXPECT_GT(PhysicalMemory(), 1e8); // any machine that runs the tests has more than 100 MB
  EXPECT_EQ(FormatBytes(512.0), "512 bytes");
  EXPECT_EQ(FormatBytes(1.5e9), "1.5 GB");
  EXPECT_EQ(FormatBytes(96e9), "96 GB");
}

// The local dimension (lboDimension.h): a sphere and a torus look like surfaces at every point, a
// square folded by 90 degrees too (its crease points see two perpendicular half-disks, l3 / l2 =
// 0.28 in the continuum, below VolumeRatio); a circle and a helix like curves at every point; a 10^3 lattice
// like a volume at least at its 8^3 interior points (their 20 nearest neighbours are the 6 face,
// 12 edge and 2 of the 8 corner neighbours: a nearly isotropic spread).
TEST(Dimension, CurvesSurfacesVolumes)
{
  const auto count = [](const Points& p)
  {
    const Cloud cloud(p, 20);
    return CountShapes(Neighborhoods(p, cloud.GetGraph()));
  };
  for (const Points& p : { shapes::FibonacciSphere(2000), shapes::RandomSphere(3000, 2),
         shapes::RandomTorus(3000, 1.0, 0.4, 3) })
  {
    const ShapeCount c = count(p);
    EXPECT_EQ(c.Curve + c.Volume, 0) << c.Curve << " curve-like, " << c.Volume << " volume-like";
  }
  const ShapeCount folded = count(shapes::FoldedSquare(40, 0.5 * M_PI));
  EXPECT_EQ(folded.Curve + folded.Volume, 0);
  Points circle(3, 1000), helix(3, 1000), lattice(3, 1000);
  for (Index i = 0; i < 1000; ++i)
  {
    const double a = 2.0 * M_PI * static_cast<double>(i) / 1000.0;
    circle.col(i) = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    helix.col(i) = Eigen::Vector3d(std::cos(4.0 * a), std::sin(4.0 * a), 0.5 * a);
    lattice.col(i) = Eigen::Vector3d(static_cast<double>(i % 10), static_cast<double>(i / 10 % 10),
      static_cast<double>(i / 100));
  }
  EXPECT_EQ(count(circle).Curve, 1000);
  EXPECT_EQ(count(helix).Curve, 1000);
  EXPECT_GE(count(lattice).Volume, 512);
}

// Sparse uniform background in the bounding box of a sphere of 4000 points (h = 0.056, k-th
// neighbour distance r = 2.55 h = 0.14): every background point farther than 4 r from the
// sphere is flagged (measured: 8 of the 400 between 2 r and 3.6 r are not, where a mix of sphere
// and background neighbours hides them), and no sphere point is (false positives on ordinary
// clouds: Merge.OrdinaryCloudsAreUnchanged).
TEST(Dimension, BackgroundOutliers)
{
  const Points sphere = shapes::RandomSphere(4000, 5);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Points p(3, 4400);
  p.leftCols(4000) = sphere;
  for (Index i = 4000; i < 4400; ++i)
  {
    p.col(i) = Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  const Cloud cloud(p, 20);
  const std::vector<Index> flagged =
    BackgroundOutliers(cloud.GetGraph(), Neighborhoods(p, cloud.GetGraph()));
  std::vector<unsigned char> isFlagged(4400, 0);
  for (const Index i : flagged)
  {
    isFlagged[i] = 1;
  }
  const double r = 2.55 * std::sqrt(4.0 * M_PI / 4000.0);
  Index missed = 0, wrong = 0;
  for (Index i = 0; i < 4400; ++i)
  {
    const double distance = std::abs(p.col(i).norm() - 1.0);
    missed += i >= 4000 && distance > 4.0 * r && !isFlagged[i];
    wrong += i < 4000 && isFlagged[i];
  }
  EXPECT_EQ(missed, 0);
  EXPECT_EQ(wrong, 0);
}

// The neighbour structures' estimate: (16 k + 240) bytes per point.
TEST(Memory, Cloud)
{
  EXPECT_DOUBLE_EQ(EstimateCloudMemory(1000000, 20).Total(), 560e6);
}
