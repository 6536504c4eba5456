// SPDX-License-Identifier: BSD-3-Clause
// The Dirichlet boundary condition (lboBoundary.h, EigenOptions::Dirichlet): the reduction on
// exact matrices, and the spectra of the unit disk and hemisphere against their analytic values.
#include "lboBoundary.h"
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace lbo;

namespace
{
// Two paths of n nodes, the second one's nodes n .. 2n - 1.
SparseMatrix TwoPaths(Index n)
{
  const SparseMatrix one = shapes::PathLaplacian(n);
  std::vector<Eigen::Triplet<double>> t;
  for (Index c = 0; c < 2; ++c)
  {
    for (Index k = 0; k < one.outerSize(); ++k)
    {
      for (SparseMatrix::InnerIterator it(one, k); it; ++it)
      {
        t.emplace_back(it.row() + c * n, it.col() + c * n, it.value());
      }
    }
  }
  SparseMatrix s(2 * n, 2 * n);
  s.setFromTriplets(t.begin(), t.end());
  return s;
}

// The target: every one of the first ten within 1 % of the analytic value.
constexpr double Target = 0.01;
}

TEST(Boundary, RestrictSymmetricKeepsTheFreeBlock)
{
  const SparseMatrix s = TwoPaths(5);
  const std::vector<unsigned char> fixed = { 1, 0, 0, 1, 0, 0, 0, 1, 0, 0 };
  const std::vector<Index> free = FreeRows(fixed);
  ASSERT_EQ(free, (std::vector<Index>{ 1, 2, 4, 5, 6, 8, 9 }));
  const SparseMatrix r = RestrictSymmetric(s, free);
  const Eigen::MatrixXd dense(s), reduced(r);
  ASSERT_EQ(reduced.rows(), 7);
  for (Index i = 0; i < 7; ++i)
  {
    for (Index j = 0; j < 7; ++j)
    {
      EXPECT_EQ(reduced(i, j), dense(free[i], free[j])) << i << "," << j;
    }
  }
}

TEST(Boundary, ComponentsWithoutBoundary)
{
  const SparseMatrix s = TwoPaths(4);
  std::vector<unsigned char> fixed(8, 0);
  EXPECT_EQ(ComponentsWithoutBoundary(s, fixed), 2);
  fixed[5] = 1;
  EXPECT_EQ(ComponentsWithoutBoundary(s, fixed), 1);
  fixed[0] = 1;
  EXPECT_EQ(ComponentsWithoutBoundary(s, fixed), 0);
}

