// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboCollective.h
 * @brief What an algorithm of the core needs to run on one process's rows of a cloud: the
 * sums and exchanges over the processes (Collective) and the factorization of a shifted operator
 * (ShiftedSolver).
 *
 * The heat method (lboGeodesic.h), the implicit heat flow (lboSpectral.h) and the shift-invert
 * eigensolve (ShiftInvertEigenpairs, lboShiftInvert.h) are written once, against these
 * interfaces. Run serially, the process holds every row: Collective's own
 * members are the identity, and ShiftedSpdSolver (lboSolve.h) factorizes on this process. A
 * cloud distributed over MPI ranks gives each rank its rows and a piece around them (its points
 * plus the ghosts its rows' couplings reach); the parallel module (Filters/Parallel) implements
 * both interfaces there with MPI and PETSc, so the core stays free of either.
 *
 * Rows and pieces: a process's rows are some of its piece's points (`rows`, their indices among
 * the piece's points; serially every point, in order). Row values are ordered as `rows`; piece
 * values are per piece point.
 */
#ifndef lboCollective_h
#define lboCollective_h

#include "lboCommon.h"

#include <limits>

namespace lbo
{
class Collective
{
public:
  virtual ~Collective() = default;

  /// Whether the rows are spread over more than one process (serially false): the block
  /// eigensolver then sums its inner products through Sum (lboBlockEigensolver.h).
  virtual bool Distributed() const { return false; }

  /// Every process's status decided together before the next collective step, so no process
  /// returns while the others wait: a failure on any process is a failure on every one (with
  /// one message). `stage` names the step. Serially the status itself.
  virtual Status Agree(const char* stage, const Status& local) const
  {
    (void)stage;
    return local;
  }
  /// The sum over the processes of each one's matrix (the same size on each), added in process
  /// order so that the result does not depend on timing.
  virtual Eigen::MatrixXd Sum(const Eigen::MatrixXd& local) const { return local; }
  /// The smallest of the processes' values.
  virtual double Min(double local) const { return local; }
  /// Every process's columns, in process order.
  virtual Points Gather(const Points& local) const { return local; }
  /// The values at the piece's points, from every process's row values (one row of `rows` per
  /// row of this process, as many columns on each).
  virtual Eigen::MatrixXd RowsToPiece(const Eigen::MatrixXd& rows) const { return rows; }
};

/// The factorization of a A + b S (A the diagonal area elements, S the stiffness of the whole
/// cloud) and its solves on a process's rows (right-hand sides and solutions ordered as the rows).
class ShiftedSolver
{
public:
  virtual ~ShiftedSolver() = default;
  /// Factorizes a A + b S. Collective where the rows are distributed.
  virtual Status Factor(double a, double b) = 0;
  /// x = (a A + b S)^-1 rhs, column by column, after a successful Factor. Collective.
  virtual Status Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) = 0;
  /// Frees the factorization (a distributed back-end may allow only one alive at a time).
  virtual void Release() {}
};
}

#endif
