// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboTestSpectra.h
 * @brief The finite-volume operator of a test cloud (default settings, k = 20) and its smallest
 * eigenpairs, for the tests of what is built on them; the spectra of the unit disk and hemisphere
 * with their rims (RandomCapWithRim) under either boundary condition, for Core.Boundary and the
 * boundary report, with their analytic values.
 */
#ifndef lboTestSpectra_h
#define lboTestSpectra_h

#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lbo
{
namespace shapes
{
struct FiniteVolumeSpectrum
{
  Normals Normal;
  Cells Cell;
  SparseMatrix Stiffness;
  EigenResult Pairs; ///< empty when no eigenpairs were asked for
  double Spacing = 0.0; ///< the median local spacing
};

/// The operator of `p` and, for m > 0, its m smallest eigenpairs.
inline FiniteVolumeSpectrum FiniteVolumeEigenpairs(const Points& p, Index m)
{
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true;
  FiniteVolumeSpectrum s;
  s.Normal = cloud.ComputeNormals();
  s.Cell = cloud.ComputeCells(s.Normal, options);
  s.Stiffness = cloud.FiniteVolumeStiffness(s.Cell);
  s.Spacing = Median(cloud.GetSpacing());
  if (m > 0)
  {
    EigenOptions eigen;
    eigen.NumberOfEigenpairs = m;
    s.Pairs = SmallestEigenpairs(
      s.Stiffness, Eigen::Map<const Eigen::VectorXd>(s.Cell.Area.data(), p.cols()), eigen);
  }
  return s;
}
/// The spectrum of RandomCapWithRim(n, hemisphere, seed 7) under Neumann or Dirichlet (the rim
/// and whatever else the cells flag as boundary held at 0), either operator (default settings).
struct CapSpectrum
{
  EigenResult Pairs;
  std::vector<unsigned char> Boundary;
  Index Rim = 0;
  Index Flagged = 0; ///< boundary points off the rim
};

inline CapSpectrum CapEigenpairs(Index n, bool hemisphere, bool dirichlet, Index pairs,
  bool heatKernel = false, Index pairsPerSlice = 0)
{
  CapSpectrum c;
  const Points p = RandomCapWithRim(n, hemisphere, 7, &c.Rim);
  const Cloud cloud(p, 20);
  CellOptions cells;
  cells.Couplings = !heatKernel;
  const Normals normals = cloud.ComputeNormals();
  const Cells cell = cloud.ComputeCells(normals, cells);
  const SparseMatrix s = heatKernel ? cloud.HeatKernelStiffness(cell.Area, {}, &normals)
                                    : cloud.FiniteVolumeStiffness(cell);
  c.Boundary = cell.Boundary;
  for (Index i = 0; i < n; ++i)
  {
    c.Flagged += c.Boundary[i] ? 1 : 0;
  }
  EigenOptions options;
  options.NumberOfEigenpairs = pairs;
  options.Coordinates = &p;
  options.PairsPerSlice = pairsPerSlice;
  options.Dirichlet = dirichlet ? &c.Boundary : nullptr;
  c.Pairs =
    SmallestEigenpairs(s, Eigen::Map<const Eigen::VectorXd>(cell.Area.data(), p.cols()), options);
  return c;
}

/// The first ten eigenvalues of the unit disk (squared zeros of J_m; of J_m' for Neumann, beyond
/// the zero), each in its multiplicity, and of the unit hemisphere, l (l + 1) with l + m odd
/// (Dirichlet, multiplicity l) or even (Neumann, multiplicity l + 1, beyond the zero).
constexpr double DiskDirichlet[10] = { 5.783186, 14.681971, 14.681971, 26.374616, 26.374616,
  30.471262, 40.706466, 40.706466, 49.218456, 49.218456 };
constexpr double DiskNeumann[10] = { 3.389957, 3.389957, 9.328363, 9.328363, 14.681971, 17.649989,
  17.649989, 28.276371, 28.276371, 28.424282 };
constexpr double HemisphereDirichlet[10] = { 2, 6, 6, 12, 12, 12, 20, 20, 20, 20 };
constexpr double HemisphereNeumann[10] = { 2, 2, 6, 6, 6, 12, 12, 12, 12, 20 };

/// The largest relative error of values[first ..] against the ten exact values, printed with
/// each value and its error after `name`.
inline double LargestCapError(
  const char* name, const Eigen::VectorXd& values, Index first, const double (&exact)[10])
{
  double largest = 0.0;
  std::printf("%s:", name);
  for (Index k = 0; k < 10; ++k)
  {
    const double e = values[first + k] / exact[k] - 1.0;
    std::printf(" %.3f (%+.2f%%)", values[first + k], 100.0 * e);
    largest = std::max(largest, std::abs(e));
  }
  std::printf("  largest %.2f%%\n", 100.0 * largest);
  return largest;
}
}
}

#endif
