// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboSignatures.h
 * @brief Point signatures from the eigenpairs: heat kernel (Sun, Ovsjanikov, Guibas 2009), wave
 * kernel (Aubry, Schlickewei, Cremers 2011) and global point signature (Rustamov 2007).
 *
 * With A-orthonormal eigenvectors h_k and eigenvalues lambda_k (ascending, k = 0 .. m-1):
 * - HKS(x, t) = sum_k exp(-lambda_k t) h_k(x)^2, the heat kernel's diagonal K_t(x, x) truncated to
 *   the basis (every mode, the constant ones included). On a surface of Gauss curvature K,
 *   K_t(x, x) = 1 / (4 pi t) + K(x) / (12 pi) + O(t) as t -> 0; the truncation drops about
 *   exp(-lambda_m t) / (4 pi t) (a Weyl-law tail), so small t need many eigenpairs.
 *   Default times (Sun et al.): log-spaced from 4 ln 10 / lambda_{m-1} to 4 ln 10 / lambda_1.
 * - WKS(x, e) = sum_k h_k(x)^2 g_e(lambda_k) / sum_k g_e(lambda_k), g_e(lambda) =
 *   exp(-(e - ln lambda)^2 / (2 sigma^2)), over the modes with lambda_k > 0. Default energies
 *   (Aubry et al.): E values evenly spaced on [ln lambda_1 + 2 sigma, ln lambda_{m-1} - 2 sigma],
 *   sigma = 7 (ln lambda_{m-1} - ln lambda_1) / E.
 * - GPS(x) = (h_1(x) / sqrt(lambda_1), h_2(x) / sqrt(lambda_2), ...), over the modes with
 *   lambda_k > 0: an embedding in which Euclidean distance approximates the commute-time
 *   distance. Each component's sign, and the basis of a repeated eigenvalue, are those of the
 *   eigensolver.
 * Modes count as constant (lambda = 0) when lambda_k <= 1e-8 lambda_{m-1}.
 *
 * Scale law: scaling the surface by s gives lambda / s^2 and h / s, so
 * HKS_s(x, s^2 t) = HKS(x, t) / s^2, WKS_s(x, e - 2 ln s) = WKS(x, e) / s^2 and GPS_s = GPS
 * (the default times scale by s^2 and the default energies shift by -2 ln s, so the default
 * signatures obey it). Rigid motions and isometries leave all three unchanged (up to the signs
 * and the degenerate eigenspaces for GPS).
 */
#ifndef lboSignatures_h
#define lboSignatures_h

#include "lboCommon.h"

namespace lbo
{
/// The index of the first mode with lambda_k > 1e-8 lambda_{m-1} (the number of constant modes).
Index FirstNonConstantMode(const Eigen::VectorXd& values);

/// `count` values log-spaced from lo to hi (0 < lo <= hi; one value, their geometric mean, for
/// count 1).
Eigen::VectorXd LogSpaced(double lo, double hi, Index count);

/// `count` times log-spaced from 4 ln 10 / lambda_{m-1} to 4 ln 10 / lambda_{first non-constant}
/// (one time, their geometric mean, for count 1). Empty when no mode is non-constant.
Eigen::VectorXd DefaultHeatTimes(const Eigen::VectorXd& values, Index count);

/// HKS (N x times) of the basis (N x m).
Eigen::MatrixXd HeatKernelSignature(
  const Eigen::MatrixXd& basis, const Eigen::VectorXd& values, const Eigen::VectorXd& times);

/// `count` default energies and their sigma (file comment). Empty energies when fewer than two
/// modes are non-constant.
Eigen::VectorXd DefaultWaveEnergies(const Eigen::VectorXd& values, Index count, double& sigma);

/// WKS (N x energies).
Eigen::MatrixXd WaveKernelSignature(const Eigen::MatrixXd& basis, const Eigen::VectorXd& values,
  const Eigen::VectorXd& energies, double sigma);

/// GPS (N x min(count, non-constant modes)).
Eigen::MatrixXd GlobalPointSignature(
  const Eigen::MatrixXd& basis, const Eigen::VectorXd& values, Index count);
}

#endif
