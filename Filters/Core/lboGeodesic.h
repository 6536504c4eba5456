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
 *    Dirichlet solution; on the unit square it raised the mean error, so it is not used: README,
 *    Applications: geodesic distance, has the figures.)
 * 2. Gradient: at every point p, the weighted least-squares gradient in the tangent plane T_p,
 *    g_p = argmin_{g in T_p} sum_q w_pq (u_q - u_p - g . P_p (q - p))^2 over the neighbours q of p
 *    in S (P_p the projection on T_p): exact for functions linear in the tangent plane. The field
 *    X = -g / |g| (0 where g vanishes). On an irregular stencil g is the fit of log u rather
 *    than of u (the same direction): u decays like exp(-d / sqrt(t)) away from the sources, so
 *    log u is nearly linear in the distance d, whereas the fit of u is biased by its second
 *    derivatives (|u''| / |u'| ~ 1 / sqrt(t) = 1 / h) through the stencil's odd moments. On i.i.d.
 *    random clouds that bias turned X by several degrees at every point, and since only the
 *    component of a unit X along the true gradient counts, the distance came out short by a fixed
 *    fraction everywhere, not falling with h (README, Applications: geodesic distance). On a
 *    point-symmetric stencil (a lattice) the odd moments vanish and the fit of u is the better one:
 *    its differences follow the lattice's own heat kernel, whose decay depends on the direction,
 *    where log u's do not (with log u alone the error on a grid stops falling with h). So the unit
 *    directions of the two fits are mixed per point by the asymmetry a_p = |sum_q w_pq |e|^2 e| /
 *    sum_q w_pq |e|^3 (e = P_p (q - p); 0 for a symmetric stencil, 1 for a one-sided one): log u's
 *    with weight min(1, a_p / AsymmetricStencil). Where u underflowed to 0 near p, the fit of u is
 *    used.
 * 3. Divergence, paired with the same couplings: the flux of X out of the cell of p through its
 *    edge with q is approximated by w_pq ((X_p + X_q) / 2) . (q - p), so
 *    A_p (div X)_p = sum_q w_pq ((X_p + X_q) / 2) . (q - p). For a gradient field X = grad f the
 *    midpoint rule makes the flux f_q - f_p (exact for quadratics), so this divergence is
 *    consistent with the operator itself, A div grad f = -S f; it is antisymmetric in p and q,
 *    so the fluxes sum to zero exactly, as the singular Poisson problem needs.
 * 4. Poisson: S phi = -A div X (solved as (S + eps A) phi, eps = 1e-10 times the mean S_pp / A_p,
 *    which fixes only the free constant).
 * 5. Shift: the heat step rounds the distance's cone at a source over a few sqrt(t), and the
 *    Poisson solution keeps that rounding as a constant offset of a fraction of h beyond it (so
 *    shifting the smallest value to 0 left every distance short by that much: README, Applications:
 *    geodesic distance). Near a source the chord is the geodesic distance, so phi is shifted by its
 *    mean deviation from the chord to the nearest source on the ring
 *    RingInner sqrt(t) <= |q - s| <= RingOuter sqrt(t) (leaving out points whose phi exceeds the
 *    chord by more than sqrt(t): not on the source's sheet), clamped at 0 (values within the ring's
 *    inner radius stay close to the chord: README, Applications: geodesic distance). On a cloud too
 *    small for the ring (no point in it) the smallest value is shifted to 0 as before.
 * Both matrices are factorized once in Prepare; Distance then costs two solves per call, so new
 * sources reuse the factorizations. Steps 1-5 are written once (HeatDistance), on one process's
 * rows (lboCollective.h): serially every point, or a rank's rows of a distributed cloud, whose
 * parallel module supplies the sums, the row exchange and the solvers.
 *
 * Accuracy: away from the sources the error falls at least as h on regular samples and about as
 * h^(2/3) on i.i.d. random ones (checked by refinement in the tests; README's geodesic-distance
 * table and Testing/Benchmark/lboGeodesicAccuracy). Points of a component without a source get
 * the value of the constant solve there (meaningless); the caller should give every component a
 * source.
 */
#ifndef lboGeodesic_h
#define lboGeodesic_h

#include "lboCollective.h"
#include "lboSolve.h"

#include <memory>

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
  /// X = -grad u / |grad u| at the rows (0 at other points and where the gradient vanishes), its
  /// direction from the fit of log u (step 2 of the file comment).
  Eigen::Matrix3Xd Field(const Eigen::VectorXd& u) const;
  /// -A div X at the rows, by the antisymmetric fluxes of the file comment (0 at other points).
  Eigen::VectorXd Divergence(const Eigen::Matrix3Xd& x) const;
  const Points& GetPoints() const { return this->Positions; }
  const SparseMatrix& GetStiffness() const { return this->Stiffness; }

private:
  SparseMatrix Stiffness;
  Points Positions;
  std::vector<Index> Rows; ///< every column when empty
  /// Per stored entry of Stiffness (column p, row q != p): the vector G_pq with
  /// g_p = sum_q G_pq (u_q - u_p).
  std::vector<Eigen::Vector3d> Weights;
  std::vector<double> Asymmetry; ///< a_p of step 2 per column

  Index Count() const;
  Eigen::Vector3d GradientAt(Index p, const Eigen::VectorXd& u) const;
  Index Row(Index r) const { return this->Rows.empty() ? r : this->Rows[r]; }
};

