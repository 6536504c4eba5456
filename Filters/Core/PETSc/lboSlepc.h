// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboSlepc.h
 * @brief The distributed eigensolve and linear solves on PETSc/SLEPc (no VTK; the library
 * LaplaceBeltramiPETSc, built only when pkg-config finds SLEPc).
 *
 * Solves S h = lambda A h for the smallest eigenpairs, with S (symmetric, positive
 * semi-definite) distributed by rows over the ranks of an MPI communicator and A diagonal, in
 * shift-and-invert mode below the spectrum as the serial solver (lboEigensolver.h): mass scaled
 * to mean 1, shift sigma = -1 / N, one parallel direct factorization of S + A / sum_i A_i
 * (MUMPS's Cholesky by default, the matrix being symmetric positive definite: half the serial
 * run's memory per rank on 2 ranks, where SuperLU_dist's LU, without row permutation, needs 1.4
 * times; SuperLU_dist's eigensolve is faster, 1.2 against 1.7 times the serial one at 1M points:
 * README, Running in parallel), tolerance 1e-10. The iteration is the serial path's block Krylov-Schur
 * (lboBlockEigensolver.h, 8 right-hand sides per solve with PETSc's KSPMatSolve) on each rank's
 * rows, its inner products added over the ranks in rank order, so every rank takes the same
 * steps; the constant modes are not deflated (their components are not known across the ranks)
 * and come out of the iteration. SLEPc's Krylov-Schur (one right-hand side per solve, slower:
 * README, Running in parallel) runs instead with PETSC_OPTIONS="-lbo_eigensolver krylovschur",
 * and for problems too small for the block solver's basis (fewer points than the pairs and two
 * blocks). (Set OMP_NUM_THREADS=1 per rank on a machine whose cores the ranks already fill.)
 * Any setting can be overridden through the standard PETSC_OPTIONS variable: the block solver's
 * KSP and PC have no prefix (e.g. PETSC_OPTIONS="-pc_type lu -pc_factor_mat_solver_type
 * superlu_dist" for SuperLU_dist's faster, larger LU), SLEPc's EPS, ST, KSP and
 * PC have none either (its factorization under -st_, e.g. "-st_pc_factor_mat_solver_type
 * mumps"). Two options of ours: -lbo_block_size B (right-hand sides per solve, default 8; a
 * value that is not an integer from 1 to 2^20 is an error) and -lbo_eigensolver_view (rank 0
 * prints the block solver's factorization, its factorization and iteration times and its
 * solves).
 *
 * The linear solves (LinearSolver: SpectralFilter's Implicit method, GeodesicDistance's heat
 * method) factorize M = a A + b S once, assembled from the same rows by the same function as the
 * eigensolve's S (entry by entry as lbo::MassPlusStiffness computes it in serial), with the same
 * direct solver: KSPPREONLY and MUMPS's Cholesky, then solve for any number of right-hand
 * sides. Their KSP and PC have no prefix either, so the options above set them too.
 *
 * PETSc is initialised on the first call, on the given communicator (ParaView's), with PETSc's
 * signal handler off, and never finalised here: ParaView or the application finalises MPI.
 */
#ifndef lboSlepc_h
#define lboSlepc_h

#include "lboCollective.h"

#include <Eigen/Dense>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace lbo::slepc
{
/// One rank's rows of the problem. Row r of this rank is global row FirstRow + r.
struct Problem
{
  void* Communicator = nullptr;      ///< an MPI_Comm* of every rank taking part
  std::int64_t FirstRow = 0;         ///< the global index of this rank's first row
  std::int64_t GlobalRows = 0;       ///< the rows over all ranks
  std::vector<std::int64_t> Offsets; ///< CSR of S: LocalRows + 1 offsets
  std::vector<std::int64_t> Columns; ///< global column indices
  std::vector<double> Values;        ///< the entries of S
  std::vector<double> Mass;          ///< A_ii of this rank's rows
  std::vector<std::int64_t> Order;   ///< per row: the key deciding ties of the sign convention
  int Pairs = 0;                     ///< how many of the smallest eigenpairs
  /// The eigensolve's progress on every rank: the fraction of the pairs converged (0 to 1), at
  /// every convergence check of the block solver; may be empty.
  std::function<void(double)> Progress;
};

/// The result: ascending eigenvalues (the same on every rank) and this rank's rows of the
/// A-orthonormal eigenvectors, each signed so that its entry of largest magnitude (the one of
/// lowest Order among equal ones) is positive, as in serial. `info` says which solver ran.
struct Result
{
  std::vector<double> Values;
  Eigen::MatrixXd Vectors;
  std::string Info;
  bool Unconverged = false; ///< set when the failure is that the pairs did not converge
};

/// Returns an empty string on success, else what went wrong (SLEPc's error, no convergence).
/// Collective over the communicator.
std::string Solve(const Problem& problem, Result& result);

/// x = M^-1 b with M = a A + b S of a Problem's rows (its Pairs and Order are not used), on
/// this rank's rows, factorized once. Collective: every rank calls each method alike (with
/// right-hand sides of the same number of columns). Keep one solver alive at a time: two
/// SuperLU_dist factorizations on one communicator (PETSc 3.18), destroyed one after the other,
/// corrupted the heap (seen with GeodesicDistance's two matrices on the open surface of
/// TestLaplaceBeltramiMPI; MUMPS did not).
class LinearSolver
{
public:
  LinearSolver();
  ~LinearSolver();
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Assembles and factorizes M. Returns an empty string on success, else what went wrong.
  std::string Factor(const Problem& problem, double a, double b);
  /// x = M^-1 rhs, column by column, for this rank's rows (LocalRows x columns). Returns an
  /// empty string on success, else what went wrong (the same on every rank).
  std::string Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) const;
  /// Which solver ran (after Factor).
  std::string Info;

private:
  struct Implementation;
  std::unique_ptr<Implementation> Impl;
};

/// The core's ShiftedSolver (lboCollective.h) on a Problem's rows, for the algorithms the core
/// writes once (the heat method, the implicit heat flow): each Factor makes a LinearSolver and
/// Release frees it, so one is alive at a time. `problem` must outlive the solver.
class ProblemSolver : public lbo::ShiftedSolver
{
public:
  explicit ProblemSolver(const Problem& problem)
    : Rows(problem)
  {
  }
  lbo::Status Factor(double a, double b) override;
  lbo::Status Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) override;
  void Release() override { this->Solver.reset(); }

private:
  const Problem& Rows;
  std::unique_ptr<LinearSolver> Solver;
};
}

#endif