// A path held at 0 at both ends is the second-difference matrix tridiag(-1, 2, -1) of the n - 2
// inner nodes: eigenvalues 2 - 2 cos(pi k / (n - 1)), k = 1 .. n - 2, exactly, and no zero; a
// second path without a fixed node keeps its zero (its constant mode). Dense and iterative
// solvers (n above the dense limit), with and without spectrum slicing.
TEST(Boundary, DirichletPathsAreExact)
{
  for (const Index n : { Index(50), Index(600) })
  {
    for (const Index slice : { Index(0), Index(4) })
    {
      const SparseMatrix s = TwoPaths(n);
      std::vector<unsigned char> fixed(2 * n, 0);
      fixed[0] = fixed[n - 1] = 1;
      EigenOptions options;
      options.NumberOfEigenpairs = 12;
      options.PairsPerSlice = slice;
      options.Dirichlet = &fixed;
      const EigenResult r = SmallestEigenpairs(s, Eigen::VectorXd::Ones(2 * n), options);
      ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
      // The exact values: the closed path's 2 - 2 cos(pi k / n) and the fixed one's, merged.
      std::vector<double> exact;
      for (Index k = 0; k < 12; ++k)
      {
        exact.push_back(
          2.0 - 2.0 * std::cos(M_PI * static_cast<double>(k) / static_cast<double>(n)));
        exact.push_back(
          2.0 - 2.0 * std::cos(M_PI * static_cast<double>(k + 1) / static_cast<double>(n - 1)));
      }
      std::sort(exact.begin(), exact.end());
      for (Index k = 0; k < 12; ++k)
      {
        // Converged to Tolerance 1e-10 relative; the largest value is about 0.06.
        EXPECT_NEAR(r.Values[k], exact[k], 1e-9) << "n " << n << " slice " << slice << " k " << k;
        EXPECT_EQ(r.Vectors(0, k), 0.0);
        EXPECT_EQ(r.Vectors(n - 1, k), 0.0);
      }
      EXPECT_NEAR(r.Values[0], 0.0, 1e-12); // the closed path's constant mode
      const Eigen::MatrixXd gram = r.Vectors.transpose() * r.Vectors;
      EXPECT_LT((gram - Eigen::MatrixXd::Identity(12, 12)).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

TEST(Boundary, TooManyPairsForTheFreeRows)
{
  const SparseMatrix s = shapes::PathLaplacian(6);
  std::vector<unsigned char> fixed = { 1, 0, 0, 0, 0, 1 };
  EigenOptions options;
  options.NumberOfEigenpairs = 5;
  options.Dirichlet = &fixed;
  const EigenResult r = SmallestEigenpairs(s, Eigen::VectorXd::Ones(6), options);
  EXPECT_FALSE(r.Outcome.Ok);
  EXPECT_NE(r.Outcome.Message.find("off the boundary"), std::string::npos) << r.Outcome.Message;
  std::vector<unsigned char> wrongSize(5, 0);
  options.NumberOfEigenpairs = 2;
  options.Dirichlet = &wrongSize;
  EXPECT_FALSE(SmallestEigenpairs(s, Eigen::VectorXd::Ones(6), options).Outcome.Ok);
}

// 8000 i.i.d. points plus the rim (RandomCapWithRim): the first ten Dirichlet eigenvalues and the
// first ten non-zero Neumann ones, sorted, against the analytic ones in order.
TEST(Boundary, UnitDiskSpectra)
{
  const shapes::CapSpectrum d = shapes::CapEigenpairs(8000, false, true, 10);
  ASSERT_TRUE(d.Pairs.Outcome.Ok) << d.Pairs.Outcome.Message;
  for (Index i = 8000; i < 8000 + d.Rim; ++i)
  {
    ASSERT_TRUE(d.Boundary[i]) << "rim point " << i << " is not a boundary point";
  }
  std::printf("disk: %td rim points, %td interior points flagged as boundary\n", d.Rim, d.Flagged);
  EXPECT_GT(d.Pairs.Values[0], 1.0); // no zero eigenvalue with a boundary
  EXPECT_LT(
    shapes::LargestCapError("disk Dirichlet", d.Pairs.Values, 0, shapes::DiskDirichlet), Target);
  for (Index i = 0; i < d.Pairs.Vectors.rows(); ++i)
  {
    if (d.Boundary[i])
    {
      ASSERT_EQ(d.Pairs.Vectors.row(i).cwiseAbs().maxCoeff(), 0.0);
    }
  }
  const shapes::CapSpectrum n = shapes::CapEigenpairs(8000, false, false, 11);
  ASSERT_TRUE(n.Pairs.Outcome.Ok) << n.Pairs.Outcome.Message;
  EXPECT_EQ(n.Pairs.Values[0], 0.0); // the exact deflated constant mode
  EXPECT_LT(
    shapes::LargestCapError("disk Neumann", n.Pairs.Values, 1, shapes::DiskNeumann), Target);
}

TEST(Boundary, UnitHemisphereSpectra)
{
  const shapes::CapSpectrum d = shapes::CapEigenpairs(8000, true, true, 10);
  ASSERT_TRUE(d.Pairs.Outcome.Ok) << d.Pairs.Outcome.Message;
  std::printf("hemisphere: %td rim points, %td others flagged as boundary\n", d.Rim, d.Flagged);
  EXPECT_GT(d.Pairs.Values[0], 1.0);
  EXPECT_LT(shapes::LargestCapError(
              "hemisphere Dirichlet", d.Pairs.Values, 0, shapes::HemisphereDirichlet),
    Target);
  const shapes::CapSpectrum n = shapes::CapEigenpairs(8000, true, false, 11);
  ASSERT_TRUE(n.Pairs.Outcome.Ok) << n.Pairs.Outcome.Message;
  EXPECT_EQ(n.Pairs.Values[0], 0.0);
  EXPECT_LT(shapes::LargestCapError(
              "hemisphere Neumann", n.Pairs.Values, 1, shapes::HemisphereNeumann),
    Target);
}

// The heat kernel under Dirichlet: the same reduction; the boundary points are 0 and there is no
// zero eigenvalue. Removing the rim's rows holds only the rim at 0, while the kernel's rows next
// to it reach about 6 sqrt(t) = 6 h inward and nothing outward: the effective Dirichlet boundary
// lies O(h) outside the rim, every eigenvalue is low by O(h) (about 14 % at 8000 points, README),
// and the error is first order: 4 times the points halve h and the error. Checked as a ratio
// below 0.7 of the error at 2000 points (0.5 expected; the margin is the random sampling's).
TEST(Boundary, UnitDiskHeatKernelDirichletConverges)
{
  const shapes::CapSpectrum coarse = shapes::CapEigenpairs(2000, false, true, 10, true);
  const shapes::CapSpectrum d = shapes::CapEigenpairs(8000, false, true, 10, true);
  ASSERT_TRUE(coarse.Pairs.Outcome.Ok && d.Pairs.Outcome.Ok) << d.Pairs.Outcome.Message;
  EXPECT_GT(d.Pairs.Values[0], 1.0);
  const double e2000 = shapes::LargestCapError(
    "disk Dirichlet, heat kernel, 2000", coarse.Pairs.Values, 0, shapes::DiskDirichlet);
  const double e8000 = shapes::LargestCapError(
    "disk Dirichlet, heat kernel, 8000", d.Pairs.Values, 0, shapes::DiskDirichlet);
  EXPECT_LT(e8000, 0.7 * e2000);
  for (Index i = 0; i < d.Pairs.Vectors.rows(); ++i)
  {
    if (d.Boundary[i])
    {
      ASSERT_EQ(d.Pairs.Vectors.row(i).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

// Spectrum slicing runs on the reduced pencil as the single shift does: the same pairs.
TEST(Boundary, DirichletSlicingMatchesOneShift)
{
  const shapes::CapSpectrum one = shapes::CapEigenpairs(2000, false, true, 24);
  const shapes::CapSpectrum sliced = shapes::CapEigenpairs(2000, false, true, 24, false, 6);
  ASSERT_TRUE(one.Pairs.Outcome.Ok && sliced.Pairs.Outcome.Ok) << sliced.Pairs.Outcome.Message;
  // Both converged to Tolerance 1e-10 relative (residual of the shift-inverted operator); the
  // eigenvalues agree to far better than 1e-8.
  for (Index k = 0; k < 24; ++k)
  {
    EXPECT_NEAR(sliced.Pairs.Values[k] / one.Pairs.Values[k], 1.0, 1e-8) << k;
  }
  for (Index i = 0; i < sliced.Pairs.Vectors.rows(); ++i)
  {
    if (sliced.Boundary[i])
    {
      ASSERT_EQ(sliced.Pairs.Vectors.row(i).cwiseAbs().maxCoeff(), 0.0);
    }
  }
}
