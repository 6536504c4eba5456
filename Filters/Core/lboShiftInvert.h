// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboShiftInvert.h
 * @brief The block eigensolver's shift-invert solve, written once for a process that holds every
 * row of the pencil S h = lambda A h and for the rows of a cloud distributed over MPI ranks.
 *
 * As in lboEigensolver.h, the pencil is solved as M y = mu y with M = D S D, D = (A / mean A)^-1/2
 * (the mass scaled to mean 1, so the convergence test is relative at any scale), in shift-invert
 * mode: the block Krylov-Schur solver (lboBlockEigensolver.h) on (M - sigma I)^-1, the shift below
 * the spectrum (sigma = -1 / N on M, -1 / sum A on the pencil) or, for spectrum slicing, inside
 * it. What differs between the two runs is given, not written twice: the sums over the processes
 * come from a Collective (lboCollective.h; serially the identity), the factorization of
 * M - sigma I from a ShiftInverse (serially CHOLMOD's or Eigen's factorization of M - sigma I
 * itself, lboEigensolver.cxx; distributed, ScaledShiftedSolver over the parallel module's
 * ShiftedSolver of a A + b S). Distributed, the constant modes are not deflated (their
 * components are not known across the processes): their zero eigenvalues come out of the
 * iteration.
 */
#ifndef lboShiftInvert_h
#define lboShiftInvert_h

#include "lboBlockEigensolver.h"
#include "lboCollective.h"
#include "lboEigensolver.h"

#include <cstdint>
#include <string>
#include <vector>

namespace lbo
{
/// The shift-inverted scaled pencil on this process's rows, for ShiftInvertEigenpairs:
/// (M - sigma I)^-1 with M = D S D and D = (A / mean A)^-1/2 (the file comment).
class ShiftInverse
{
public:
  virtual ~ShiftInverse() = default;
  /// Factorizes M - sigma I. Collective where the rows are distributed.
  virtual Status Factor(double sigma) = 0;
  /// out = (M - sigma I)^-1 in on this process's rows (n x b), after a successful Factor.
  /// Collective where the rows are distributed.
  virtual Status Apply(const Eigen::MatrixXd& in, Eigen::MatrixXd& out) = 0;
  /// What the last Factor's ordering and analysis reported (CHOLMOD's; else empty).
  virtual FactorizationStatistics Analysis() const { return {}; }
};

/// This process's rows of the pencil and their scaling (the mass scaled to mean 1, so that the
/// convergence test is relative at any scale), for ShiftInvertEigenpairs.
struct PencilRows
{
  /// `mass`: A on this process's rows (copied); the mean over all rows is summed by `across`.
  PencilRows(const Collective& across, const Eigen::VectorXd& mass, Index globalRows,
    Index firstRow = 0);
  Index GlobalRows; ///< the rows over all processes
  Index FirstRow;   ///< the global index of this process's first row
  double Unit;      ///< the mean of A over all rows: M's eigenvalues are Unit times the pencil's
  Eigen::VectorXd Mass; ///< A on this process's rows
  Eigen::VectorXd D;    ///< (A / Unit)^-1/2 on this process's rows
  /// Per row: the key deciding ties of the sign convention, the lowest winning (nullptr, the
  /// default: the global row). Not owned.
  const std::vector<std::int64_t>* Keys = nullptr;
  /// Appended to the message of an eigensolve whose pairs did not converge (e.g. "; ask for
  /// fewer eigenpairs").
  std::string Advice;
};

/// ShiftInverse through a ShiftedSolver of the unscaled pencil (a A + b S, lboCollective.h):
/// M - sigma I = D (S - (sigma / Unit) A) D, so Factor factorizes S - (sigma / Unit) A and Apply
/// solves between two products with D^-1. `solver` and `rows` must outlive it.
class ScaledShiftedSolver : public ShiftInverse
{
public:
  ScaledShiftedSolver(ShiftedSolver& solver, const PencilRows& rows);
  Status Factor(double sigma) override;
  Status Apply(const Eigen::MatrixXd& in, Eigen::MatrixXd& out) override;

private:
  ShiftedSolver& Solver;
  const PencilRows& Rows;
  Eigen::VectorXd Root; // D^-1 = (A / Unit)^1/2
  Eigen::MatrixXd Rhs;
};

/// The NumberOfEigenpairs smallest eigenpairs of S h = lambda A h by the block solver
/// (lboBlockEigensolver.h) in shift-invert mode below the spectrum (sigma = -1 / GlobalRows on M,
/// -1 / sum A on the pencil), on the complement of `zeros` (the constant modes deflated exactly,
/// their pairs first; empty where the rows are distributed): ascending eigenvalues (the same on
/// every process) and this process's rows of the A-orthonormal eigenvectors, each signed so that
/// its entry of largest magnitude (the lowest key among equal ones) is positive. Uses
/// NumberOfEigenpairs, BlockSize, MaxBasis, Tolerance, MaxIterations, Schedule, Abort and
/// Progress of `options`. Every process calls it alike; the factorization's and the
/// iteration's outcomes are agreed (Collective::Agree). The one path of the block eigensolve:
/// SmallestEigenpairs's solve with one shift, and the distributed eigensolve (Filters/Parallel).
EigenResult ShiftInvertEigenpairs(const Collective& across, ShiftInverse& inverse,
  const PencilRows& rows, const DisjointBasis& zeros, const EigenOptions& options);

/// The steps of ShiftInvertEigenpairs that SmallestEigenpairs also takes for its slices (Solve
/// on an LDL^T inside the spectrum) and its dense and Spectra paths (Finish).
namespace shiftinvert
{
/// Adds an ordering's and analysis's figures to `stats` (the first factor's entries and flops).
void Record(const FactorizationStatistics& analysis, EigenStatistics& stats);

/// The block solver on the factorized `inverse` = (M - sigma I)^-1 for `want` pairs on the
/// complement of z (and of `locked`, orthonormal columns of this process's rows: then inside the
/// spectrum, the pairs of largest |theta|), its sums through `across`, basis `maxBasis` (0: the
/// block solver's rule), `progress` per convergence check: M's eigenvalues sigma + 1 / theta
/// (ascending below the spectrum) and the vectors y. Adds its counts and times to `stats`; the
/// outcome is agreed, with rows.Advice after a failure to converge.
Status Solve(const Collective& across, ShiftInverse& inverse, const PencilRows& rows,
  double sigma, const DisjointBasis& z, Index want, Index maxBasis, const Eigen::MatrixXd* locked,
  const EigenOptions& options, const std::function<void(double)>& progress,
  Eigen::VectorXd& values, Eigen::MatrixXd& vectors, EigenStatistics& stats);

/// `inverse` factorized at sigma (timed and agreed), then Solve below the spectrum.
Status FactorAndSolve(const Collective& across, ShiftInverse& inverse, const PencilRows& rows,
  double sigma, const DisjointBasis& z, Index want, Index maxBasis, const EigenOptions& options,
  const std::function<void(double)>& progress, Eigen::VectorXd& values, Eigen::MatrixXd& vectors,
  EigenStatistics& stats);

/// The pencil's pairs from M's (ascending `values`, vectors y on this process's rows, consumed):
/// lambda = mu / Unit and h = D y / sqrt(Unit), each vector's entry of largest magnitude (the
/// lowest key among equal ones, over all processes) positive.
void Finish(const Collective& across, const PencilRows& rows, const Eigen::VectorXd& values,
  Eigen::MatrixXd& y, EigenResult& result);
}
}

#endif
