// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboMemory.h
 * @brief How much memory an operator and an eigensolve need, estimated before anything is
 * allocated, so that requests no machine can serve are refused up front.
 *
 * With N points, nev eigenpairs and e entries per row of S:
 * - operator: S, its scaled copy D S D, the shifted copy that is factorized and CHOLMOD's view
 *   of it, about 12 bytes per entry each: 48 N e bytes;
 * - factorization: the sparse Cholesky factor of a surface-like graph has about
 *   0.5 e N log2 N entries with nested-dissection orderings, for either operator (README, Speed,
 *   has the coefficients measured with CHOLMOD); 0.6, with a margin above them, with 10 bytes
 *   per entry (value and index) is used;
 * - basis: for the block solver (lboBlockEigensolver.h, the default) N (MaxBasis + 2 b)
 *   doubles, MaxBasis = min(BlockBasis, N - b), b = 8, the basis and two blocks; for Spectra's
 *   Lanczos N ncv doubles, ncv = min(N, max(2 nev + 1, nev + 20));
 * - eigenvectors: N nev doubles, twice (the solver's Ritz vectors and the A-scaled result), plus
 *   the output arrays, one per input point;
 * - with spectrum slicing (block solver, more pairs than EigenOptions::PairsPerSlice allows for
 *   one shift, SlicePairs): per = pairs per slice; the basis of one slice (BlockBasis, 2 per,
 *   and 2 b columns) plus its copy of the locked earlier pairs and its Ritz vectors (3 per
 *   columns), the accepted pairs once (nev + per columns, scaled in place into the result), the output
 *   arrays, and a second factor (the LDL^T of the slice beside the first slice's Cholesky);
 * - the dense path (N <= 400 or nev >= N / 2) instead holds three N x N matrices.
 * Entries per row: about 7 for the finite-volume operator, 4 pi KernelSupport t / h^2 for the
 * heat kernel (at most N).
 */
#ifndef lboMemory_h
#define lboMemory_h

#include "lboCommon.h"
#include "lboEigensolver.h"

#include <cstddef>
#include <string>

namespace lbo
{
struct MemoryEstimate
{
  double Operator = 0.0;      ///< bytes for S and its copies
  double Factorization = 0.0; ///< bytes for the sparse Cholesky factor, or the dense matrices
  double Basis = 0.0;         ///< bytes for the Krylov basis
  double Vectors = 0.0;       ///< bytes for the eigenvectors (solver, result, output)

  double Total() const
  {
    return this->Operator + this->Factorization + this->Basis + this->Vectors;
  }
};

/// Entries per row of the finite-volume stiffness matrix (a hexagonal cell and its centre, with
/// a margin for irregular clouds).
constexpr double FiniteVolumeEntriesPerRow = 8.0;

/// Entries per row of the heat-kernel stiffness matrix of width t and support s_c on a surface
/// of median spacing h, at most n.
double HeatKernelEntriesPerRow(double t, double support, double h, Index n);

/// The memory of the neighbour structures every filter builds first, for n input points and k
/// neighbours: the copied and merged points, the k-NN graph (an index and a squared distance per
/// neighbour), the k-d tree, the map from input points, the spacing, the neighbourhood shapes,
/// the normals, the cells and the output arrays: about (16 k + 240) bytes per point (before this
/// estimate existed that memory went uncounted: README, Speed, has what a million-point cloud
/// grew by).
MemoryEstimate EstimateCloudMemory(Index n, Index k);

/// The memory of the operator alone (for applying it).
MemoryEstimate EstimateOperatorMemory(Index n, double entriesPerRow);

/// The memory of computing nev eigenpairs of an operator on n points, whose eigenvectors are
/// then written for outputPoints points (see the file comment).
/// pairsPerSlice: EigenOptions::PairsPerSlice (0 automatic).
MemoryEstimate EstimateEigenMemory(Index n, Index nev, double entriesPerRow, Index outputPoints,
  EigensolverType solver = EigensolverType::Block, Index pairsPerSlice = 0);

/// The physical memory of this machine in bytes (0 when it cannot be determined).
double PhysicalMemory();

/// Asks Linux to back the whole 2 MiB pages inside a large, not yet touched block with
/// transparent huge pages, where the system gives them only on request (the "madvise" mode of
/// most distributions): first touches then fault once per 2 MiB instead of once per 4 KiB, and
/// long scans of the block miss the TLB far less. Advice only: nothing changes where it is
/// refused, and the block stays what it was (freed as before). Blocks under 4 MiB are left alone.
void AdviseHugePages(void* block, std::size_t bytes);

/// Returns to the system the whole 4 KiB pages inside a block that will not be read again
/// (Linux: madvise MADV_DONTNEED, after which a page reads as zeros; elsewhere nothing). The
/// block stays allocated and is freed as before.
void ReleasePages(void* block, std::size_t bytes);

/// "1.5 GB", "320 MB", "12 kB": bytes for a message.
std::string FormatBytes(double bytes);
}

#endif
