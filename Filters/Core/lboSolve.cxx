// SPDX-License-Identifier: BSD-3-Clause
#include "lboSolve.h"

#include <Eigen/SparseCholesky>
#ifdef LBO_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace lbo
{
struct SpdSolver::Implementation
{
#ifdef LBO_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> Factorization;
#else
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> Factorization;
#endif
  bool Ok = false;
};

SpdSolver::SpdSolver()
  : Impl(std::make_unique<Implementation>())
{
}

SpdSolver::~SpdSolver() = default;

Status SpdSolver::Compute(const SparseMatrix& m)
{
  this->Impl->Ok = false;
  if (m.rows() != m.cols() || m.rows() == 0)
  {
    return Status::Failure("the system matrix must be square and not empty");
  }
  const Eigen::Map<const Eigen::VectorXd> values(m.valuePtr(), m.nonZeros());
  if (!values.allFinite())
  {
    return Status::Failure("the system matrix has non-finite entries");
  }
  this->Impl->Factorization.compute(m);
  if (this->Impl->Factorization.info() != Eigen::Success)
  {
    return Status::Failure("the sparse Cholesky factorization failed (the matrix is not positive "
                           "definite)");
  }
  this->Impl->Ok = true;
  return Status::Success();
}

bool SpdSolver::Ok() const
{
  return this->Impl->Ok;
}

Eigen::MatrixXd SpdSolver::Solve(const Eigen::MatrixXd& b) const
{
  Eigen::MatrixXd x(b.rows(), b.cols());
  for (Index c = 0; c < b.cols(); ++c)
  {
    x.col(c) = this->Impl->Factorization.solve(Eigen::VectorXd(b.col(c)));
  }
  return x;
}

SparseMatrix MassPlusStiffness(
  const SparseMatrix& stiffness, const std::vector<double>& area, double a, double b)
{
  SparseMatrix m = b * stiffness;
  for (Index i = 0; i < m.rows(); ++i)
  {
    m.coeffRef(i, i) += a * area[static_cast<std::size_t>(i)];
  }
  return m;
}
}
