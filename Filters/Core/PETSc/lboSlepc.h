// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboSlepc.h
 * @brief The distributed factorization and solves on PETSc (no VTK; the library
 * LaplaceBeltramiPETSc, built only when pkg-config finds SLEPc, whose initialisation it uses).
 *
 * A Problem is one rank's rows of the whole cloud's pencil: S (symmetric, positive
 * semi-definite) distributed by rows over the ranks of an MPI communicator, and A diagonal.
 * LinearSolver factorizes M = a A + b S, assembled from the rows entry by entry as
 * lbo::MassPlusStiffness computes it in serial, with a parallel direct solver (KSPPREONLY;
 * MUMPS's Cholesky by default, the matrix being symmetric positive definite: it needs far less
 * memory per rank than SuperLU_dist's LU without row permutation, whose solves are faster (README,
 * Running in parallel, has the figures)), then solves for any
 * number of right-hand sides (several at once by KSPMatSolve). ProblemSolver is the core's
 * ShiftedSolver (lboCollective.h) on it, for the algorithms the core writes once: the heat
 * method, the implicit heat flow, and the shift-invert eigensolve (lbo::ShiftInvertEigenpairs
 * through lbo::ScaledShiftedSolver, the serial path's block Krylov-Schur on each rank's rows).
 * (Set OMP_NUM_THREADS=1 per rank on a machine whose cores the ranks already fill.)
 * Any setting can be overridden through the standard PETSC_OPTIONS variable: the KSP and PC have
 * no prefix (e.g. PETSC_OPTIONS="-pc_type lu -pc_factor_mat_solver_type superlu_dist" for
 * SuperLU_dist's faster, larger LU). One option of ours, read by the parallel module through
 * Flag: -lbo_eigensolver_view (rank 0 prints the eigensolve's factorization, its factorization
 * and iteration times and its solves).
 *
 * PETSc is initialised on the first factorization, on the given communicator (ParaView's), with
 * PETSc's signal handler off, and never finalised here: ParaView or the application finalises
 * MPI.
 */
#ifndef lboSlepc_h
#define lboSlepc_h

#include "lboCollective.h"

#include <Eigen/Dense>

#include <cstdint>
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
  /// Per row: the key deciding ties of the eigenvectors' sign convention (lbo::PencilRows::Keys).
  std::vector<std::int64_t> Order;
};

/// Whether PETSC_OPTIONS (or PETSc's options database) sets the flag `name` (false before PETSc
/// is initialised).
bool Flag(const char* name);

/// x = M^-1 b with M = a A + b S of a Problem's rows (its Order is not used), on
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
  /// x = M^-1 rhs for this rank's rows (LocalRows x columns; several columns in one
  /// KSPMatSolve). Returns an empty string on success, else what went wrong (the same on every
  /// rank).
  std::string Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) const;
  /// Which solver ran (after Factor).
  std::string Info;

private:
  struct Implementation;
  std::unique_ptr<Implementation> Impl;
};

/// The core's ShiftedSolver (lboCollective.h) on a Problem's rows, for the algorithms the core
/// writes once (the heat method, the implicit heat flow, the eigensolve): each Factor makes a
/// LinearSolver and Release frees it, so one is alive at a time. `problem` must outlive the
/// solver.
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
  /// Which solver factorized (after a Factor; else empty).
  const std::string& Info() const;

private:
  const Problem& Rows;
  std::unique_ptr<LinearSolver> Solver;
};
}

#endif
