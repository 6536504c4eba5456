// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboCorrespondence.h
 * @brief A point-to-point correspondence between two sampled surfaces through their eigenbases:
 * a functional map from descriptors (Ovsjanikov et al. 2012), refined by ZoomOut (Melzi et al.
 * 2019), and the nearest neighbour in the spectral embedding.
 *
 * Each shape comes as its A-orthonormal eigenvectors Phi (N x m), eigenvalues lambda (ascending)
 * and area elements a. Both are first normalised to unit total area (lambda * area,
 * Phi * sqrt(area)), so that nothing depends on the units or the scale of either scan.
 *
 * 1. Descriptors: the wave kernel signature (lboSignatures.h) at NumberOfDescriptors energies,
 *    the same energies on both shapes (the default energies of the source's normalised
 *    spectrum), from all m eigenpairs; optionally also the heat kernel signature at as many
 *    log-spaced times. WKS is the default because it separates the scales of the spectrum evenly
 *    (HKS is dominated by the low modes; Aubry et al. 2011). Each landmark pair (source point,
 *    target point) adds its heat kernel map k_t(x, l) at LandmarkTimes times. Every descriptor
 *    column is scaled to unit A-norm on its shape.
 * 2. Functional map. C (k x k, k = NumberOfBasesStart) takes the coefficients of a function on
 *    the target to those of its pull-back to the source: Pi Phi_t ~ Phi_s C for the point map Pi
 *    (source point -> target point). With D_s = Phi_s^T A_s F_s and D_t = Phi_t^T A_t F_t (k x d)
 *    it minimises, row by row (every term separates over the rows of C),
 *      |C D_t - D_s|^2 + alpha sum_ij (lambda_s,i - lambda_t,j)^2 C_ij^2 + beta |C - O|^2,
 *    descriptor preservation, commutativity with the Laplacians (eigenvalues scaled by the
 *    source's k-th, so alpha does not depend on k), and orthogonality: O is the orthogonal
 *    matrix nearest C (its polar factor), updated OrthogonalityIterations times (a map between
 *    isometric shapes is orthogonal).
 * 3. ZoomOut: the point map of the current C (below) on a farthest-point subsample of each
 *    shape, then C of size k + ZoomOutStep as the least squares solution of Phi_s C = Pi Phi_t
 *    on that subsample (its points are spread about evenly, each standing for about the same
 *    area, so the rows are not weighted), until k = NumberOfBasesEnd.
 * 4. The map of every source point: the target point whose embedding Phi_t(y) (k coordinates)
 *    is nearest to Phi_s(x) C, by an exact search (blocked brute force, results independent of
 *    the schedule).
 *
 * Symmetry. A descriptor is an intrinsic quantity, so on a shape with an intrinsic symmetry it is
 * symmetric, and its projection on an eigenfunction that is odd under the symmetry vanishes: the
 * descriptors then cannot tell the map from its composition with the symmetry, nor the sign of
 * that eigenfunction. The result flags the low modes (1 .. k - 1) whose descriptor projection
 * |D_i| is below AmbiguityThreshold times the largest on either shape, and the near-repeated
 * eigenvalues (relative gap below RepeatedGap), and says that landmarks are needed. Landmark
 * descriptors are not symmetric and lift the ambiguity: a flagged mode counts as resolved when
 * it is at least 0.1 (its RMS is 1 at unit area) at one of the source's landmarks, and a
 * near-repeated pair when both of its modes are (the landmarks' values fix the rotation within
 * the eigenspace).
 *
 * Cost: the final search is 2 N_s N_t k flops; each ZoomOut step 2 n^2 k on the subsample.
 */
#ifndef lboCorrespondence_h
#define lboCorrespondence_h

#include "lboCommon.h"

#include <utility>
#include <vector>

namespace lbo
{
/// One shape's eigenbasis (not owned: the references must outlive the call).
struct SpectralShape
{
  const Eigen::MatrixXd& Basis;    ///< N x m, A-orthonormal, column 0 the constant mode
  const Eigen::VectorXd& Values;   ///< m, ascending
  const std::vector<double>& Area; ///< N, >= 0 (0: a point left out), positive sum
  const Points& Coordinates;       ///< 3 x N, for the farthest-point subsample only
};

enum class DescriptorType
{
  Wave,       ///< WKS (default)
  Heat,       ///< HKS
  WaveAndHeat ///< both
};

struct CorrespondenceOptions
{
  /// The size of the first functional map (from the descriptors); >= 2. 20: the low modes of
  /// scans are stable and well separated there (Melzi et al. start ZoomOut from 20 or fewer).
  Index NumberOfBasesStart = 20;
  /// The size of the final map; >= NumberOfBasesStart, at most the eigenpairs of both shapes.
  Index NumberOfBasesEnd = 100;
  /// The basis grows by this many per ZoomOut step (>= 1).
  Index ZoomOutStep = 5;
  /// Points of each shape's farthest-point subsample for ZoomOut (0 or more than N: all).
  Index SubsampleSize = 3000;
  DescriptorType Descriptors = DescriptorType::Wave;
  /// Energies (WKS) and times (HKS): 100, Aubry et al.'s count.
  Index NumberOfDescriptors = 100;
  /// alpha and beta of the file comment. The descriptor term is of order 1 per descriptor (unit
  /// A-norm columns) and the eigenvalues are scaled to 1 at the k-th, so 0.1 lets the descriptors
  /// lead and breaks their ties by the spectrum; ZoomOut then corrects the first map, so the
  /// result depends little on them.
  double CommutativityWeight = 1e-1;
  double OrthogonalityWeight = 1e-1;
  Index OrthogonalityIterations = 5;
  /// (source point, target point) pairs known to correspond.
  std::vector<std::pair<Index, Index>> Landmarks;
  Index LandmarkTimes = 5;
  /// Symmetry detection (file comment). An odd mode's projection vanishes up to the sampling's
  /// asymmetry; 2 % flags most of the low modes of the tests' random ellipsoid and none of the
  /// dragon scan or the bent region (Core.Correspondence.*, RealScans.DragonCorrespondence;
  /// README, Correspondence between two scans, has the counts).
  double AmbiguityThreshold = 0.02;
  double RepeatedGap = 1e-3;
  ParallelFor Schedule = SerialFor;
  /// Polled between steps; true stops the computation ("cancelled").
  std::function<bool()> Abort;
  /// Called with the fraction done (0 to 1).
  std::function<void(double)> Progress;
};

struct CorrespondenceResult
{
  Status Outcome;
  std::vector<Index> Map;       ///< for every source point, its target point
  Eigen::MatrixXd FunctionalMap; ///< the final C (NumberOfBasesEnd square)
  /// Low modes the descriptors cannot orient (file comment), near-repeated eigenvalue pairs.
  std::vector<Index> AmbiguousModes;
  Index RepeatedEigenvalues = 0;
  /// Empty, or a sentence saying that the shape looks symmetric and landmarks are needed.
  std::string Warning;
};

/// The correspondence of the file comment. Fails with a message for inconsistent sizes, too few
/// eigenpairs, bad landmarks, or when cancelled.
CorrespondenceResult ComputeCorrespondence(
  const SpectralShape& source, const SpectralShape& target, const CorrespondenceOptions& options);

/// For every row of `queries` (n_q x k), the index of the nearest row of `points` (n_p x k), by
/// Euclidean distance, ties to the lower index. Exact: a blocked brute force.
std::vector<Index> NearestRows(
  const Eigen::MatrixXd& queries, const Eigen::MatrixXd& points, const ParallelFor& pfor = SerialFor);

/// `count` farthest-point samples of `points` (starting from point 0), ascending indices; all
/// points when count <= 0 or count >= N.
std::vector<Index> FarthestPointSubsample(const Points& points, Index count);
}

#endif
