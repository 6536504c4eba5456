// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboSolve.h
 * @brief A sparse symmetric positive definite system factorized once and solved many times
 * (the implicit heat flow, the heat method's two solves).
 *
 * Factorizes with CHOLMOD's supernodal Cholesky (SuiteSparse) when the build has it, else with
 * Eigen's SimplicialLDLT: the same choice as the eigensolver (lboEigensolver.h). CHOLMOD's
 * factorization is ordered by the nested dissection of the rows' points (lboOrdering.h) when
 * Coordinates are set, else by CHOLMOD's own choice. Only the lower triangle of the matrix is
 * read.
 */
#ifndef lboSolve_h
#define lboSolve_h

#include "lboCollective.h"
#include "lboOrdering.h"
#include "lboSparse.h"

#include <memory>

namespace lbo
{
class SpdSolver
{
public:
  SpdSolver();
  ~SpdSolver();
  SpdSolver(const SpdSolver&) = delete;
  SpdSolver& operator=(const SpdSolver&) = delete;

  /// The ordering of the next Compute (default: the points' nested dissection at large sizes,
  /// when the points are given).
  OrderingType Ordering = OrderingType::Automatic;
  /// The point of every row of the next Compute's matrix (not owned; it must outlive Compute;
  /// nullptr, the default: CHOLMOD's own ordering).
  const Points* Coordinates = nullptr;

  /// Factorizes m (symmetric positive definite). A failure (m not positive definite, or not
  /// finite) says so; Solve must not be called then.
  Status Compute(const SparseMatrix& m);
  /// What the last Compute's analysis and factorization took and gave.
  const FactorizationStatistics& Statistics() const;
  /// Whether Compute succeeded.
  bool Ok() const;
  /// x = m^-1 b, column by column.
  Eigen::MatrixXd Solve(const Eigen::MatrixXd& b) const;

private:
  struct Implementation;
  std::unique_ptr<Implementation> Impl;
};

/// m = a A + b S with A = diag(area) (the matrix of an implicit step).
SparseMatrix MassPlusStiffness(
  const SparseMatrix& stiffness, const std::vector<double>& area, double a, double b);

/// The ShiftedSolver of a process that holds every row (lboCollective.h): an SpdSolver of
/// MassPlusStiffness. A Factor with the shift already factorized keeps the factorization, so a
/// caller may factorize once ahead and solve for many right-hand sides later.
class ShiftedSpdSolver : public ShiftedSolver
{
public:
  /// `stiffness`, `area` and `coordinates` (optional, as SpdSolver's) are not owned: they must
  /// outlive the Factor calls.
  ShiftedSpdSolver(const SparseMatrix& stiffness, const std::vector<double>& area,
    const Points* coordinates = nullptr);
  Status Factor(double a, double b) override;
  Status Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) override;
  void Release() override;
  /// Whether a factorization is held.
  bool Ok() const { return this->Factored; }

private:
  const SparseMatrix* Stiffness;
  const std::vector<double>* Area;
  const Points* Coordinates;
  std::unique_ptr<SpdSolver> Solver;
  bool Factored = false;
  double A = 0.0;
  double B = 0.0;
};
}

#endif
