// SPDX-License-Identifier: BSD-3-Clause
// Randomized property test with fixed seeds: random clouds (spheres, plane patches, tori at random
// sizes, positions and noise levels, with random duplicates and outliers) and random parameters
// within their documented ranges, through the whole core pipeline as the filters run it
// (MergedCloud, normals, cells with degenerate points detached, both operators, eigenpairs).
// The invariants: finite outputs, unit normals, non-negative areas (positive on the distinct
// points), a symmetric S with S 1 = 0, ascending eigenvalues >= -tolerance, A-orthonormal
// eigenvectors, on the distinct points and on the input points.
#include "lboEigensolver.h"
#include "lboMerge.h"
#include "lboTestShapes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>
#include <sstream>

using namespace lbo;

namespace
{
struct Case
{
  Points Input;
  Index Neighbors = 20;
  CellOptions Cells;
  bool HeatKernel = false;
  HeatKernelOptions Kernel;
  Index Pairs = 10;
  std::string Description;
};

double LogUniform(std::mt19937_64& rng, double low, double high)
{
  return std::exp(std::uniform_real_distribution<double>(std::log(low), std::log(high))(rng));
}

// A random cloud and random parameters. Parameter ranges are the documented ones, narrowed where
// the cost grows without adding cases (the cell radius factor and the kernel width multiply the
// neighbourhood sizes): NumberOfNeighbors 3-60 (documented 3-1000), RadiusFactor 1-20,
// KernelWidthFactor 0.1-4 (0.1-100), KernelSupport 1-16 (1-50), eigenpairs 1-40.
Case MakeCase(unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss;
  Case c;
  const Index n = static_cast<Index>(200 + u(rng) * 2800);
  const int shape = static_cast<int>(u(rng) * 3);
  Points p(3, n);
  double spacing = 0.0;
  if (shape == 0)
  {
    p = shapes::RandomSphere(n, seed + 1000);
    spacing = std::sqrt(4.0 * M_PI / static_cast<double>(n));
  }
  else if (shape == 1)
  {
    const double a = 0.5 + u(rng), b = 0.5 + u(rng);
    for (Index i = 0; i < n; ++i)
    {
      p.col(i) = Eigen::Vector3d(a * u(rng), b * u(rng), 0.0);
    }
    spacing = std::sqrt(a * b / static_cast<double>(n));
  }
  else
  {
    for (Index i = 0; i < n; ++i)
    {
      const double s = 2.0 * M_PI * u(rng), t = 2.0 * M_PI * u(rng);
      p.col(i) = Eigen::Vector3d((1.0 + 0.4 * std::cos(t)) * std::cos(s),
        (1.0 + 0.4 * std::cos(t)) * std::sin(s), 0.4 * std::sin(t));
    }
    spacing = std::sqrt(4.0 * M_PI * M_PI * 0.4 / static_cast<double>(n));
  }
  // Noise: none, or up to half a spacing in every direction.
  const double noise = u(rng) < 0.3 ? 0.0 : LogUniform(rng, 1e-3, 0.5) * spacing;
  for (Index i = 0; i < n; ++i)
  {
    p.col(i) += noise * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  }
  // Some exact and near duplicates, and a few far outliers.
  const Index copies = u(rng) < 0.4 ? static_cast<Index>(u(rng) * 0.1 * n) : 0;
  const Index outliers = u(rng) < 0.3 ? 1 + static_cast<Index>(u(rng) * 5) : 0;
  Points q(3, n + copies + outliers);
  q.leftCols(n) = p;
  for (Index i = 0; i < copies; ++i)
  {
    const Index j = static_cast<Index>(u(rng) * n);
    q.col(n + i) = p.col(j) + (u(rng) < 0.5 ? 0.0 : 1e-9 * spacing) * Eigen::Vector3d::UnitX();
  }
  for (Index i = 0; i < outliers; ++i)
  {
    q.col(n + copies + i) = 4.0 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
  }
  // A random size, orientation and position.
  const double scale = LogUniform(rng, 1e-4, 1e4);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(
    2.0 * M_PI * u(rng), Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized())
                              .toRotationMatrix();
  const Eigen::Vector3d offset =
    scale * LogUniform(rng, 1e-3, 1e4) * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  c.Input = (scale * r * q).colwise() + offset;

  c.Neighbors = static_cast<Index>(3 + u(rng) * 57);
  c.Cells.Method = u(rng) < 0.5 ? AreaMethod::AVD : AreaMethod::PBMH;
  c.Cells.RadiusFactor = LogUniform(rng, 1.0, 20.0);
  c.Cells.Couplings = true;
  c.HeatKernel = u(rng) < 0.4;
  c.Kernel.KernelWidthFactor = LogUniform(rng, 0.1, 4.0);
  c.Kernel.KernelSupport = LogUniform(rng, 1.0, 16.0);
  c.Pairs = 1 + static_cast<Index>(u(rng) * 40);
  c.Kernel.AdaptiveWidth = u(rng) < 0.5;
  c.Kernel.NormalizeKernel = u(rng) < 0.5;
  c.Kernel.CreaseAwareDistance = u(rng) < 0.5;
  std::ostringstream text;
  text << "seed " << seed << ": shape " << shape << ", " << c.Input.cols() << " points (" << copies
       << " copies, " << outliers << " outliers), noise " << noise / spacing << " h, scale "
       << scale << ", k " << c.Neighbors << ", "
       << (c.Cells.Method == AreaMethod::AVD ? "AVD" : "PBMH") << ", radius factor "
       << c.Cells.RadiusFactor << ", " << (c.HeatKernel ? "heat kernel" : "finite volume")
       << " (width factor " << c.Kernel.KernelWidthFactor << ", support " << c.Kernel.KernelSupport
       << ", adaptive " << c.Kernel.AdaptiveWidth << ", normalized " << c.Kernel.NormalizeKernel
       << ", crease-aware " << c.Kernel.CreaseAwareDistance << "), " << c.Pairs << " pairs";
  c.Description = text.str();
  return c;
}

void CheckCase(const Case& c)
{
  SCOPED_TRACE(c.Description);
  MergedCloud merged(c.Input, c.Neighbors);
  Normals normals;
  Cells cells;
  for (int pass = 0; pass < 4; ++pass)
  {
    normals = merged.GetCloud().ComputeNormals();
    cells = merged.GetCloud().ComputeCells(normals, c.Cells);
    const std::vector<Index> degenerate =
      DegenerateCells(cells.Area, merged.GetCloud().GetSpacing());
    if (degenerate.empty())
    {
      break;
    }
    ASSERT_TRUE(merged.DetachDegenerate(degenerate));
  }
  const Cloud& cloud = merged.GetCloud();
  const PointMap& map = merged.GetMap();
  const Index m = cloud.Size();

  // Normals: finite and unit (Eigen's eigenvectors are normalised: 1e-12).
  ASSERT_TRUE(normals.allFinite());
  EXPECT_LT((normals.colwise().norm().array() - 1.0).abs().maxCoeff(), 1e-12);
  // Areas: positive on the distinct points, non-negative and summing to the same total on the
  // input points (the shares of each distinct point sum to 1: N eps relative).
  for (const double a : cells.Area)
  {
    ASSERT_TRUE(std::isfinite(a) && a > 0.0);
  }
  const std::vector<double> inputArea = ExpandArea(cells.Area, map);
  double total = 0.0, inputTotal = 0.0;
  for (const double a : cells.Area)
  {
    total += a;
  }
  for (const double a : inputArea)
  {
    ASSERT_GE(a, 0.0);
    inputTotal += a;
  }
  EXPECT_NEAR(inputTotal, total, 1e-12 * total);

  const SparseMatrix s = c.HeatKernel ? cloud.HeatKernelStiffness(cells.Area, c.Kernel, &normals)
                                      : cloud.FiniteVolumeStiffness(cells);
  ASSERT_EQ(s.rows(), m);
  // S is symmetric by construction (both halves of a pair add the same numbers): exactly.
  const SparseMatrix transposed = s.transpose();
  EXPECT_EQ((s - transposed).norm(), 0.0);
  // S 1 = 0 up to the round-off of each row's sum: eps times the row's absolute sum, times a
  // margin of 64 for the length of the sum.
  const Eigen::VectorXd rowSums = s * Eigen::VectorXd::Ones(m);
  const Eigen::VectorXd rowScale = s.cwiseAbs() * Eigen::VectorXd::Ones(m);
  ASSERT_TRUE(rowSums.allFinite());
  for (Index i = 0; i < m; ++i)
  {
    EXPECT_LE(std::abs(rowSums[i]), 64.0 * 2.2e-16 * rowScale[i]) << "row " << i;
  }

  EigenOptions options;
  options.NumberOfEigenpairs = std::min(c.Pairs, m);
  const Eigen::Map<const Eigen::VectorXd> mass(cells.Area.data(), m);
  const EigenResult r = SmallestEigenpairs(s, mass, options);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  ASSERT_TRUE(r.Values.allFinite() && r.Vectors.allFinite());
  // Eigenvalues: ascending and >= -tolerance. The error of the iterative solve is about its
  // tolerance 1e-10 times |lambda - sigma| (sigma = -1 / total area, lboEigensolver.h); that of a
  // dense one about N eps ||A^-1/2 S A^-1/2||, bounded by Gershgorin: max_i 2 S_ii / A_i.
  const double shift = 1.0 / total; // |sigma|
  double gershgorin = 0.0;
  for (Index i = 0; i < m; ++i)
  {
    gershgorin = std::max(gershgorin, 2.0 * s.coeff(i, i) / cells.Area[i]);
  }
  for (Index k = 0; k < r.Values.size(); ++k)
  {
    const double tolerance =
      1e-9 * (std::abs(r.Values[k]) + shift) + static_cast<double>(m) * 2.2e-16 * gershgorin;
    EXPECT_GE(r.Values[k], -tolerance) << k;
    if (k > 0)
    {
      EXPECT_LE(r.Values[k - 1], r.Values[k] + tolerance) << k;
    }
  }
  // A-orthonormal, on the distinct points and on the input points with their shares (to the
  // accuracy of the existing solver tests, 1e-8).
  const Index nev = r.Values.size();
  const Eigen::MatrixXd gram = r.Vectors.transpose() * mass.asDiagonal() * r.Vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), 1e-8);
  const Eigen::MatrixXd expanded = ExpandRows(r.Vectors, map);
  const Eigen::Map<const Eigen::VectorXd> shares(inputArea.data(), map.InputSize());
  const Eigen::MatrixXd inputGram = expanded.transpose() * shares.asDiagonal() * expanded;
  EXPECT_LT((inputGram - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), 1e-8);
}
}

TEST(Properties, RandomCloudsAndParameters)
{
  for (unsigned seed = 1; seed <= 80; ++seed)
  {
    CheckCase(MakeCase(seed));
  }
}
