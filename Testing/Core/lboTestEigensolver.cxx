// SPDX-License-Identifier: BSD-3-Clause
#include "lboEigensolver.h"

#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <vector>

using namespace lbo;

namespace
{

void CheckPath(Index n, Index nev, double massScale)
{
  const SparseMatrix s = shapes::PathLaplacian(n);
  const Eigen::VectorXd mass = Eigen::VectorXd::Constant(n, massScale);
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  const EigenResult r = SmallestEigenpairs(s, mass, options);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  ASSERT_EQ(r.Values.size(), nev);
  for (Index k = 0; k < nev; ++k)
  {
    const double exact = (2.0 - 2.0 * std::cos(M_PI * static_cast<double>(k) / static_cast<double>(n))) / massScale;
    EXPECT_NEAR(r.Values[k], exact, 1e-9 * (1.0 + exact)) << "k = " << k;
  }
  const Eigen::MatrixXd gram = r.Vectors.transpose() * mass.asDiagonal() * r.Vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), 1e-8);
}
}

TEST(Eigensolver, PathGraphDense)
{
  CheckPath(60, 10, 1.0);
}

TEST(Eigensolver, PathGraphSparse)
{
  CheckPath(3000, 12, 1.0);
}

TEST(Eigensolver, PathGraphWithMass)
{
  CheckPath(2000, 8, 1e-4);
}

TEST(Eigensolver, DisconnectedComponentsGiveSeveralZeros)
{
  // Two paths side by side: two zero eigenvalues.
  const Index n = 1000;
  const SparseMatrix a = shapes::PathLaplacian(n);
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < a.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(a, k); it; ++it)
    {
      t.emplace_back(it.row(), it.col(), it.value());
      t.emplace_back(it.row() + n, it.col() + n, it.value());
    }
  }
  SparseMatrix s(2 * n, 2 * n);
  s.setFromTriplets(t.begin(), t.end());
  EigenOptions options;
  options.NumberOfEigenpairs = 4;
  const EigenResult r = SmallestEigenpairs(s, Eigen::VectorXd::Ones(2 * n), options);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  EXPECT_NEAR(r.Values[0], 0.0, 1e-10);
  EXPECT_NEAR(r.Values[1], 0.0, 1e-10);
  EXPECT_GT(r.Values[2], 1e-7);
}

TEST(Eigensolver, RejectsBadCounts)
{
  const SparseMatrix s = shapes::PathLaplacian(10);
  EigenOptions options;
  options.NumberOfEigenpairs = 0;
  EXPECT_FALSE(SmallestEigenpairs(s, Eigen::VectorXd::Ones(10), options).Outcome.Ok);
  options.NumberOfEigenpairs = 11;
  EXPECT_FALSE(SmallestEigenpairs(s, Eigen::VectorXd::Ones(10), options).Outcome.Ok);
}

TEST(Eigensolver, SignIsFixed)
{
  const EigenResult r = SmallestEigenpairs(shapes::PathLaplacian(500), Eigen::VectorXd::Ones(500));
  ASSERT_TRUE(r.Outcome.Ok);
  for (Index j = 0; j < r.Vectors.cols(); ++j)
  {
    Index at = 0;
    r.Vectors.col(j).cwiseAbs().maxCoeff(&at);
    EXPECT_GT(r.Vectors(at, j), 0.0);
  }
}
