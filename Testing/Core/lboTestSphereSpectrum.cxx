// SPDX-License-Identifier: BSD-3-Clause
// The whole pipeline (normals -> AVD area elements -> heat kernel -> eigenpairs) on the unit
// sphere, against the analytic spectrum: eigenvalues l(l+1) with multiplicity 2l+1, and the
// l = 1 eigenspace spanned by the coordinate functions (Delta x = -2 x).
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

using namespace lbo;

namespace
{
struct SphereSpectrum
{
  std::vector<double> Area;
  EigenResult Result;
};

SphereSpectrum Solve(const Points& p, Index nev)
{
  SphereSpectrum s;
  const Cloud cloud(p, 20);
  s.Area = cloud.ComputeAreaElements(cloud.ComputeNormals());
  const SparseMatrix S = cloud.HeatKernelStiffness(s.Area);
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  s.Result = SmallestEigenpairs(S, Eigen::Map<const Eigen::VectorXd>(s.Area.data(), p.cols()), options);
  return s;
}

const SphereSpectrum& Fibonacci8k()
{
  static const SphereSpectrum s = Solve(shapes::FibonacciSphere(8000), 16);
  return s;
}
}

TEST(SphereSpectrum, ConstantModeIsZero)
{
  const auto& s = Fibonacci8k();
  ASSERT_TRUE(s.Result.Outcome.Ok) << s.Result.Outcome.Message;
  EXPECT_LT(std::abs(s.Result.Values[0]), 1e-6 * s.Result.Values[1]);
  // Eigenvector 0 is constant: A-normalised, 1 / sqrt(total area).
  const Eigen::VectorXd& h0 = s.Result.Vectors.col(0);
  EXPECT_LT((h0.array() - h0.mean()).abs().maxCoeff(), 1e-6 * std::abs(h0.mean()));
}

// The heat kernel's smoothing lowers lambda_l by about lambda_l^2 t / 3 (Funk-Hecke on the
// sphere: lambda_2(t) = 6 - 12 t), i.e. 0.5-1 % at l = 3 for the default t = h^2 = 0.0016, and the
// quadrature over the point sample adds a similar error. 5 % leaves the margin the issue asks for.
TEST(SphereSpectrum, EigenvaluesAndMultiplicities)
{
  const auto& s = Fibonacci8k();
  ASSERT_TRUE(s.Result.Outcome.Ok) << s.Result.Outcome.Message;
  Index k = 1;
  for (int l = 1; l <= 3; ++l)
  {
    const double exact = l * (l + 1.0);
    for (int m = 0; m < 2 * l + 1; ++m, ++k)
    {
      EXPECT_NEAR(s.Result.Values[k] / exact, 1.0, 0.05) << "eigenvalue " << k << ", l = " << l;
    }
  }
  for (k = 1; k < 16; ++k)
  {
    EXPECT_LE(s.Result.Values[k - 1], s.Result.Values[k]);
  }
}

TEST(SphereSpectrum, AOrthonormal)
{
  const auto& s = Fibonacci8k();
  const Eigen::Map<const Eigen::VectorXd> a(s.Area.data(), static_cast<Index>(s.Area.size()));
  const Eigen::MatrixXd gram = s.Result.Vectors.transpose() * a.asDiagonal() * s.Result.Vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).cwiseAbs().maxCoeff(), 1e-8);
}

// The coordinate functions are the l = 1 eigenfunctions. Their A-orthogonal projection on
// Eigenvector_001..003 keeps all but the leakage into l >= 2, which the symmetric sampling keeps
// at the level of the eigenvalue error squared: 99 % of the A-norm is required.
TEST(SphereSpectrum, FirstEigenspaceIsTheCoordinates)
{
  const auto& s = Fibonacci8k();
  const Points p = shapes::FibonacciSphere(8000);
  const Eigen::Map<const Eigen::VectorXd> a(s.Area.data(), p.cols());
  const Eigen::MatrixXd h = s.Result.Vectors.middleCols(1, 3);
  for (int d = 0; d < 3; ++d)
  {
    const Eigen::VectorXd x = p.row(d).transpose();
    const Eigen::VectorXd c = h.transpose() * a.asDiagonal() * x;
    const double norm2 = x.dot(a.asDiagonal() * x);
    EXPECT_GT(c.squaredNorm() / norm2, 0.99) << "coordinate " << d;
  }
}

// Scaling by s multiplies areas by s^2 and eigenvalues by 1/s^2; a rigid motion changes nothing.
// Both hold to round-off except for the iterative solver, converged to 1e-10.
TEST(SphereSpectrum, ScaleAndRigidMotionInvariance)
{
  const Points p = shapes::RandomSphere(3000, 9);
  const double scale = 1e-3;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  const Points q = (scale * r * p).colwise() + Eigen::Vector3d(0.5, 0.25, -1.0);
  const SphereSpectrum a = Solve(p, 10), b = Solve(q, 10);
  ASSERT_TRUE(a.Result.Outcome.Ok && b.Result.Outcome.Ok);
  for (Index k = 1; k < 10; ++k)
  {
    EXPECT_NEAR(b.Result.Values[k] * scale * scale / a.Result.Values[k], 1.0, 1e-7) << k;
  }
}
