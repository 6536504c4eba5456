// SPDX-License-Identifier: BSD-3-Clause
#include "lboSignatures.h"

#include <algorithm>
#include <cmath>

namespace lbo
{
Index FirstNonConstantMode(const Eigen::VectorXd& values)
{
  const Index m = values.size();
  if (m == 0)
  {
    return 0;
  }
  const double floor = 1e-8 * values[m - 1];
  Index k = 0;
  while (k < m && !(values[k] > floor))
  {
    ++k;
  }
  return k;
}

namespace
{
// count points spaced evenly from a to b (their midpoint for count 1).
Eigen::VectorXd Spaced(double a, double b, Index count)
{
  if (count == 1)
  {
    return Eigen::VectorXd::Constant(1, 0.5 * (a + b));
  }
  return Eigen::VectorXd::LinSpaced(count, a, b);
}
}

Eigen::VectorXd LogSpaced(double lo, double hi, Index count)
{
  return Spaced(std::log(lo), std::log(hi), count).array().exp();
}

Eigen::VectorXd DefaultHeatTimes(const Eigen::VectorXd& values, Index count)
{
  const Index first = FirstNonConstantMode(values);
  if (first >= values.size() || count < 1)
  {
    return {};
  }
  const double c = 4.0 * std::log(10.0);
  return LogSpaced(c / values[values.size() - 1], c / values[first], count);
}

Eigen::MatrixXd HeatKernelSignature(
  const Eigen::MatrixXd& basis, const Eigen::VectorXd& values, const Eigen::VectorXd& times)
{
  const Eigen::MatrixXd squares = basis.array().square();
  Eigen::MatrixXd weights(values.size(), times.size());
  for (Index j = 0; j < times.size(); ++j)
  {
    weights.col(j) = (-times[j] * values.cwiseMax(0.0)).array().exp();
  }
  return squares * weights;
}

Eigen::VectorXd DefaultWaveEnergies(const Eigen::VectorXd& values, Index count, double& sigma)
{
  const Index first = FirstNonConstantMode(values);
  sigma = 0.0;
  if (values.size() - first < 2 || count < 1)
  {
    return {};
  }
  const double lo = std::log(values[first]), hi = std::log(values[values.size() - 1]);
  sigma = 7.0 * (hi - lo) / static_cast<double>(count);
  // Aubry et al. keep 2 sigma from both ends; with few energies (sigma > range / 4) the window
  // would be empty, and the energies span the range instead.
  const double margin = std::min(2.0 * sigma, 0.25 * (hi - lo));
  return Spaced(lo + margin, hi - margin, count);
}

Eigen::MatrixXd WaveKernelSignature(const Eigen::MatrixXd& basis, const Eigen::VectorXd& values,
  const Eigen::VectorXd& energies, double sigma)
{
  const Index first = FirstNonConstantMode(values);
  const Index m = values.size() - first;
  const Eigen::MatrixXd squares = basis.rightCols(m).array().square();
  Eigen::MatrixXd weights(m, energies.size());
  for (Index j = 0; j < energies.size(); ++j)
  {
    for (Index k = 0; k < m; ++k)
    {
      const double d = energies[j] - std::log(values[first + k]);
      weights(k, j) = std::exp(-d * d / (2.0 * sigma * sigma));
    }
    const double sum = weights.col(j).sum();
    weights.col(j) /= sum > 0.0 ? sum : 1.0;
  }
  return squares * weights;
}

Eigen::MatrixXd GlobalPointSignature(
  const Eigen::MatrixXd& basis, const Eigen::VectorXd& values, Index count)
{
  const Index first = FirstNonConstantMode(values);
  const Index c = std::max<Index>(0, std::min(count, values.size() - first));
  return basis.middleCols(first, c) *
    values.segment(first, c).cwiseSqrt().cwiseInverse().asDiagonal();
}
}
