// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboBlockEigensolver.h
 * @brief Block Krylov-Schur iteration for the largest eigenvalues of a symmetric positive
 * definite operator T that is applied to a block of vectors at once.
 *
 * Used by SmallestEigenpairs with T = (M - sigma I)^-1 (shift-invert): one application of T to
 * a block of b columns is one multi-right-hand-side solve with the Cholesky factor, which costs a
 * small multiple of a single solve (BLAS-3 in CHOLMOD's supernodal solve).
 *
 * The method keeps an orthonormal basis V of at most MaxBasis columns with T V = V H + Q B
 * (H symmetric, Q the next block, orthogonal to V). Each block iteration applies T to the
 * newest block, orthogonalizes the result against V by classical Gram-Schmidt as matrix
 * products (a second pass only for columns whose norm fell below 0.7 of its value, "twice is
 * enough"), and orthonormalizes it within the block by modified Gram-Schmidt twice (a column
 * that vanishes is replaced by a fixed pseudo-random one). The Ritz pairs of H give the residual
 * norms ||B s|| without touching V. When the basis is full it is restarted thick
 * (Krylov-Schur): V is rotated to the leading Ritz vectors, the leading converged ones are
 * locked (kept in V for orthogonalization, out of the projected problem) and about half of the
 * free space is kept for the rest.
 *
 * The solve can be confined to the orthogonal complement of given orthonormal vectors with
 * disjoint supports (Deflation): the constant mode of every connected component, which T maps
 * to itself exactly, so every component's zero eigenvalue is exact and complete.
 *
 * The products with the basis (Gram-Schmidt and the restarts' rotations) run over pieces of 1024
 * rows on the caller's schedule; a product's terms are summed in the order of the pieces, so the
 * result does not depend on the thread count. Every other step is serial (or a BLAS call on
 * fixed shapes) and the start block is a fixed hash of the row and column indices, so results
 * are identical from run to run.
 */
#ifndef lboBlockEigensolver_h
#define lboBlockEigensolver_h

#include "lboCommon.h"

#include <vector>

namespace lbo
{
/// Orthonormal vectors with disjoint supports: vector c is Value(i) at the rows i with
/// Label(i) == c and zero elsewhere; Label(i) == -1 puts row i in no vector.
struct DisjointBasis
{
  std::vector<Index> Label;
  Eigen::VectorXd Value;
  Index Count = 0;

  /// W -= Z (Z^T W): removes the span of the vectors from every column of W.
  void Project(Eigen::Ref<Eigen::MatrixXd> w) const;
  /// The first min(count, Count) vectors as the columns of a dense matrix.
  Eigen::MatrixXd Dense(Index count) const;
};

struct BlockKrylovOptions
{
  Index NumberOfEigenpairs = 20; ///< wanted: the largest eigenvalues of T
  Index BlockSize = 8;           ///< columns per application of T
  Index MaxBasis = 0;            ///< columns of V; 0 chooses BlockBasis (capped by the space)
  double Tolerance = 1e-10;      ///< converged when ||T y - theta y|| <= Tolerance * theta
  Index MaxRestarts = 1000;
  Index Deflated = 0; ///< added to the counts of pairs in messages (the caller's own pairs)
  /// T may be indefinite: the wanted pairs are those of largest |theta| (shift-invert inside
  /// the spectrum), converged when ||T y - theta y|| <= Tolerance |theta|.
  bool Indefinite = false;
  /// Orthonormal columns (n rows, may be null or empty) the solve is also confined to the
  /// orthogonal complement of: eigenvectors of T found before (another slice of the spectrum).
  const Eigen::MatrixXd* Locked = nullptr;
  /// Runs the dense products over the basis's rows (pieces of 1024 rows; see lboCommon.h). A
  /// schedule that returns false (cancelled) stops the solve with the outcome "cancelled".
  ParallelFor Schedule = SerialFor;
  std::function<bool()> Abort;          ///< polled before every application of T
  /// Rows spread over several processes (T distributed by rows, each process holding n of
  /// them): Sum adds a buffer over the processes, leaving the same result on every one (null:
  /// this process holds every row). Every inner product, norm and stop decision then goes
  /// through it, so every process takes the same steps; GlobalRows is the rows over all
  /// processes and FirstRow this process's first one (the start block's hash is of the global
  /// row, so it is the one-process start block). Deflation and Locked must be empty then.
  std::function<void(double* data, Index count)> Sum;
  Index GlobalRows = 0; ///< with Sum: the rows over all processes
  Index FirstRow = 0;   ///< with Sum: the global index of this process's first row
  std::function<void(double)> Progress; ///< fraction of the wanted pairs converged, per check
};

struct BlockKrylovResult
{
  Status Outcome;
  Eigen::VectorXd Values;  ///< eigenvalues of T, descending (in |theta| when Indefinite)
  Eigen::MatrixXd Vectors; ///< orthonormal, orthogonal to the deflated vectors
  Index Operations = 0;    ///< columns to which T was applied
  Index Restarts = 0;
  /// Columns of n entries read by the orthogonalization and rotation products (a dense
  /// product with a block of b columns is memory-bound: its cost is about this count times n).
  Index BasisReads = 0;
};

/// The basis of the block solver for `pairs` wanted pairs (one shift, or one slice of spectrum
/// slicing): `maxBasis` when positive, else the larger of 2 pairs and pairs + 8 blocks (few pairs
/// need room for their blocks to converge). With thick restarts a basis about twice the wanted
/// pairs needs about as many solves as a larger one and reads less in the orthogonalization,
/// which is most of the time (README, Speed: Eigensolvers, has the solves and the basis columns
/// read on a sphere and a scan against the rule before, 3 pairs + 132).
Index BlockBasis(Index maxBasis, Index pairs, Index blockSize = 8);

/// T applied to a block: out = T in (in and out are n x b; out is sized by the callee).
using BlockOperator = std::function<void(const Eigen::MatrixXd& in, Eigen::MatrixXd& out)>;

/// The NumberOfEigenpairs largest eigenpairs of the symmetric positive definite T on the orthogonal
/// complement of `deflation` (n rows, this process's with options.Sum). Fails (never throws for
/// numerical reasons) when cancelled or when MaxRestarts is reached, saying how many pairs had
/// converged.
BlockKrylovResult BlockKrylovSchur(const BlockOperator& apply, Index n,
  const DisjointBasis& deflation, const BlockKrylovOptions& options);
}

#endif
