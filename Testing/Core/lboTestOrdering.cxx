// SPDX-License-Identifier: BSD-3-Clause
// The fill-reducing ordering from the points (lboOrdering.h) and its use by CHOLMOD's
// factorizations: a permutation, its fill against CHOLMOD's own ordering, the same eigenvalues
// and solutions, and degenerate inputs.
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboOrdering.h"
#include "lboSolve.h"

#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

using namespace lbo;

namespace
{
struct Operator
{
  Points P;
  SparseMatrix S;
  std::vector<double> Area;
};

// The finite-volume operator of a cloud (k = 20), as the filters build it.
Operator FiniteVolume(const Points& p)
{
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true;
  const Cells cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
  return { p, cloud.FiniteVolumeStiffness(cells), cells.Area };
}

// A + t S with t = the squared mean spacing: the heat method's first matrix.
SparseMatrix HeatMatrix(const Operator& op)
{
  const double total = std::accumulate(op.Area.begin(), op.Area.end(), 0.0);
  return MassPlusStiffness(op.S, op.Area, 1.0, total / static_cast<double>(op.Area.size()));
}

const Operator& Sphere()
{
  static const Operator op = FiniteVolume(shapes::RandomSphere(8000, 3));
  return op;
}

// A graph Laplacian with random edges (each row to `degree` random others), plus the identity:
// a pattern that planes cannot cut when every point is at the same place.
SparseMatrix RandomGraph(Index n, int degree, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<Index> pick(0, n - 1);
  std::vector<Eigen::Triplet<double>> t;
  for (Index i = 0; i < n; ++i)
  {
    t.emplace_back(i, i, 1.0);
    for (int k = 0; k < degree; ++k)
    {
      const Index j = pick(rng);
      if (j != i)
      {
        t.emplace_back(i, j, -1.0);
        t.emplace_back(j, i, -1.0);
        t.emplace_back(i, i, 1.0);
        t.emplace_back(j, j, 1.0);
      }
    }
  }
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

// Solves m x = b with and without the coordinates and checks both against b: the relative
// residual of a backward-stable Cholesky solve is a modest multiple of eps times cond(m); these
// matrices (a diagonally dominant mass plus a small multiple of S) have cond(m) below 1e3.
void ExpectSameSolutions(const SparseMatrix& m, const Points* p, OrderingType expected)
{
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(m.rows(), 2);
  SpdSolver ordered;
  ordered.Coordinates = p;
  ordered.Ordering = OrderingType::Coordinates; // whatever the size
  ASSERT_TRUE(ordered.Compute(m).Ok);
  EXPECT_EQ(ordered.Statistics().Ordering, expected);
  SpdSolver own;
  own.Ordering = OrderingType::Cholmod;
  ASSERT_TRUE(own.Compute(m).Ok);
  const Eigen::MatrixXd x = ordered.Solve(b);
  const Eigen::MatrixXd y = own.Solve(b);
  EXPECT_LT((m * x - b).norm() / b.norm(), 1e-12);
  EXPECT_LT((m * y - b).norm() / b.norm(), 1e-12);
  EXPECT_LT((x - y).norm() / y.norm(), 1e-11);
}
}

TEST(Ordering, IsAPermutationAndDeterministic)
{
  const Operator& op = Sphere();
  const Dissection d = CoordinateDissection(op.P, op.S);
  const Index n = op.S.rows();
  EXPECT_TRUE(IsPermutation(d.Permutation, n));
  EXPECT_GT(d.Parts, n / DefaultLeafSize);
  EXPECT_LE(d.LargestLeaf, DefaultLeafSize);
  // Parts are numbered in elimination order: the permutation visits them ascending.
  for (Index k = 1; k < n; ++k)
  {
    ASSERT_LE(d.Part[d.Permutation[k - 1]], d.Part[d.Permutation[k]]) << k;
  }
  // Nested dissection: rows of two different parts are coupled only when the later part is a
  // separator (an ancestor of the earlier one), so no leaf fills into another.
  ASSERT_EQ(static_cast<Index>(d.IsSeparator.size()), d.Parts);
  Index coupled = 0;
  for (Index j = 0; j < n; ++j)
  {
    for (SparseMatrix::InnerIterator it(op.S, j); it; ++it)
    {
      const int a = d.Part[it.row()];
      const int b = d.Part[j];
      if (a != b)
      {
        ++coupled;
        ASSERT_TRUE(d.IsSeparator[std::max(a, b)]) << it.row() << " " << j;
      }
    }
  }
  EXPECT_GT(coupled, 0);
  EXPECT_GT(d.Separators, 0);
  EXPECT_LT(d.Separators, n / 2);
  const Dissection again = CoordinateDissection(op.P, op.S);
  EXPECT_EQ(d.Permutation, again.Permutation);
  EXPECT_EQ(d.Part, again.Part);
}

TEST(Ordering, FillNotAboveCholmods)
{
  if (!HaveCholmod())
  {
    GTEST_SKIP() << "built without CHOLMOD";
  }
  // CHOLMOD's own ordering is AMD at this size, within a few percent of METIS's fill on a cloud
  // numbered at random; the planes' separators are a band about one coupling wide, wider than
  // METIS's refined ones, and the small sizes' fill is all in separators of a few levels. Stated
  // margin: 20 % above AMD at 8000 points (the dissection overtakes AMD at larger sizes, where
  // OrderingType::Automatic uses it).
  const Operator& op = Sphere();
  const SparseMatrix m = HeatMatrix(op);
  SpdSolver ordered;
  ordered.Coordinates = &op.P;
  ordered.Ordering = OrderingType::Coordinates;
  ASSERT_TRUE(ordered.Compute(m).Ok);
  SpdSolver own;
  own.Coordinates = &op.P;
  own.Ordering = OrderingType::Cholmod;
  ASSERT_TRUE(own.Compute(m).Ok);
  EXPECT_EQ(ordered.Statistics().Ordering, OrderingType::Coordinates);
  EXPECT_EQ(own.Statistics().Ordering, OrderingType::Cholmod);
  const double lower = static_cast<double>(m.nonZeros() + m.rows()) / 2.0; // L's least
  EXPECT_GE(ordered.Statistics().FactorEntries, lower);
  EXPECT_GE(own.Statistics().FactorEntries, lower);
  EXPECT_LE(ordered.Statistics().FactorEntries, 1.2 * own.Statistics().FactorEntries);
  // Automatic at this size: CHOLMOD's own.
  SpdSolver automatic;
  automatic.Coordinates = &op.P;
  ASSERT_TRUE(automatic.Compute(m).Ok);
  EXPECT_EQ(automatic.Statistics().Ordering, OrderingType::Cholmod);
  EXPECT_EQ(automatic.Statistics().FactorEntries, own.Statistics().FactorEntries);
  EXPECT_GT(ordered.Statistics().FactorFlops, ordered.Statistics().FactorEntries);
  EXPECT_GE(ordered.Statistics().AnalysisSeconds, 0.0);
  EXPECT_GE(ordered.Statistics().FactorizationSeconds, 0.0);
}

namespace
{
// The eigenvalues with either ordering, for every path that factorizes with CHOLMOD: the block
// solver, spectrum slicing (a Cholesky and shifted LDL^T factorizations) and Spectra.
void ExpectSameSpectrum(Index nev, EigensolverType solver, Index pairsPerSlice)
{
  const Operator& op = Sphere();
  const Eigen::Map<const Eigen::VectorXd> mass(op.Area.data(), op.S.rows());
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  options.Eigensolver = solver;
  options.PairsPerSlice = pairsPerSlice;
  options.Coordinates = &op.P;
  options.Ordering = OrderingType::Coordinates;
  const EigenResult ordered = SmallestEigenpairs(op.S, mass, options);
  options.Ordering = OrderingType::Cholmod;
  const EigenResult own = SmallestEigenpairs(op.S, mass, options);
  ASSERT_TRUE(ordered.Outcome.Ok) << ordered.Outcome.Message;
  ASSERT_TRUE(own.Outcome.Ok) << own.Outcome.Message;
  ASSERT_EQ(ordered.Values.size(), nev);
  ASSERT_EQ(own.Values.size(), nev);
  if (HaveCholmod())
  {
    EXPECT_EQ(ordered.Statistics.Ordering, OrderingType::Coordinates);
    EXPECT_EQ(own.Statistics.Ordering, OrderingType::Cholmod);
    EXPECT_GT(ordered.Statistics.FactorEntries, 0.0);
  }
  // Relative to lambda_1 for the zero mode (exactly 0 with the block solver's deflation).
  const double floor = own.Values[1];
  for (Index k = 0; k < nev; ++k)
  {
    EXPECT_LE(std::abs(ordered.Values[k] - own.Values[k]),
      1e-10 * std::max(std::abs(own.Values[k]), floor))
      << "k = " << k;
  }
}
}

TEST(Ordering, EigenvaluesEqualCholmodsBlock)
{
  ExpectSameSpectrum(25, EigensolverType::Block, 0);
}

TEST(Ordering, EigenvaluesEqualCholmodsSlicing)
{
  ExpectSameSpectrum(40, EigensolverType::Block, 16);
}

TEST(Ordering, EigenvaluesEqualCholmodsSpectra)
{
  ExpectSameSpectrum(16, EigensolverType::Spectra, 0);
}

TEST(Ordering, SpdSolverSolutionsEqual)
{
  const Operator& op = Sphere();
  ExpectSameSolutions(HeatMatrix(op), &op.P,
    HaveCholmod() ? OrderingType::Coordinates : OrderingType::Cholmod);
}

TEST(Ordering, DegenerateInputs)
{
  const OrderingType used = HaveCholmod() ? OrderingType::Coordinates : OrderingType::Cholmod;
  // One row and two rows: one leaf.
  for (const Index n : { Index(1), Index(2) })
  {
    const Points p = Points::Zero(3, n);
    SparseMatrix m = shapes::PathLaplacian(n);
    for (Index i = 0; i < n; ++i)
    {
      m.coeffRef(i, i) += 1.0;
    }
    const Dissection d = CoordinateDissection(p, m);
    EXPECT_TRUE(IsPermutation(d.Permutation, n));
    EXPECT_EQ(d.Parts, 1);
    ExpectSameSolutions(m, &p, used);
  }
  const Index n = 4 * DefaultLeafSize;
  // Every point at the same place: the ties are split by row number, which does not separate a
  // random graph well, but the ordering is still a permutation and the solve the same.
  {
    const Points p = Points::Constant(3, n, 0.5);
    const SparseMatrix m = RandomGraph(n, 3, 7);
    const Dissection d = CoordinateDissection(p, m);
    EXPECT_TRUE(IsPermutation(d.Permutation, n));
    ExpectSameSolutions(m, &p, used);
  }
  // A path numbered along itself at one place: the ties are split by row number, which cuts it.
  {
    const Points p = Points::Zero(3, n);
    SparseMatrix m = shapes::PathLaplacian(n);
    for (Index i = 0; i < n; ++i)
    {
      m.coeffRef(i, i) += 1.0;
    }
    const Dissection d = CoordinateDissection(p, m);
    EXPECT_TRUE(IsPermutation(d.Permutation, n));
    EXPECT_LE(d.LargestLeaf, DefaultLeafSize);
    ExpectSameSolutions(m, &p, used);
  }
  // A disconnected graph: two spheres apart, and a sphere whose points have no edges at all.
  {
    Points two(3, n);
    two.leftCols(n / 2) = shapes::RandomSphere(n / 2, 1);
    two.rightCols(n / 2) = shapes::RandomSphere(n / 2, 2).array() + 3.0;
    const Operator op = FiniteVolume(two);
    const Dissection d = CoordinateDissection(op.P, op.S);
    EXPECT_TRUE(IsPermutation(d.Permutation, n));
    ExpectSameSolutions(HeatMatrix(op), &op.P, used);
    const SparseMatrix diagonal = MassPlusStiffness(op.S, op.Area, 1.0, 0.0).pruned();
    EXPECT_TRUE(IsPermutation(CoordinateDissection(op.P, diagonal).Permutation, n));
    ExpectSameSolutions(diagonal, &op.P, used);
  }
  // No coordinates, too few, or not finite: CHOLMOD's own ordering.
  {
    const Operator& op = Sphere();
    const SparseMatrix m = HeatMatrix(op);
    ExpectSameSolutions(m, nullptr, OrderingType::Cholmod);
    const Points fewer = op.P.leftCols(op.P.cols() - 1);
    ExpectSameSolutions(m, &fewer, OrderingType::Cholmod);
    EXPECT_TRUE(CoordinateDissection(fewer, m).Permutation.empty());
    Points bad = op.P;
    bad(1, 17) = std::numeric_limits<double>::quiet_NaN();
    ExpectSameSolutions(m, &bad, OrderingType::Cholmod);
    EXPECT_TRUE(CoordinateDissection(bad, m).Permutation.empty());
  }
}
