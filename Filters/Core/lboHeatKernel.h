// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboHeatKernel.h
 * @brief The heat-kernel Laplace-Beltrami operator of Eq. 5 in symmetric form S h = lambda A h.
 *
 * (Delta f)(p_i) = c sum_j exp(-|p_i - p_j|^2 / 4t) (f_j - f_i) A_j. Multiplying row i by A_i
 * gives a symmetric stiffness matrix: w_ij = c A_i A_j exp(-|p_i - p_j|^2 / 4t), S_ij = -w_ij,
 * S_ii = sum_j w_ij, with mass A = diag(A_i), so that -Delta = A^-1 S, S 1 = 0, and the spectrum of
 * -Delta is that of the pencil (S, A).
 *
 * The kernel is cut off at |p_i - p_j|^2 = 4 t s_c (the support, default s_c = 9: the kernel has
 * fallen to e^-9 there). c = 1 / (4 pi t^2) is the value for the untruncated kernel in the plane;
 * the cut-off removes the fraction (1 + s_c) e^-s_c of the kernel's second moment, so c is divided
 * by 1 - (1 + s_c) e^-s_c, which makes the truncated operator exact on quadratics in the plane.
 *
 * Kernel width. t = KernelWidthFactor * h^2 with h the median local spacing (lboNeighbors.h) and
 * KernelWidthFactor = 1 by default. Each row holds about pi 4 s_c t / h^2 (about 110) entries.
 *
 * Adaptive width (AdaptiveWidth, default on). On a cloud whose density varies, one t is too wide
 * where the points are dense (smoothing bias, ~ lambda t / 3) and too narrow where they are sparse
 * (too few points under the kernel: quadrature error). The adaptive width gives every point its
 * own t_i = KernelWidthFactor * s_i^2, with s_i the local spacing h_p smoothed over the kernel's
 * radius R = 2 sqrt(s_c t) (repeated means over the k nearest neighbours; KernelWidths), and each
 * pair the harmonic mean t_ij = 2 t_i t_j / (t_i + t_j), in the weight and in c. The pair width
 * is symmetric, so S stays symmetric with S 1 = 0. A smooth variation of t adds no first-order
 * drift: the kernel's second moment, which produces Delta f, does not depend on t in two
 * dimensions (d/dt of int u_a u_b exp(-|u|^2/4t) / (4 pi t^2) du is 0). Sampling noise in t,
 * however, unbalances the kernel's first moment and enters Delta f amplified by 1 / h; hence the
 * smoothing over the whole kernel radius (with a single k-NN mean the pointwise Delta f error on
 * a uniform sphere about tripled; smoothed it is unchanged: README, Accuracy, the table of the
 * heat kernel's width).
 *
 * Sampled normalisation (NormalizeKernel, default on). The constant c makes the integral of the
 * kernel's second moment exact; the sum over the samples, sum_j A_j K_ij |p_i - p_j|^2, misses it
 * by the quadrature error of the area elements, a few percent on i.i.d. random clouds (README,
 * Accuracy, has the mean and its spread from point to point), which lowers every eigenvalue by as
 * much. With this option c is
 * chosen per point, c_i = 4 / sum_j A_j K_ij |p_i - p_j|^2 (K_ij the unit-mass Gaussian), so that
 * every row is exact on quadratics, and the pair takes the mean (c_i + c_j) / 2; the cut-off
 * correction of c is then implicit. c_i is kept within 15 % of the analytic value (about five
 * standard deviations of the quadrature error): a larger deficit means missing surface (a
 * boundary, where half the kernel is empty), not quadrature error, and is compensated only up to
 * that bound.
 *
 * Crease-aware distance (CreaseAwareDistance). The Gaussian of the straight-line distance
 * |p_i - p_j| weights pairs across a sharp fold as if they were closer than along the surface.
 * With this option the distance is that of a two-segment path p_i -> q -> p_j through a surface
 * point q near the midpoint m = (p_i + p_j) / 2: q is m projected on the tangent plane of the
 * sample p_k nearest to m (its normal n_k), q = m - (n_k . (m - p_k)) n_k. On a smooth surface q
 * lies within O(h |m - q|) of the surface; across a fold it lands near the crease, so the path
 * follows the surface instead of cutting the fold. The path is never shorter than the chord, so
 * the cut-off search by chord length finds every pair with a path within the support. It costs
 * one nearest-neighbour query per pair.
 */
#ifndef lboHeatKernel_h
#define lboHeatKernel_h

#include "lboNeighbors.h"
#include "lboSparse.h"

#include <vector>

namespace lbo
{
struct HeatKernelOptions
{
  /// t; 0 selects the spacing default (KernelWidthFactor, AdaptiveWidth).
  double KernelWidth = 0.0;
  /// t = KernelWidthFactor * h^2 when KernelWidth is 0.
  double KernelWidthFactor = 1.0;
  /// s_c: pairs with |p_i - p_j|^2 > 4 t s_c get no weight.
  double KernelSupport = 9.0;
  /// When KernelWidth is 0: one t per point from the local spacing (see the file comment).
  bool AdaptiveWidth = true;
  /// c per point from the samples, so that every row is exact on quadratics (file comment).
  bool NormalizeKernel = true;
  /// The distance through a surface point near the midpoint (needs normals; file comment).
  bool CreaseAwareDistance = false;
};

/// The largest factor by which NormalizeKernel moves c from its analytic value (file comment).
constexpr double MaxKernelNormalization = 1.15;

/// t = factor * (median of the local spacings)^2.
double DefaultKernelWidth(const std::vector<double>& spacing, double factor);

/// The kernel width of every point that `options` selects: all equal to KernelWidth if it is
/// set, else DefaultKernelWidth, or with AdaptiveWidth factor * s_i^2 (the file comment).
std::vector<double> KernelWidths(const KnnGraph& graph, const std::vector<double>& spacing,
  const HeatKernelOptions& options, const ParallelFor& pfor = SerialFor);

/// The symmetric stiffness matrix S of the operator (see the file comment); `area` are the area
/// elements A_i, `widths` the kernel width t_i of every point, `support` s_c, `normalize` the
/// sampled normalisation. With `normals` (unit, 3 x N) the pair distance is the crease-aware one,
/// without them the straight line.
SparseMatrix HeatKernelStiffness(const NeighborSearch& search, const std::vector<double>& area,
  const std::vector<double>& widths, double support, bool normalize,
  const Normals* normals = nullptr, const ParallelFor& pfor = SerialFor);
}

#endif
