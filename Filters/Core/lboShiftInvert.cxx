// SPDX-License-Identifier: BSD-3-Clause
#include "lboShiftInvert.h"

#include <chrono>
#include <cmath>

namespace lbo
{
namespace
{
// The sign convention over the processes: each vector's entry of largest magnitude (the lowest
// key among equal ones; serially the first) positive. Each process's best entry of every vector
// as a (magnitude, key, sign) column, gathered in process order.
void FixSigns(const Collective& across, const PencilRows& rows, Eigen::MatrixXd& vectors)
{
  const Index count = vectors.cols();
  Points mine(3, count);
  for (Index j = 0; j < count; ++j)
  {
    double best = -1.0, key = 0.0, sign = 1.0;
    for (Index r = 0; r < vectors.rows(); ++r)
    {
      const double a = std::abs(vectors(r, j));
      const double k = static_cast<double>(rows.Keys ? (*rows.Keys)[r] : rows.FirstRow + r);
      if (a > best || (a == best && k < key))
      {
        best = a;
        key = k;
        sign = vectors(r, j) < 0.0 ? -1.0 : 1.0;
      }
    }
    mine.col(j) << best, key, sign;
  }
  const Points all = across.Gather(mine);
  for (Index j = 0; j < count; ++j)
  {
    double best = -1.0, key = 0.0, sign = 1.0;
    for (Index q = j; q < all.cols(); q += count)
    {
      if (all(0, q) > best || (all(0, q) == best && all(1, q) < key))
      {
        best = all(0, q);
        key = all(1, q);
        sign = all(2, q);
      }
    }
    if (sign < 0.0)
    {
      vectors.col(j) = -vectors.col(j);
    }
  }
}
}

namespace shiftinvert
{
void Record(const FactorizationStatistics& analysis, EigenStatistics& stats)
{
  stats.AnalysisSeconds += analysis.AnalysisSeconds;
  stats.Ordering = analysis.Ordering;
  if (stats.FactorEntries == 0.0)
  {
    stats.FactorEntries = analysis.FactorEntries; // the Cholesky factor's (the first)
    stats.FactorFlops = analysis.FactorFlops;
  }
}

Status Solve(const Collective& across, ShiftInverse& inverse, const PencilRows& rows,
  double sigma, const DisjointBasis& z, Index want, Index maxBasis, const Eigen::MatrixXd* locked,
  const EigenOptions& options, const std::function<void(double)>& progress,
  Eigen::VectorXd& values, Eigen::MatrixXd& vectors, EigenStatistics& stats)
{
  const auto t1 = std::chrono::steady_clock::now();
  double solveSeconds = 0.0;
  Status applied; // the first failed application (a distributed solve's error)
  const BlockOperator apply = [&](const Eigen::MatrixXd& in, Eigen::MatrixXd& out)
  {
    if (applied.Ok)
    {
      const auto ts = std::chrono::steady_clock::now();
      applied = inverse.Apply(in, out);
      solveSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
    }
  };
  BlockKrylovOptions o;
  o.NumberOfEigenpairs = want;
  o.BlockSize = options.BlockSize;
  o.MaxBasis = maxBasis;
  o.Deflated = z.Count + (locked ? locked->cols() : 0);
  o.Tolerance = options.Tolerance;
  o.MaxRestarts = options.MaxIterations;
  o.Abort = [&]() { return !applied.Ok || (options.Abort && options.Abort()); };
  o.Schedule = options.Schedule;
  o.Progress = progress;
  o.Indefinite = locked != nullptr;
  o.Locked = locked;
  if (across.Distributed())
  {
    o.Sum = [&across](double* data, Index count)
    {
      Eigen::Map<Eigen::MatrixXd> x(data, count, 1);
      x = across.Sum(x);
    };
    o.GlobalRows = rows.GlobalRows;
    o.FirstRow = rows.FirstRow;
  }
  BlockKrylovResult r = BlockKrylovSchur(apply, rows.Mass.size(), z, o);
  stats.IterationSeconds +=
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  stats.SolveSeconds += solveSeconds;
  stats.BasisReads += r.BasisReads;
  stats.Operations += r.Operations;
  stats.Restarts += r.Restarts;
  Status outcome = !applied.Ok ? applied : r.Outcome;
  if (applied.Ok && !r.Outcome.Ok && r.Outcome.Message != "cancelled")
  {
    outcome.Message += rows.Advice;
  }
  outcome = across.Agree("eigensolve", outcome);
  if (!outcome.Ok)
  {
    return outcome;
  }
  values = sigma + r.Values.array().inverse();
  vectors = std::move(r.Vectors);
  return Status::Success();
}

Status FactorAndSolve(const Collective& across, ShiftInverse& inverse, const PencilRows& rows,
  double sigma, const DisjointBasis& z, Index want, Index maxBasis, const EigenOptions& options,
  const std::function<void(double)>& progress, Eigen::VectorXd& values, Eigen::MatrixXd& vectors,
  EigenStatistics& stats)
{
  const auto t0 = std::chrono::steady_clock::now();
  const Status factored = across.Agree("factorization", inverse.Factor(sigma));
  if (!factored.Ok)
  {
    return factored;
  }
  stats.FactorizationSeconds +=
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Record(inverse.Analysis(), stats);
  ++stats.Factorizations;
  return Solve(across, inverse, rows, sigma, z, want, maxBasis, nullptr, options, progress,
    values, vectors, stats);
}

void Finish(const Collective& across, const PencilRows& rows, const Eigen::VectorXd& values,
  Eigen::MatrixXd& y, EigenResult& result)
{
  result.Values = values / rows.Unit;
  y.array().colwise() *= (rows.D / std::sqrt(rows.Unit)).array(); // in place: no N x nev copy
  result.Vectors.swap(y);
  FixSigns(across, rows, result.Vectors);
}
}

PencilRows::PencilRows(
  const Collective& across, const Eigen::VectorXd& mass, Index globalRows, Index firstRow)
  : GlobalRows(globalRows)
  , FirstRow(firstRow)
  , Mass(mass)
{
  // Serially mass.mean() itself: the same sum divided by the rows.
  const Eigen::MatrixXd total = across.Sum(Eigen::MatrixXd::Constant(1, 1, mass.sum()));
  this->Unit = total(0, 0) / static_cast<double>(globalRows);
  this->D = (mass / this->Unit).cwiseSqrt().cwiseInverse();
}

ScaledShiftedSolver::ScaledShiftedSolver(ShiftedSolver& solver, const PencilRows& rows)
  : Solver(solver)
  , Rows(rows)
  , Root((rows.Mass / rows.Unit).cwiseSqrt())
{
}

Status ScaledShiftedSolver::Factor(double sigma)
{
  return this->Solver.Factor(-sigma / this->Rows.Unit, 1.0);
}

Status ScaledShiftedSolver::Apply(const Eigen::MatrixXd& in, Eigen::MatrixXd& out)
{
  this->Rhs = this->Root.asDiagonal() * in;
  const Status solved = this->Solver.Solve(this->Rhs, out);
  out = this->Root.asDiagonal() * out;
  return solved;
}

EigenResult ShiftInvertEigenpairs(const Collective& across, ShiftInverse& inverse,
  const PencilRows& rows, const DisjointBasis& zeros, const EigenOptions& options)
{
  EigenResult result;
  const Index nev = options.NumberOfEigenpairs;
  const Index deflated = std::min(zeros.Count, nev);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(nev);
  Eigen::MatrixXd y(rows.Mass.size(), nev);
  if (deflated > 0)
  {
    y.leftCols(deflated) = zeros.Dense(deflated);
  }
  if (deflated < nev)
  {
    // Below the spectrum: -1 / sum of the scaled mass (the file comment).
    const double sigma = -1.0 / static_cast<double>(rows.GlobalRows);
    Eigen::VectorXd v;
    Eigen::MatrixXd x;
    result.Outcome = shiftinvert::FactorAndSolve(across, inverse, rows, sigma, zeros,
      nev - deflated, options.MaxBasis, options, options.Progress, v, x, result.Statistics);
    if (!result.Outcome.Ok)
    {
      return result;
    }
    values.tail(nev - deflated) = v;
    y.rightCols(nev - deflated) = x;
  }
  shiftinvert::Finish(across, rows, values, y, result);
  return result;
}
}
