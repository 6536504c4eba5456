// SPDX-License-Identifier: BSD-3-Clause
#include "lboSpectral.h"

#include "lboApply.h"
#include "lboSolve.h"

#include <algorithm>
#include <cmath>

namespace lbo
{
double SmoothStep(double lambda, double x0, double w)
{
  const double lo = x0 * (1.0 - w), hi = x0 * (1.0 + w);
  if (lambda <= lo)
  {
    return lambda < x0 || w > 0.0 ? 0.0 : 1.0;
  }
  if (lambda >= hi)
  {
    return 1.0;
  }
  const double s = std::sin(0.5 * M_PI * (lambda - lo) / (hi - lo));
  return s * s;
}

double Transfer(const TransferOptions& options, double lambda)
{
  const double w = options.TaperWidth;
  switch (options.Type)
  {
    case TransferType::LowPass:
      return 1.0 - SmoothStep(lambda, options.Cutoff, w);
    case TransferType::BandGain:
    {
      const double box = std::max(
        0.0, SmoothStep(lambda, options.BandLow, w) - SmoothStep(lambda, options.BandHigh, w));
      return 1.0 + (options.Gain - 1.0) * box;
    }
    case TransferType::Heat:
      return std::exp(-options.Time * std::max(0.0, lambda));
  }
  return 1.0;
}

double TransferBeyondBasis(const TransferOptions& options)
{
  return options.Type == TransferType::BandGain ? 1.0 : 0.0;
}

Eigen::MatrixXd SpectralFilter(const Eigen::MatrixXd& basis, const Eigen::VectorXd& values,
  const std::vector<double>& area, const Eigen::MatrixXd& f, const TransferOptions& options)
{
  return ApplyTransfer(basis, values, ProjectionCoefficients(basis, area, f), f, options);
}

Eigen::MatrixXd ApplyTransfer(const Eigen::MatrixXd& basis, const Eigen::VectorXd& values,
  const Eigen::MatrixXd& c, const Eigen::MatrixXd& f, const TransferOptions& options)
{
  Eigen::VectorXd gain(values.size());
  for (Index k = 0; k < values.size(); ++k)
  {
    gain[k] = Transfer(options, values[k]);
  }
  const double beyond = TransferBeyondBasis(options);
  // f' = beyond f + sum_k (T_k - beyond) c_k h_k
  Eigen::MatrixXd out = basis * ((gain.array() - beyond).matrix().asDiagonal() * c);
  if (beyond != 0.0)
  {
    out += beyond * f;
  }
  return out;
}

Status ImplicitHeatFlow(const SparseMatrix& stiffness, const std::vector<double>& area,
  double time, int steps, Eigen::MatrixXd& f, const Points* coordinates)
{
  if (steps < 1 || !(time >= 0.0))
  {
    return Status::Failure("the heat flow needs a time >= 0 and at least one step");
  }
  if (time == 0.0)
  {
    return Status::Success();
  }
  ShiftedSpdSolver solver(stiffness, area, coordinates);
  const Eigen::Map<const Eigen::VectorXd> a(area.data(), static_cast<Index>(area.size()));
  return ImplicitHeatFlow(Collective(), solver, a, time, steps, f);
}

Status ImplicitHeatFlow(const Collective& c, ShiftedSolver& solver, const Eigen::VectorXd& area,
  double time, int steps, Eigen::MatrixXd& f, const std::function<void(double)>& progress)
{
  Status status = c.Agree("factorization", solver.Factor(1.0, time / static_cast<double>(steps)));
  if (!status.Ok)
  {
    return status;
  }
  for (int s = 0; status.Ok && s < steps; ++s)
  {
    const Eigen::MatrixXd rhs = area.asDiagonal() * f;
    status = solver.Solve(rhs, f);
    if (progress)
    {
      progress(static_cast<double>(s + 1) / steps);
    }
  }
  solver.Release();
  return c.Agree("solve", status);
}
}
