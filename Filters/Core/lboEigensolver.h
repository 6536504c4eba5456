// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboEigensolver.h
 * @brief The smallest eigenpairs of the pencil S h = lambda A h with A diagonal and positive.
 *
 * With D = A^-1/2 the pencil is the standard symmetric problem M y = lambda y, M = D S D, and
 * h = D y; orthonormal y give A-orthonormal h (sum_i A_i h_j(i) h_l(i) = delta_jl).
 * Large problems are solved in shift-invert mode on M - sigma I, factorized once by CHOLMOD's
 * supernodal Cholesky (SuiteSparse) when the build has it, else by Eigen's SimplicialLDLT.
 * CHOLMOD's factorizations are ordered by the nested dissection of the points
 * (EigenOptions::Coordinates, lboOrdering.h) when they are given, else by CHOLMOD's own choice.
 * S is positive semi-definite (its null space holds the constant function of each connected
 * component), so the shift is taken below the spectrum, sigma = -1 / sum_i A_i (for the unit
 * sphere -0.08, against lambda_1 = 2): M - sigma I is then positive definite and the singular
 * constant mode cannot break the factorization. The mass is scaled to mean 1 for the solve, so
 * the convergence test is relative at any scale. Small problems (N <= 400, or more than N / 2
 * pairs) are solved densely.
 *
 * Two iterative solvers (EigenOptions::Eigensolver):
 * - Block (default): block Krylov-Schur (lboBlockEigensolver.h) with blocks of 8 right-hand
 *   sides per solve, locking and thick restarts. The constant mode of every connected component
 *   (times sqrt(A)) is deflated exactly when S annihilates it (S 1 = 0 on the component to
 *   1e-10 of S's largest row sum): those eigenvalues are exactly 0 and complete, one per
 *   component, and the iteration runs on their orthogonal complement. About half Spectra's time
 *   or less at 36 to 100 pairs (README, Speed: Eigensolvers).
 *   Spectrum slicing (EigenOptions::PairsPerSlice; automatic: above 500 pairs beyond the zero
 *   modes, slices of 250): slice 0 is the solve above with PairsPerSlice pairs; every further slice
 *   takes a shift sigma_k inside the spectrum (past the largest eigenvalue found, by the density of
 *   the eigenvalues found so far, uniform on a surface by Weyl's law), factorizes the indefinite
 *   M - sigma_k I by a simplicial LDL^T (CHOLMOD's, else Eigen's SimplicialLDLT), and runs the
 *   block solver on (M - sigma_k I)^-1 for the pairs of largest |theta| = 1 / |lambda - sigma_k|,
 *   on the orthogonal complement of the null modes and of every pair already accepted near the
 *   slice (so a cluster cut by a slice edge is completed, not repeated, and pairs of different
 *   slices are orthogonal). By Sylvester's law of inertia the negative entries of D count the
 *   eigenvalues below sigma_k; a slice's pairs are accepted when they lie above the last shift
 *   whose count matched, and the slicing ends when the count at a point between the last wanted
 *   eigenvalue and the next one found matches the pairs found below it exactly. A count that does
 *   not match puts another slice in between; more pairs than the count is a failure (never silently
 *   doubled). Every slice's block solver keeps a basis of BlockBasis (2 per by default,
 *   lboBlockEigensolver.h) with thick restarts: its orthogonalization, memory-bound dense products
 *   that read the basis once per block, dominates the time, and a basis of 2 per instead of
 *   3 per + 132 cuts it markedly (measured with EigenStatistics: README, Speed, Thousands of
 *   eigenpairs, has the split of the time and the table of slice bases). The LDL^T's symbolic
 *   analysis is done once for all slices (the pattern is the same, only the shift changes). Memory:
 *   one slice's basis and the accepted pairs once (lboMemory.h). 1000 pairs of a 100k-point scan,
 *   1500 of a 437k one: README, Speed.
 * - Spectra: Spectra's single-vector Lanczos (SymEigsShiftSolver, ncv = 2 nev + 1), the
 *   previous default, kept as a reference.
 * Both converge when the residual of the shift-inverted operator is below Tolerance times the
 * Ritz value, and both poll Abort before every solve; only the block solver calls Progress.
 *
 * Eigenvalues come out ascending. The sign of each eigenvector is fixed so that its entry of
 * largest magnitude (the first such) is positive, so results are reproducible; the block solver
 * gives bit-identical results in every run (fixed start block, serial orthogonalization).
 *
 * The block solver's shift-invert solve, for one shift and for every slice, is written once
 * (lboShiftInvert.h) for a process that holds every row and for the rows of a cloud distributed
 * over MPI ranks.
 */
#ifndef lboEigensolver_h
#define lboEigensolver_h

#include "lboHeatKernel.h"
#include "lboOrdering.h"

#include <vector>

namespace lbo
{
enum class FactorizationType
{
  Automatic,     ///< CHOLMOD's supernodal Cholesky when built with it, else SimplicialLDLT
  SimplicialLDLT ///< Eigen's SimplicialLDLT (always available)
};

enum class EigensolverType
{
  Block,  ///< block Krylov-Schur, multi-right-hand-side solves (default)
  Spectra ///< Spectra's Lanczos (SymEigsShiftSolver), one right-hand side per solve
};

/// The pairs per slice of spectrum slicing for an EigenOptions::PairsPerSlice setting and
/// `pairs` wanted pairs (beyond the exact zero modes), or 0 when one shift is used.
Index SlicePairs(Index pairsPerSlice, Index pairs);

/// Whether this build can factorize with CHOLMOD (SuiteSparse).
bool HaveCholmod();

struct EigenOptions
{
  Index NumberOfEigenpairs = 20;
  FactorizationType Factorization = FactorizationType::Automatic;
  /// The fill-reducing ordering of CHOLMOD's factorizations (lboOrdering.h): by default the
  /// nested dissection of the points at large sizes, when Coordinates are given.
  OrderingType Ordering = OrderingType::Automatic;
  /// The point of every row of the stiffness matrix, for the ordering (not owned; nullptr, the
  /// default: CHOLMOD's own ordering).
  const Points* Coordinates = nullptr;
  double Tolerance = 1e-10;
  /// Limit on restarts (both solvers).
  Index MaxIterations = 1000;
  EigensolverType Eigensolver = EigensolverType::Block;
  /// Right-hand sides per solve of the block solver, >= 1 (default 8).
  Index BlockSize = 8;
  /// Basis vectors kept by the block solver (memory: N x MaxBasis doubles); 0 (default) chooses
  /// BlockBasis (lboBlockEigensolver.h): the larger of 2 and 1 NumberOfEigenpairs + 8 blocks, or
  /// of 2 and 1 PairsPerSlice + 8 blocks per slice. Must exceed the pairs not deflated by two
  /// blocks.
  Index MaxBasis = 0;
  /// Spectrum slicing (block solver only, see the file comment): pairs per slice. 0 (default)
  /// chooses automatically: one shift up to 500 pairs (beyond the zero modes), slices of 250
  /// above. A positive value slices whenever more pairs than it are wanted.
  Index PairsPerSlice = 0;
  /// Block solver: runs its dense products with the basis over pieces of 1024 rows (the same
  /// results for any thread count, see lboBlockEigensolver.h).
  ParallelFor Schedule = SerialFor;
  /// Polled before every solve with the factorization (the iterative path); when it returns
  /// true the solve stops and the outcome says "cancelled".
  std::function<bool()> Abort;
  /// Called by the block solver after every block iteration at which it checked convergence,
  /// with the fraction of the wanted pairs that have converged (0 to 1).
  std::function<void(double)> Progress;
  /// Dirichlet boundary condition (lboBoundary.h): one flag per row, 1 where h = 0 (the
  /// boundary points). Those rows and columns are removed before the solve (every solver and
  /// spectrum slicing then run on the reduced pencil) and get 0 in every eigenvector;
  /// NumberOfEigenpairs must not exceed the rows left. Not owned; nullptr (default): Neumann.
  const std::vector<unsigned char>* Dirichlet = nullptr;
  /// Spectrum slicing only: called when a slice starts, with its number (0 is the slice below the
  /// spectrum) and the pairs accepted so far (beyond the zero modes), for a progress message.
  std::function<void(Index slice, Index accepted)> SliceStarted;
};

/// Where an iterative solve spent its time (zero for the dense path).
struct EigenStatistics
{
  /// Every factorization, with its ordering and symbolic analysis.
  double FactorizationSeconds = 0.0;
  /// The part of FactorizationSeconds spent in the orderings and symbolic analyses.
  double AnalysisSeconds = 0.0;
  /// The nonzeros of the Cholesky factor of the first shift and its factorization's flops
  /// (CHOLMOD only, else 0; FactorizationStatistics).
  double FactorEntries = 0.0;
  double FactorFlops = 0.0;
  /// The ordering the factorizations used (FactorizationStatistics::Ordering; Cholmod also for
  /// Eigen's SimplicialLDLT, which orders by its own AMD).
  OrderingType Ordering = OrderingType::Cholmod;
  double IterationSeconds = 0.0;
  /// The part of IterationSeconds spent in solves with the factorizations (the rest is the
  /// orthogonalization and the projected problems of the block solver).
  double SolveSeconds = 0.0;
  Index Operations = 0; ///< solves with the factorization
  Index Restarts = 0;
  Index BasisReads = 0;     ///< block solver: see BlockKrylovResult::BasisReads
  Index Factorizations = 0; ///< numeric factorizations (one per shift)
  Index Slices = 0;         ///< slices of spectrum slicing (0: one shift)
};

struct EigenResult
{
  Status Outcome;
  EigenStatistics Statistics;
  Eigen::VectorXd Values;  ///< ascending
  Eigen::MatrixXd Vectors; ///< N x NumberOfEigenpairs, A-orthonormal columns
};

/// Requires 1 <= NumberOfEigenpairs <= N (with Dirichlet, the rows not flagged), S symmetric and
/// every mass entry finite and > 0 (the
/// counts and the mass are checked: a violation gives a failed outcome, not a crash). Never
/// throws: an exception inside (out of memory, Spectra's own errors) gives a failed outcome.
EigenResult SmallestEigenpairs(const SparseMatrix& stiffness, const Eigen::VectorXd& mass,
  const EigenOptions& options = {});
}

#endif
