// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiSlepc.h
 * @brief The distributed eigensolve and linear solves of the LaplaceBeltrami filters on
 * PETSc/SLEPc (private, built only when pkg-config finds SLEPc).
 *
 * Solves S h = lambda A h for the smallest eigenpairs, with S (symmetric, positive
 * semi-definite) distributed by rows over the ranks of an MPI communicator and A diagonal:
 * SLEPc's Krylov-Schur on the generalized Hermitian problem, in shift-and-invert mode about
 * sigma = -1 / sum_i A_i (below the spectrum, as the serial solver, lboEigensolver.h), with a
 * parallel direct factorization of S - sigma A: SuperLU_dist's LU by default, picked by
 * measurement against MUMPS's Cholesky (README, "Running in parallel"; set OMP_NUM_THREADS=1
 * per rank on a machine whose cores the ranks already fill). Tolerance 1e-10,
 * as the serial solver. Any setting can be overridden through the standard PETSC_OPTIONS
 * variable (the EPS, ST, KSP and PC objects have no prefix, e.g. PETSC_OPTIONS="-st_pc_type
 * cholesky -st_pc_factor_mat_solver_type mumps").
 *
 * The linear solves (LinearSolver: SpectralFilter's Implicit method, GeodesicDistance's heat
 * method) factorize M = a A + b S once, assembled from the same rows by the same function as the
 * eigensolve's S (entry by entry as lbo::MassPlusStiffness computes it in serial), with the same
 * direct solver: KSPPREONLY and SuperLU_dist's LU, then solve for any number of right-hand
 * sides. The KSP and PC have no prefix either (e.g. PETSC_OPTIONS="-pc_type cholesky
 * -pc_factor_mat_solver_type mumps"; the eigensolve's are under -st_).
 *
 * PETSc is initialised on the first call, on the given communicator (ParaView's), with PETSc's
 * signal handler off, and never finalised here: ParaView or the application finalises MPI.
 */
#ifndef vtkLaplaceBeltramiSlepc_h
#define vtkLaplaceBeltramiSlepc_h

#include <Eigen/Dense>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace vtkLaplaceBeltramiSlepc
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
};

/// The result: ascending eigenvalues (the same on every rank) and this rank's rows of the
/// A-orthonormal eigenvectors, each signed so that its entry of largest magnitude (the one of
/// lowest Order among equal ones) is positive, as in serial. `info` says which solver ran.
struct Result
{
  std::vector<double> Values;
  Eigen::MatrixXd Vectors;
  std::string Info;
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
}

#endif
