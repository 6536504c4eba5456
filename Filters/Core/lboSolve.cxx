// SPDX-License-Identifier: BSD-3-Clause
#include "lboSolve.h"

#include <Eigen/SparseCholesky>
#ifdef LBO_HAVE_CHOLMOD
#include "lboCholmod.h"
#endif

#include <chrono>

namespace lbo
{
struct SpdSolver::Implementation
{
#ifdef LBO_HAVE_CHOLMOD
  CholmodLLT Factorization;
#else
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower> Factorization;
#endif
  bool Ok = false;
  FactorizationStatistics Statistics;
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
  const auto t0 = std::chrono::steady_clock::now();
  auto& f = this->Impl->Factorization;
  FactorizationStatistics& stats = this->Impl->Statistics;
#ifdef LBO_HAVE_CHOLMOD
  f.Ordering = this->Ordering;
  f.Coordinates = this->Coordinates;
  f.compute(m);
  stats = f.Statistics;
#else
  f.compute(m);
  stats = FactorizationStatistics();
#endif
  stats.FactorizationSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
    stats.AnalysisSeconds;
  if (this->Impl->Factorization.info() != Eigen::Success)
  {
    return Status::Failure("the sparse Cholesky factorization failed (the matrix is not positive "
                           "definite)");
  }
  this->Impl->Ok = true;
  return Status::Success();
}

const FactorizationStatistics& SpdSolver::Statistics() const
{
  return this->Impl->Statistics;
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
