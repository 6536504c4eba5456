// SPDX-License-Identifier: BSD-3-Clause
#include "lboGeodesic.h"

#include "lboNeighbors.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lbo
{
Index HeatFlux::Count() const
{
  return this->Rows.empty() ? this->Stiffness.cols() : static_cast<Index>(this->Rows.size());
}

void HeatFlux::Prepare(const Points& points, const Normals& normals,
  const SparseMatrix& stiffness, const std::vector<Index>& rows)
{
  this->Stiffness = stiffness;
  this->Positions = points;
  this->Rows = rows;
  this->Weights.assign(static_cast<std::size_t>(stiffness.nonZeros()), Eigen::Vector3d::Zero());
  this->Asymmetry.assign(static_cast<std::size_t>(stiffness.cols()), 0.0);
  for (Index r = 0; r < this->Count(); ++r)
  {
    const Index p = this->Row(r);
    const Eigen::Vector3d normal = normals.col(p);
    const Eigen::Matrix3d projection = Eigen::Matrix3d::Identity() - normal * normal.transpose();
    Eigen::Matrix3d moments = normal * normal.transpose(); // keeps the normal direction out
    for (SparseMatrix::InnerIterator it(stiffness, p); it; ++it)
    {
      if (it.row() != p)
      {
        const Eigen::Vector3d e = projection * (points.col(it.row()) - points.col(p));
        moments += -it.value() * e * e.transpose();
      }
    }
    Eigen::Vector3d odd = Eigen::Vector3d::Zero();
    double cubes = 0.0;
    for (SparseMatrix::InnerIterator it(stiffness, p); it; ++it)
    {
      if (it.row() != p)
      {
        const Eigen::Vector3d e = projection * (points.col(it.row()) - points.col(p));
        odd += -it.value() * e.squaredNorm() * e;
        cubes += -it.value() * std::pow(e.norm(), 3);
      }
    }
    this->Asymmetry[static_cast<std::size_t>(p)] = cubes > 0.0 ? odd.norm() / cubes : 0.0;
    const Eigen::Matrix3d inverse = moments.inverse();
    if (!inverse.allFinite())
    {
      continue; // no neighbours spread in the plane: the gradient stays 0 here
    }
    for (SparseMatrix::InnerIterator it(stiffness, p); it; ++it)
    {
      if (it.row() != p)
      {
        const Eigen::Vector3d e = projection * (points.col(it.row()) - points.col(p));
        this->Weights[static_cast<std::size_t>(&it.valueRef() - stiffness.valuePtr())] =
          -it.value() * (inverse * e);
      }
    }
  }
}

Eigen::Vector3d HeatFlux::GradientAt(Index p, const Eigen::VectorXd& u) const
{
  const SparseMatrix& s = this->Stiffness;
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (SparseMatrix::InnerIterator it(s, p); it; ++it)
  {
    if (it.row() != p)
    {
      const std::size_t k = static_cast<std::size_t>(&it.valueRef() - s.valuePtr());
      g += this->Weights[k] * (u[it.row()] - u[p]);
    }
  }
  return g;
}

Eigen::Matrix3Xd HeatFlux::Gradient(const Eigen::VectorXd& u) const
{
  Eigen::Matrix3Xd g = Eigen::Matrix3Xd::Zero(3, this->Stiffness.cols());
  for (Index r = 0; r < this->Count(); ++r)
  {
    const Index p = this->Row(r);
    g.col(p) = this->GradientAt(p, u);
  }
  return g;
}

Eigen::Matrix3Xd HeatFlux::Field(const Eigen::VectorXd& u) const
{
  // The directions of the fits of log u and of u, mixed by the stencil's asymmetry (step 2);
  // where u underflowed to 0 in the stencil, log u is -inf there and the fit of u is taken.
  const Eigen::VectorXd v = u.array().log();
  Eigen::Matrix3Xd x = Eigen::Matrix3Xd::Zero(3, this->Stiffness.cols());
  for (Index r = 0; r < this->Count(); ++r)
  {
    const Index p = this->Row(r);
    Eigen::Vector3d g = this->GradientAt(p, v);
    const Eigen::Vector3d gu = this->GradientAt(p, u);
    const double alpha = std::min(1.0, this->Asymmetry[static_cast<std::size_t>(p)] / AsymmetricStencil);
    if (!g.allFinite())
    {
      g = gu;
    }
    else if (gu.norm() > 0.0 && g.norm() > 0.0)
    {
      g = alpha * g.normalized() + (1.0 - alpha) * gu.normalized();
    }
    const double length = g.norm();
    if (length > 0.0 && std::isfinite(length))
    {
      x.col(p) = -g / length;
    }
  }
  return x;
}

Eigen::VectorXd HeatFlux::Divergence(const Eigen::Matrix3Xd& x) const
{
  const SparseMatrix& s = this->Stiffness;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(s.cols());
  for (Index r = 0; r < this->Count(); ++r)
  {
    const Index p = this->Row(r);
    for (SparseMatrix::InnerIterator it(s, p); it; ++it)
    {
      const Index q = it.row();
      if (q != p)
      {
        b[p] -= -it.value() * 0.5 *
                (x.col(p) + x.col(q)).dot(this->Positions.col(q) - this->Positions.col(p));
      }
    }
  }
  return b;
}

SourceRing RingDeviation(const Points& points, const Eigen::VectorXd& phi, const Points& sources,
  double inner, double outer, double lowest, double slack, const std::vector<Index>& rows)
{
  SourceRing ring;
  if (sources.cols() == 0)
  {
    return ring;
  }
  const NeighborSearch search(sources);
  std::vector<Index> ids;
  std::vector<double> dist2;
  const Index count = rows.empty() ? points.cols() : static_cast<Index>(rows.size());
  for (Index r = 0; r < count; ++r)
  {
    const Index q = rows.empty() ? r : rows[static_cast<std::size_t>(r)];
    if (!(phi[q] <= lowest + outer + slack))
    {
      continue; // farther than the ring
    }
    search.Nearest(points.col(q), 1, ids, dist2);
    const double d = std::sqrt(dist2[0]);
    if (d >= inner && d <= outer && phi[q] <= lowest + d + slack)
    {
      ring.Sum += phi[q] - d;
      ring.Count += 1.0;
    }
  }
  return ring;
}

double PoissonShift(const Collective& c, const HeatFlux& flux, const std::vector<double>& area,
  const std::vector<Index>* rows)
{
  const SparseMatrix& stiffness = flux.GetStiffness();
  const Index count = rows ? static_cast<Index>(rows->size()) : stiffness.cols();
  double scale = 0.0;
  for (Index r = 0; r < count; ++r)
  {
    const Index p = rows ? (*rows)[static_cast<std::size_t>(r)] : r;
    scale += stiffness.coeff(p, p) / area[static_cast<std::size_t>(p)];
  }
  const Eigen::MatrixXd sums = c.Sum(Eigen::RowVector2d(scale, static_cast<double>(count)));
  return 1e-10 * (sums(0, 0) / sums(0, 1));
}

Status HeatDistance(const Collective& c, const HeatFlux& flux, const std::vector<double>& area,
  const std::vector<Index>* rows, double t, const Eigen::VectorXd& delta, const Points& sources,
  ShiftedSolver& heat, ShiftedSolver& poisson, Eigen::VectorXd& distance)
{
  const Index pieceSize = flux.GetStiffness().cols();
  const Index count = rows ? static_cast<Index>(rows->size()) : pieceSize;
  auto row = [&](Index r) { return rows ? (*rows)[static_cast<std::size_t>(r)] : r; };
  // 1. Heat: (A + t S) u = delta.
  Status status = c.Agree("factorization", heat.Factor(1.0, t));
  if (!status.Ok)
  {
    return status;
  }
  Eigen::MatrixXd u;
  status = c.Agree("solve", heat.Solve(delta, u));
  heat.Release();
  if (!status.Ok)
  {
    return status;
  }
  // 2-3. The normalised gradient at the rows, from u at their neighbours, and -A div X there,
  // from X at their neighbours.
  // (A process without rows, e.g. a rank whose piece is empty, takes part in the exchanges only.)
  const Eigen::MatrixXd uPiece = c.RowsToPiece(u);
  const Eigen::Matrix3Xd x =
    count > 0 ? flux.Field(uPiece.col(0)) : Eigen::Matrix3Xd::Zero(3, pieceSize);
  Eigen::MatrixXd xRows(count, 3);
  for (Index r = 0; r < count; ++r)
  {
    xRows.row(r) = x.col(row(r)).transpose();
  }
  const Eigen::VectorXd divergence = flux.Divergence(c.RowsToPiece(xRows).transpose());
  Eigen::VectorXd b(count);
  for (Index r = 0; r < count; ++r)
  {
    b[r] = divergence[row(r)];
  }
  // 4. Poisson: (S + eps A) phi = -A div X.
  status = c.Agree("factorization", poisson.Factor(PoissonShift(c, flux, area, rows), 1.0));
  if (!status.Ok)
  {
    return status;
  }
  Eigen::MatrixXd phi;
  status = poisson.Solve(b, phi);
  poisson.Release();
  if (status.Ok && !phi.allFinite())
  {
    status = Status::Failure("the Poisson solve gave non-finite values");
  }
  status = c.Agree("solve", status);
  if (!status.Ok)
  {
    return status;
  }
  // 5. The shift by the ring around every process's sources, its sums over every process's rows.
  const double lowest =
    c.Min(phi.size() > 0 ? phi.minCoeff() : std::numeric_limits<double>::max());
  Eigen::VectorXd phiPiece =
    Eigen::VectorXd::Constant(pieceSize, std::numeric_limits<double>::max());
  for (Index r = 0; r < count; ++r)
  {
    phiPiece[row(r)] = phi(r, 0);
  }
  const double root = std::sqrt(t);
  SourceRing ring = RingDeviation(flux.GetPoints(), phiPiece, c.Gather(sources),
    RingInner * root, RingOuter * root, lowest, root, rows ? *rows : std::vector<Index>());
  const Eigen::MatrixXd sums = c.Sum(Eigen::RowVector2d(ring.Sum, ring.Count));
  ring.Sum = sums(0, 0);
  ring.Count = sums(0, 1);
  distance = (phi.col(0).array() - ring.Shift(lowest)).cwiseMax(0.0);
  return Status::Success();
}

Status HeatGeodesics::Prepare(const Points& points, const Normals& normals,
  const SparseMatrix& stiffness, const std::vector<double>& area, double t)
{
  this->Prepared = false;
  const Index n = stiffness.rows();
  if (points.cols() != n || normals.cols() != n || static_cast<Index>(area.size()) != n ||
    !(t > 0.0))
  {
    return Status::Failure("the heat method needs one point, normal and area per row of the "
                           "operator and a time t > 0");
  }
  this->Size = n;
  this->HeatTime = t;
  this->Flux.Prepare(points, normals, stiffness);
  this->Area = area;
  // The points order both factorizations; both are kept for every Distance (same shifts).
  const SparseMatrix& s = this->Flux.GetStiffness();
  this->Heat.reset(new ShiftedSpdSolver(s, this->Area, &this->Flux.GetPoints()));
  this->Poisson.reset(new ShiftedSpdSolver(s, this->Area, &this->Flux.GetPoints()));
  Status status = this->Heat->Factor(1.0, t);
  if (!status.Ok)
  {
    return status;
  }
  status = this->Poisson->Factor(PoissonShift(Collective(), this->Flux, this->Area, nullptr), 1.0);
  if (!status.Ok)
  {
    return status;
  }
  this->Prepared = true;
  return Status::Success();
}

Eigen::Matrix3Xd HeatGeodesics::Gradient(const Eigen::VectorXd& u) const
{
  return this->Flux.Gradient(u);
}

namespace
{
// Serially the factorizations of Prepare are kept for the next call (no Release).
class Kept : public ShiftedSolver
{
public:
  explicit Kept(ShiftedSolver& solver)
    : Solver(solver)
  {
  }
  Status Factor(double a, double b) override { return this->Solver.Factor(a, b); }
  Status Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) override
  {
    return this->Solver.Solve(rhs, x);
  }

private:
  ShiftedSolver& Solver;
};
}

Status HeatGeodesics::Distance(const std::vector<Index>& sources, Eigen::VectorXd& distance) const
{
  const Index n = this->Size;
  if (!this->Prepared)
  {
    return Status::Failure("the heat method was not prepared");
  }
  if (sources.empty())
  {
    return Status::Failure("there is no source point");
  }
  Eigen::VectorXd delta = Eigen::VectorXd::Zero(n);
  Points at(3, static_cast<Index>(sources.size()));
  for (std::size_t k = 0; k < sources.size(); ++k)
  {
    const Index s = sources[k];
    if (s < 0 || s >= n)
    {
      return Status::Failure("a source index is out of range");
    }
    delta[s] = 1.0;
    at.col(static_cast<Index>(k)) = this->Flux.GetPoints().col(s);
  }
  Kept heat(*this->Heat), poisson(*this->Poisson);
  const Status status = HeatDistance(Collective(), this->Flux, this->Area, nullptr,
    this->HeatTime, delta, at, heat, poisson, distance);
  if (!status.Ok)
  {
    return status;
  }
  for (const Index source : sources)
  {
    distance[source] = 0.0; // the ring's shift leaves the sources near, not at, zero
  }
  return Status::Success();
}
}
