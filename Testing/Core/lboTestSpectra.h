// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboTestSpectra.h
 * @brief The finite-volume operator of a test cloud (default settings, k = 20) and its smallest
 * eigenpairs, for the tests of what is built on them.
 */
#ifndef lboTestSpectra_h
#define lboTestSpectra_h

#include "lboCloud.h"
#include "lboEigensolver.h"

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
}
}

#endif
