// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboTestCorrespondence.h
 * @brief Test cases of the correspondence (lboCorrespondence.h): samples with their ground-truth
 * positions, the eigenbasis of a cloud, and the error of a map in units of sqrt(source area).
 */
#ifndef lboTestCorrespondence_h
#define lboTestCorrespondence_h

#include "lboCorrespondence.h"
#include "lboTestSpectra.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace lbo
{
namespace correspondence
{
/// A cloud and, for every point, where it truly is in the frame where the errors are measured
/// (the source's frame, or the flat plane of a bent shape).
struct Sample
{
  Points P;
  Points Truth;
};

/// n i.i.d. uniform points of a planar region without mirror symmetry: x in [0, 2], a straight
/// bottom edge y = 0, a curved top edge y = 0.7 + 0.25 x + 0.12 sin(2.5 x), an off-centre hole of
/// radius 0.18 at (1.35, 0.45); rolled (isometrically) onto a cylinder of curvature `kappa`
/// (0: flat): (x, y) -> (sin(kappa x) / kappa, (1 - cos(kappa x)) / kappa, y). Truth: (x, y, 0).
inline Sample PlanarRegion(Index n, unsigned seed, double kappa)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 2.0), uy(0.0, 1.5);
  Sample s;
  s.P.resize(3, n);
  s.Truth.resize(3, n);
  for (Index i = 0; i < n;)
  {
    const double x = ux(rng), y = uy(rng);
    const double hx = x - 1.35, hy = y - 0.45;
    if (y > 0.7 + 0.25 * x + 0.12 * std::sin(2.5 * x) || hx * hx + hy * hy < 0.18 * 0.18)
    {
      continue;
    }
    s.Truth.col(i) = Eigen::Vector3d(x, y, 0.0);
    s.P.col(i) = kappa > 0.0
      ? Eigen::Vector3d(std::sin(kappa * x) / kappa, (1.0 - std::cos(kappa * x)) / kappa, y)
      : Eigen::Vector3d(x, y, 0.0);
    ++i;
  }
  return s;
}

/// An eigenbasis (the finite-volume operator at its defaults, m pairs) in the form the
/// correspondence takes.
struct Spectrum
{
  Eigen::MatrixXd Basis;
  Eigen::VectorXd Values;
  std::vector<double> Area;
};

inline Spectrum Eigenbasis(const Points& p, Index m)
{
  shapes::FiniteVolumeSpectrum s = shapes::FiniteVolumeEigenpairs(p, m);
  return { std::move(s.Pairs.Vectors), std::move(s.Pairs.Values), std::move(s.Cell.Area) };
}

struct Outcome
{
  CorrespondenceResult Result;
  double Mean = 0.0;         ///< mean error / sqrt(source area)
  double Percentile95 = 0.0; ///< 95 % of the points are within this
};

/// The errors of a map, |truth_s(x) - truth_t(map(x))| / sqrt(source area).
inline void Measure(const Sample& source, const Sample& target, double area, Outcome& o)
{
  const std::vector<Index>& map = o.Result.Map;
  std::vector<double> e(map.size());
  for (std::size_t i = 0; i < map.size(); ++i)
  {
    e[i] = (source.Truth.col(static_cast<Index>(i)) - target.Truth.col(map[i])).norm() /
      std::sqrt(area);
  }
  if (e.empty())
  {
    return;
  }
  o.Mean = std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(e.size());
  std::sort(e.begin(), e.end());
  o.Percentile95 = e[static_cast<std::size_t>(0.95 * static_cast<double>(e.size() - 1))];
}

/// Both eigenbases (m pairs), the correspondence, its errors.
inline Outcome Match(
  const Sample& source, const Sample& target, Index m, const CorrespondenceOptions& options)
{
  const Spectrum a = Eigenbasis(source.P, m), b = Eigenbasis(target.P, m);
  Outcome o;
  o.Result = ComputeCorrespondence(SpectralShape{ a.Basis, a.Values, a.Area, source.P },
    SpectralShape{ b.Basis, b.Values, b.Area, target.P }, options);
  Measure(source, target, std::accumulate(a.Area.begin(), a.Area.end(), 0.0), o);
  return o;
}
}
}

#endif
