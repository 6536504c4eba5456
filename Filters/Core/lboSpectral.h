// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboSpectral.h
 * @brief Spectral filters of functions on the points: a transfer function T(lambda) applied to
 * the coefficients of the eigenbasis, and the implicit heat flow for clouds too large for enough
 * eigenpairs.
 *
 * With A-orthonormal eigenvectors h_0 .. h_{m-1} (eigenvalues lambda_k, ascending) and
 * c_k = <f, h_k>_A, a function f (N x c, one column per component) is filtered to
 *   f' = sum_k T(lambda_k) c_k h_k + T_inf (f - sum_k c_k h_k),
 * where T_inf is the gain of the part of f the basis does not hold: 0 for the low-pass and the
 * heat diffusion (they remove it: their transfer must have fallen to about 0 by lambda_{m-1}),
 * 1 for the band gain (it keeps it, so the band must end inside the basis).
 *
 * Transfers (all smooth, so that a truncated series does not ring as a hard cut does):
 * - LowPass: T = 1 below lambda_c (1 - w), T = 0 above lambda_c (1 + w), a raised cosine
 *   cos^2(pi/2 (lambda - lambda_c (1 - w)) / (2 w lambda_c)) between (T(lambda_c) = 1/2);
 *   w = 0 is the hard cut.
 * - BandGain: T = 1 + (G - 1) B(lambda), B the smooth box that rises over
 *   [lambda_a (1 - w), lambda_a (1 + w)] and falls over [lambda_b (1 - w), lambda_b (1 + w)]
 *   with the same raised cosine: the band [lambda_a, lambda_b] is scaled by G (G > 1 enhances or
 *   exaggerates the features of that scale, 0 < G < 1 attenuates them, G = 0 removes them).
 * - Heat: T = exp(-t lambda), the heat flow of time t (the result at time t of df/dt = Delta f).
 *
 * Implicit heat flow: m backward-Euler steps (A + (t/m) S) f_{j+1} = A f_j, one sparse Cholesky
 * factorization for all steps and components. On the eigenvector h_k each step multiplies by
 * 1 / (1 + t lambda_k / m) exactly, so the transfer is (1 + t lambda / m)^-m: it equals
 * exp(-t lambda) to within (t lambda)^2 / (2 m) exp(-t lambda) (1 + O(t lambda / m)) for
 * t lambda / m small and, like the spectral heat flow, decreases monotonically to 0, so it damps
 * every high frequency (no basis is needed and nothing is truncated).
 */
#ifndef lboSpectral_h
#define lboSpectral_h

#include "lboCollective.h"
#include "lboSparse.h"

#include <functional>
#include <vector>

namespace lbo
{
enum class TransferType
{
  LowPass,
  BandGain,
  Heat
};

struct TransferOptions
{
  TransferType Type = TransferType::LowPass;
  double Cutoff = 1.0;      ///< LowPass: lambda_c > 0
  double TaperWidth = 0.5;  ///< w in [0, 1): the relative half-width of every smooth edge
  double BandLow = 1.0;     ///< BandGain: lambda_a >= 0
  double BandHigh = 2.0;    ///< BandGain: lambda_b > lambda_a
  double Gain = 2.0;        ///< BandGain: G >= 0
  double Time = 1.0;        ///< Heat: t >= 0
};

/// The smooth step of the transfers: 0 below x0 (1 - w), 1 above x0 (1 + w), the raised cosine
/// between (a hard step at x0 for w = 0).
double SmoothStep(double lambda, double x0, double w);

/// T(lambda).
double Transfer(const TransferOptions& options, double lambda);

/// T_inf: the gain of what the basis does not hold (1 for BandGain, 0 otherwise).
double TransferBeyondBasis(const TransferOptions& options);

/// f' of the file comment, given the basis (N x m, A-orthonormal), its eigenvalues and the area
/// elements: ApplyTransfer of the coefficients lbo::ProjectionCoefficients(basis, area, f)
/// (lboApply.h).
Eigen::MatrixXd SpectralFilter(const Eigen::MatrixXd& basis, const Eigen::VectorXd& values,
  const std::vector<double>& area, const Eigen::MatrixXd& f, const TransferOptions& options);

/// f' of the file comment from given coefficients c = H^T A f (m x c), the only sum over the
/// points: everything else is per point (row). So f' on a subset of the points (the rows of
/// `basis` and `f`, e.g. a rank's owned points) needs only c summed over all points (the
/// rows' partial sums ProjectionCoefficients added up); with the whole cloud's c,
/// SpectralFilter(basis, values, area, f, options) is ApplyTransfer(basis, values,
/// ProjectionCoefficients(basis, area, f), f, options), bit for bit.
Eigen::MatrixXd ApplyTransfer(const Eigen::MatrixXd& basis, const Eigen::VectorXd& values,
  const Eigen::MatrixXd& coefficients, const Eigen::MatrixXd& f, const TransferOptions& options);

/// `steps` backward-Euler steps of the heat flow of total time `time` (file comment), in place.
/// Fails with a message when the factorization fails (an area element that is not positive).
/// `coordinates` (the point of every row, optional) order the factorization (SpdSolver).
Status ImplicitHeatFlow(const SparseMatrix& stiffness, const std::vector<double>& area,
  double time, int steps, Eigen::MatrixXd& f, const Points* coordinates = nullptr);

/// The same steps on one process's rows (lboCollective.h; the overload above runs it with every
/// row): `solver` of the whole cloud's operator, `area` and `f` at the rows, time > 0. The
/// factorization is made once, then released; its failure and the solves' are agreed by every
/// process before the next collective step. `progress`, when given, gets the fraction of the
/// steps done after each. Collective.
Status ImplicitHeatFlow(const Collective& c, ShiftedSolver& solver, const Eigen::VectorXd& area,
  double time, int steps, Eigen::MatrixXd& f,
  const std::function<void(double)>& progress = nullptr);
}

#endif
