// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboGeodesic.h
 * @brief Geodesic distance on a point cloud by the heat method (Crane, Weischedel, Wardetzky
 * 2013), on the operator's own couplings.
 *
 * With S the symmetric stiffness (S_pq = -w_pq for the neighbours q of p, S 1 = 0) and
 * A = diag(area):
 * 1. Heat: (A + t S) u = delta, delta the indicator of the sources (one backward-Euler step of
 *    the heat flow of time t; t = h^2 by default, h the point spacing). The boundary condition is
 *    the operator's natural (Neumann) one. (Crane et al. also suggest the mean with the
 *    Dirichlet solution; on the unit square from (1/2, 1/4) it raised the mean error from 0.49 %
 *    to 0.67 % at 101 x 101 points, so it is not used.)
 * 2. Gradient: at every point p, the weighted least-squares gradient in the tangent plane T_p,
 *    g_p = argmin_{g in T_p} sum_q w_pq (u_q - u_p - g . P_p (q - p))^2 over the neighbours q of p
 *    in S (P_p the projection on T_p): exact for functions linear in the tangent plane. The field
 *    X = -g / |g| (0 where g vanishes).
 * 3. Divergence, paired with the same couplings: the flux of X out of the cell of p through its
 *    edge with q is approximated by w_pq ((X_p + X_q) / 2) . (q - p), so
 *    A_p (div X)_p = sum_q w_pq ((X_p + X_q) / 2) . (q - p). For a gradient field X = grad f the
 *    midpoint rule makes the flux f_q - f_p (exact for quadratics), so this divergence is
 *    consistent with the operator itself, A div grad f = -S f; it is antisymmetric in p and q,
 *    so the fluxes sum to zero exactly, as the singular Poisson problem needs.
 * 4. Poisson: S phi = -A div X (solved as (S + eps A) phi, eps = 1e-10 times the mean S_pp / A_p,
 *    which fixes only the free constant), then phi shifted so that its smallest value is 0.
 * Both matrices are factorized once in Prepare; Distance then costs two solves per call, so new
 * sources reuse the factorizations.
 *
 * Accuracy: the heat step smooths the distance near the sources over about sqrt(t) = h, and the
 * normalised gradient is first-order accurate, so the error is O(h) (measured against refinement
 * in the tests). Points of a component without a source get the value of the constant solve
 * there (meaningless); the caller should give every component a source.
 */
#ifndef lboGeodesic_h
#define lboGeodesic_h

#include "lboSolve.h"

#include <vector>

namespace lbo
{
/// Steps 2 and 3 of the file comment on the operator's couplings. Both are per point p: the
/// gradient at p reads only p's column of the stiffness and u at p's neighbours in it, and
/// -A_p div X only p's column and X at those neighbours. So a subset of the points (`rows`, e.g.
/// a rank's owned points on a piece that holds their neighbours) gets the values of the whole
/// cloud when its neighbours hold the whole cloud's u and X.
class HeatFlux
{
public:
  /// The gradient weights of the columns `rows` of `stiffness` (every column when empty).
  /// `points` and `normals` (unit) per row of `stiffness`.
  void Prepare(const Points& points, const Normals& normals, const SparseMatrix& stiffness,
    const std::vector<Index>& rows = {});

  /// The tangent-plane least-squares gradient of u at the rows (3 x N, 0 at other points).
  Eigen::Matrix3Xd Gradient(const Eigen::VectorXd& u) const;
  /// X = -grad u / |grad u| at the rows (0 at other points and where the gradient vanishes).
  Eigen::Matrix3Xd Field(const Eigen::VectorXd& u) const;
  /// -A div X at the rows, by the antisymmetric fluxes of the file comment (0 at other points).
  Eigen::VectorXd Divergence(const Eigen::Matrix3Xd& x) const;

private:
  SparseMatrix Stiffness;
  Points Positions;
  std::vector<Index> Rows; ///< every column when empty
  /// Per stored entry of Stiffness (column p, row q != p): the vector G_pq with
  /// g_p = sum_q G_pq (u_q - u_p).
  std::vector<Eigen::Vector3d> Weights;

  Index Count() const;
  Index Row(Index r) const { return this->Rows.empty() ? r : this->Rows[r]; }
};

class HeatGeodesics
{
public:
  /// Factorizes A + t S and S + eps A and precomputes the gradient weights. `points`, `normals`
  /// (unit) and `area` (> 0) per row of `stiffness`.
  Status Prepare(const Points& points, const Normals& normals, const SparseMatrix& stiffness,
    const std::vector<double>& area, double t);
  bool Ok() const { return this->Prepared; }
  double Time() const { return this->HeatTime; }

  /// The distance of every point from the nearest source (indices into the points).
  Status Distance(const std::vector<Index>& sources, Eigen::VectorXd& distance) const;

  /// The normalised field -grad u / |grad u| of the last heat solve is not kept; this gives the
  /// tangent-plane least-squares gradient of any function (3 x N), for tests and callers.
  Eigen::Matrix3Xd Gradient(const Eigen::VectorXd& u) const;

private:
  Index Size = 0;
  HeatFlux Flux;
  SpdSolver Heat;
  SpdSolver Poisson;
  double HeatTime = 0.0;
  bool Prepared = false;
};
}

#endif
