// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboEigensolver.h
 * @brief The smallest eigenpairs of the pencil S h = lambda A h with A diagonal and positive.
 *
 * With D = A^-1/2 the pencil is the standard symmetric problem M y = lambda y, M = D S D, and
 * h = D y; orthonormal y give A-orthonormal h (sum_i A_i h_j(i) h_l(i) = delta_jl).
 * Large problems use Spectra's Lanczos solver in shift-invert mode on M - sigma I, factorized
 * once by CHOLMOD's supernodal Cholesky (SuiteSparse) when the build has it, else by Eigen's
 * SimplicialLDLT. S is positive semi-definite (its null space holds the constant
 * function of each connected component), so the shift is taken below the spectrum,
 * sigma = -1 / sum_i A_i (for the unit sphere -0.08, against lambda_1 = 2): M - sigma I is then
 * positive definite and the singular constant mode cannot break the factorization. The mass is
 * scaled to mean 1 for the solve, so the convergence test is relative at any scale. Small
 * problems (N <= 400) are solved densely.
 *
 * Eigenvalues come out ascending. The sign of each eigenvector is fixed so that its entry of
 * largest magnitude (the first such) is positive, so results are reproducible.
 */
#ifndef lboEigensolver_h
#define lboEigensolver_h

#include "lboHeatKernel.h"

namespace lbo
{
enum class FactorizationType
{
  Automatic,     ///< CHOLMOD's supernodal Cholesky when built with it, else SimplicialLDLT
  SimplicialLDLT ///< Eigen's SimplicialLDLT (always available)
};

/// Whether this build can factorize with CHOLMOD (SuiteSparse).
bool HaveCholmod();

struct EigenOptions
{
  Index NumberOfEigenpairs = 20;
  FactorizationType Factorization = FactorizationType::Automatic;
  double Tolerance = 1e-10;
  Index MaxIterations = 1000;
  /// Polled before every solve with the factorization (the iterative path); when it returns
  /// true the solve stops and the outcome says "cancelled".
  std::function<bool()> Abort;
};

/// Where an iterative solve spent its time (zero for the dense path).
struct EigenStatistics
{
  double FactorizationSeconds = 0.0;
  double IterationSeconds = 0.0;
  Index Operations = 0; ///< solves with the factorization
  Index Restarts = 0;
};

struct EigenResult
{
  Status Outcome;
  EigenStatistics Statistics;
  Eigen::VectorXd Values;  ///< ascending
  Eigen::MatrixXd Vectors; ///< N x NumberOfEigenpairs, A-orthonormal columns
};

/// Requires 1 <= NumberOfEigenpairs <= N, S symmetric and every mass entry finite and > 0 (the
/// counts and the mass are checked: a violation gives a failed outcome, not a crash).
EigenResult SmallestEigenpairs(const SparseMatrix& stiffness, const Eigen::VectorXd& mass,
  const EigenOptions& options = {});
}

#endif
