// SPDX-License-Identifier: BSD-3-Clause
#include "lboEigensolver.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>
#ifdef LBO_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <chrono>
#include <sstream>

namespace lbo
{
namespace
{
constexpr Index DenseLimit = 400;

// Thrown by the shift-invert operation when EigenOptions::Abort asks to stop.
struct Cancelled
{
};

// y = (M - sigma I)^-1 x, the operation Spectra's shift-invert mode needs, with a sparse
// Cholesky factorization of M - sigma I (positive definite for sigma below the spectrum).
template <class Factorization>
class ShiftInvert
{
public:
  using Scalar = double;

  ShiftInvert(const SparseMatrix& m, const std::function<bool()>& abort)
    : Matrix(m)
    , Abort(abort)
  {
  }
  Index rows() const { return this->Matrix.rows(); }
  Index cols() const { return this->Matrix.cols(); }
  void set_shift(double sigma)
  {
    SparseMatrix shifted = this->Matrix;
    for (Index i = 0; i < shifted.rows(); ++i)
    {
      shifted.coeffRef(i, i) -= sigma;
    }
    this->Solver.compute(shifted);
  }
  bool Ok() const { return this->Solver.info() == Eigen::Success; }
  void perform_op(const double* in, double* out) const
  {
    if (this->Abort && this->Abort())
    {
      throw Cancelled(); // Spectra cannot be stopped otherwise; caught in ShiftInvertLanczos
    }
    Eigen::Map<const Eigen::VectorXd> x(in, this->rows());
    Eigen::Map<Eigen::VectorXd> y(out, this->rows());
    y = this->Solver.solve(x);
  }

private:
  const SparseMatrix& Matrix;
  const std::function<bool()>& Abort;
  Factorization Solver;
};

// Lanczos in shift-invert mode around sigma: the nev eigenpairs of m nearest sigma.
template <class Factorization>
Status ShiftInvertLanczos(const SparseMatrix& m, double sigma, const EigenOptions& options,
  Eigen::VectorXd& values, Eigen::MatrixXd& vectors, EigenStatistics& stats)
{
  const Index n = m.rows();
  const Index nev = options.NumberOfEigenpairs;
  auto t0 = std::chrono::steady_clock::now();
  ShiftInvert<Factorization> op(m, options.Abort);
  // 2 nev + 1 Lanczos vectors: fewer restart more often, more cost more orthogonalisation (at
  // 128k points and 36 pairs, 1.5 nev, 2 nev and 3 nev took 138, 132 and 157 solves).
  const Index ncv = std::min(n, std::max<Index>(2 * nev + 1, nev + 20));
  Spectra::SymEigsShiftSolver<ShiftInvert<Factorization>> solver(op, nev, ncv, sigma);
  if (!op.Ok())
  {
    return Status::Failure("the factorization of the shifted operator failed (is the stiffness "
                           "matrix symmetric and the mass positive?)");
  }
  auto t1 = std::chrono::steady_clock::now();
  Index converged = 0;
  try
  {
    solver.init();
    converged = solver.compute(Spectra::SortRule::LargestMagn, options.MaxIterations,
      options.Tolerance, Spectra::SortRule::SmallestAlge);
  }
  catch (const Cancelled&)
  {
    return Status::Failure("cancelled");
  }
  if (solver.info() != Spectra::CompInfo::Successful)
  {
    std::ostringstream msg;
    msg << "the eigensolver converged on " << converged << " of " << nev << " eigenpairs in "
        << solver.num_iterations() << " restarts (limit " << options.MaxIterations << ")";
    return Status::Failure(msg.str());
  }
  values = solver.eigenvalues();
  vectors = solver.eigenvectors();
  stats.FactorizationSeconds = std::chrono::duration<double>(t1 - t0).count();
  stats.IterationSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  stats.Operations = solver.num_operations();
  stats.Restarts = solver.num_iterations();
  return Status::Success();
}

void FixSigns(Eigen::MatrixXd& vectors)
{
  for (Index j = 0; j < vectors.cols(); ++j)
  {
    Index at = 0;
    vectors.col(j).cwiseAbs().maxCoeff(&at);
    if (vectors(at, j) < 0.0)
    {
      vectors.col(j) = -vectors.col(j);
    }
  }
}
}

bool HaveCholmod()
{
#ifdef LBO_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

EigenResult SmallestEigenpairs(
  const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const EigenOptions& options)
{
  EigenResult result;
  const Index n = stiffness.rows();
  const Index nev = options.NumberOfEigenpairs;
  if (nev < 1 || nev > n)
  {
    result.Outcome = Status::Failure("the number of eigenpairs must be between 1 and the number of "
                                     "points");
    return result;
  }
  if (mass.size() != n || !(mass.array() > 0.0).all() || !mass.allFinite())
  {
    result.Outcome = Status::Failure("every area element must be finite and positive");
    return result;
  }
  // The mass is scaled to mean 1 (eigenvalues times `unit`): Spectra's convergence test floors
  // the Ritz values of the shift-inverted operator at eps^(2/3) = 4e-11, so a cloud of size 1e-6
  // (eigenvalues ~1e12) would converge to 1e-4 instead of the tolerance.
  const double unit = mass.mean();
  const Eigen::VectorXd d = (mass / unit).cwiseSqrt().cwiseInverse();
  const SparseMatrix m = d.asDiagonal() * stiffness * d.asDiagonal();

  Eigen::VectorXd values;
  Eigen::MatrixXd y;
  if (n <= DenseLimit || nev >= n / 2)
  {
    const Eigen::MatrixXd full(m);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(full);
    if (dense.info() != Eigen::Success)
    {
      result.Outcome = Status::Failure("the dense eigensolver did not converge");
      return result;
    }
    values = dense.eigenvalues().head(nev);
    y = dense.eigenvectors().leftCols(nev);
  }
  else
  {
    const double sigma = -1.0 / static_cast<double>(n); // -1 / sum of the scaled mass
    bool cholmod = false;
#ifdef LBO_HAVE_CHOLMOD
    cholmod = options.Factorization != FactorizationType::SimplicialLDLT;
    if (cholmod)
    {
      result.Outcome = ShiftInvertLanczos<Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>>(
        m, sigma, options, values, y, result.Statistics);
    }
#endif
    if (!cholmod)
    {
      result.Outcome = ShiftInvertLanczos<Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>>(
        m, sigma, options, values, y, result.Statistics);
    }
    if (!result.Outcome.Ok)
    {
      return result;
    }
  }
  result.Values = values / unit;
  result.Vectors = (d / std::sqrt(unit)).asDiagonal() * y;
  FixSigns(result.Vectors);
  return result;
}
}
