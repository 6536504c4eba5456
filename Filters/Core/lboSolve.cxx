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

ShiftedSpdSolver::ShiftedSpdSolver(
  const SparseMatrix& stiffness, const std::vector<double>& area, const Points* coordinates)
  : Stiffness(&stiffness)
  , Area(&area)
  , Coordinates(coordinates)
{
}

Status ShiftedSpdSolver::Factor(double a, double b)
{
  if (this->Factored && a == this->A && b == this->B)
  {
    return Status::Success();
  }
  this->Factored = false;
  this->Solver.reset(new SpdSolver);
  this->Solver->Coordinates = this->Coordinates; // the points order the factorization (not kept)
  const Status status =
    this->Solver->Compute(MassPlusStiffness(*this->Stiffness, *this->Area, a, b));
  this->Solver->Coordinates = nullptr;
  this->Factored = status.Ok;
  this->A = a;
  this->B = b;
  return status;
}

Status ShiftedSpdSolver::Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x)
{
  if (!this->Factored)
  {
    return Status::Failure("the system was not factorized");
  }
  x = this->Solver->Solve(rhs);
  return Status::Success();
}

void ShiftedSpdSolver::Release()
{
  this->Solver.reset();
  this->Factored = false;
}
}
