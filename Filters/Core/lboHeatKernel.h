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
 * The kernel width defaults to t = KernelWidthFactor * h^2, with h the median local spacing
 * (lboNeighbors.h) and KernelWidthFactor = 1 (see DefaultKernelWidth for the measurement behind it).
 * Each row holds about pi 4 s_c t / h^2 (about 110) entries at the defaults.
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
  /// t; 0 selects DefaultKernelWidth(spacing, KernelWidthFactor).
  double KernelWidth = 0.0;
  /// t = KernelWidthFactor * h^2 when KernelWidth is 0.
  double KernelWidthFactor = 1.0;
  /// s_c: pairs with |p_i - p_j|^2 > 4 t s_c get no weight.
  double KernelSupport = 9.0;
};

/// t = factor * (median of the local spacings)^2.
double DefaultKernelWidth(const std::vector<double>& spacing, double factor);

/// The symmetric stiffness matrix S of the operator (see the file comment); `area` are the area
/// elements A_i and `t` the kernel width.
SparseMatrix HeatKernelStiffness(const NeighborSearch& search, const std::vector<double>& area,
  double t, double support, const ParallelFor& pfor = SerialFor);
}

#endif