/// The asymmetry from which step 2 takes the fit of log u alone: between the regular stencils' and
/// the random ones' (0 on a grid's interior; README, Applications: geodesic distance, has the
/// percentiles on uniform and random spheres).
constexpr double AsymmetricStencil = 0.1;

/// The ring of step 5 of the file comment, in multiples of sqrt(t): beyond 3 sqrt(t) the heat
/// step's rounding of the distance at the source has settled to a constant (to a small fraction of
/// h: README, Applications: geodesic distance), and up to 6 sqrt(t) the chord is the geodesic
/// distance to O(r^3 K) (K the Gauss curvature), far below h.
constexpr double RingInner = 3.0;
constexpr double RingOuter = 6.0;

/// Sums over a set of points of phi_q - |q - s(q)|, s(q) the source nearest q (step 5).
struct SourceRing
{
  double Sum = 0.0;
  double Count = 0.0;
  /// The mean deviation, or `fallback` (the smallest phi) when the ring holds no point.
  double Shift(double fallback) const { return this->Count > 0.0 ? this->Sum / this->Count : fallback; }
};

/// The sums of SourceRing over the `rows` (every point when empty) q with inner <= |q - s(q)| <=
/// outer and phi_q <= lowest + |q - s(q)| + slack (`lowest` the smallest phi): a point whose
/// distance exceeds the chord by more than the slack is not on the source's own sheet (the other
/// face of a thin part, across a gap), where the chord is no geodesic. Sums of disjoint sets of
/// rows (a rank's owned points) add up to those of their union.
SourceRing RingDeviation(const Points& points, const Eigen::VectorXd& phi, const Points& sources,
  double inner, double outer, double lowest, double slack, const std::vector<Index>& rows);

/// The eps of step 4 over the rows of `c`'s processes (`rows` among the points of `flux`'s
/// stiffness, nullptr for all of them; `area` per point): 1e-10 times the mean S_pp / A_p.
/// Collective.
double PoissonShift(const Collective& c, const HeatFlux& flux, const std::vector<double>& area,
  const std::vector<Index>* rows);

/// Steps 1-5 of the file comment on one process's rows (lboCollective.h): `rows` its rows among
/// the piece's points (nullptr: every point, serially; a process may have none), `flux`
/// prepared with them on the piece, `area` per piece point, `delta` the sources' indicator at
/// the rows, `sources` this process's source points (every process's count), `heat` and
/// `poisson` the solvers of A + t S and S + PoissonShift A on the rows (each factorized here,
/// then released: a distributed back-end may hold one at a time). `distance` at the rows, not
/// yet 0 at the sources. Every failure is agreed by all processes before the next collective
/// step. Collective: every process calls it, with or without rows.
Status HeatDistance(const Collective& c, const HeatFlux& flux, const std::vector<double>& area,
  const std::vector<Index>* rows, double t, const Eigen::VectorXd& delta, const Points& sources,
  ShiftedSolver& heat, ShiftedSolver& poisson, Eigen::VectorXd& distance);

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
  std::vector<double> Area;
  // Factorized in Prepare; HeatDistance's Factor of the same shifts keeps them (lboSolve.h).
  std::unique_ptr<ShiftedSpdSolver> Heat;
  std::unique_ptr<ShiftedSpdSolver> Poisson;
  double HeatTime = 0.0;
  bool Prepared = false;
};
}

#endif
