// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboApply.h
 * @brief Applying the operator to functions on the points: Delta f, the Gaussian smoothing that
 * makes the finite-volume Delta f convergent pointwise, and spectral reconstruction (Eq. 18).
 *
 * Functions are N x c matrices, one column per component.
 *
 * Pointwise finite volume. The plain finite-volume Delta f has an O(1) consistency error at
 * irregular cells (it is exact only where the tangential Hessian of f is isotropic); the error
 * oscillates from cell to cell with zero mean, so one area-weighted Gaussian average over a few
 * cells removes it: (G g)(p_i) = sum_j A_j exp(-|p_i - p_j|^2 / 4 t) g_j / sum_j A_j exp(...), with
 * t of order the squared spacing.
 */
#ifndef lboApply_h
#define lboApply_h

#include "lboNeighbors.h"
#include "lboSparse.h"

#include <vector>

namespace lbo
{
/// Delta f = -A^-1 S f.
Eigen::MatrixXd ApplyLaplacian(const SparseMatrix& stiffness, const std::vector<double>& area,
  const Eigen::MatrixXd& f);

/// The area-weighted, row-normalised Gaussian average of g (see the file comment), cut off at
/// |p_i - p_j|^2 = 4 t support.
Eigen::MatrixXd GaussianSmooth(const NeighborSearch& search, const std::vector<double>& area,
  double t, double support, const Eigen::MatrixXd& g, const ParallelFor& pfor = SerialFor);

/// The coefficients of Eq. 18, c_k = <f, h_k>_A = sum_i A_i h_k(i) f_i (m x columns of f): a
/// sum over the points, so the sum of the coefficients of disjoint parts of the cloud.
Eigen::MatrixXd ProjectionCoefficients(const Eigen::MatrixXd& basis,
  const std::vector<double>& area, const Eigen::MatrixXd& f);

/// Eq. 18: the A-orthogonal projection of f on the span of the given A-orthonormal basis
/// (N x m), sum_k <f, h_k>_A h_k.
Eigen::MatrixXd Reconstruct(const Eigen::MatrixXd& basis, const std::vector<double>& area,
  const Eigen::MatrixXd& f);
}

#endif
