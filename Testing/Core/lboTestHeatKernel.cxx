// SPDX-License-Identifier: BSD-3-Clause
// The heat kernel's refinements beyond the paper (lboHeatKernel.h): the sampled normalisation,
// the adaptive width and the crease-aware distance, against exact or analytic values.
#include "lboApply.h"
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"

#include <gtest/gtest.h>

using namespace lbo;

namespace
{
// A cloud with its normals and area elements (defaults, k = 20).
struct Sampled
{
  explicit Sampled(Points p)
    : Input(std::move(p))
    , Cloud(Input, 20)
    , Normal(Cloud.ComputeNormals())
    , Area(Cloud.ComputeAreaElements(Normal))
  {
  }
  Points Input; ///< owned: the Cloud refers to it
  lbo::Cloud Cloud;
  Normals Normal;
  std::vector<double> Area;

  SparseMatrix Stiffness(const HeatKernelOptions& options) const
  {
    return this->Cloud.HeatKernelStiffness(this->Area, options, &this->Normal);
  }
};

// Mean relative error of eigenvalues 1..35 (l = 1..5) against l (l + 1).
double SphereMeanError(const Sampled& s, const HeatKernelOptions& options)
{
  EigenOptions eigen;
  eigen.NumberOfEigenpairs = 36;
  const EigenResult r = SmallestEigenpairs(s.Stiffness(options),
    Eigen::Map<const Eigen::VectorXd>(s.Area.data(), s.Cloud.Size()), eigen);
  EXPECT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  return shapes::SphereEigenvalueErrors(r.Values).first;
}

// The crease error of shapes::FoldCreaseError within one kernel radius of the crease.
double CreaseError(const Sampled& s, const HeatKernelOptions& options)
{
  const double radius = 2.0 * std::sqrt(options.KernelSupport * s.Cloud.KernelWidth(options));
  return shapes::FoldCreaseError(s.Input, s.Stiffness(options), s.Area, radius);
}
}

// On a square lattice the sampled normalisation makes every interior row exact on quadratics:
// the lattice's symmetry cancels the first moment and makes the second isotropic, and c_i sets
// its trace. Only rows whose kernel (and whose neighbours' kernels) stay inside the square are
// compared: round-off of ~100 terms, 1e-10 relative.
TEST(HeatKernel, NormalizedIsExactOnQuadraticsOnALattice)
{
  const Sampled s(shapes::UnitSquareGrid(81));
  HeatKernelOptions options;
  options.AdaptiveWidth = false; // the widths grow near the edges; exactness is about c alone
  const Points& p = s.Cloud.GetPoints();
  Eigen::VectorXd f(p.cols());
  for (Index i = 0; i < p.cols(); ++i)
  {
    f[i] = p(0, i) * p(0, i) + 3.0 * p(1, i) * p(1, i) - p(0, i) * p(1, i);
  }
  const Eigen::MatrixXd d = ApplyLaplacian(s.Stiffness(options), s.Area, f);
  const double margin = 4.0 * std::sqrt(options.KernelSupport * s.Cloud.KernelWidth(options));
  int checked = 0;
  for (Index i = 0; i < p.cols(); ++i)
  {
    if (p.col(i).head<2>().minCoeff() > margin && p.col(i).head<2>().maxCoeff() < 1.0 - margin)
    {
      EXPECT_NEAR(d(i, 0), 8.0, 8e-10) << "point " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  // The paper's analytic c is only exact to the quadrature of the lattice (measured 0.02 % high).
  options.NormalizeKernel = false;
  const Eigen::MatrixXd analytic = ApplyLaplacian(s.Stiffness(options), s.Area, f);
  EXPECT_GT(std::abs(analytic(40 * 81 + 40, 0) - 8.0), 1e-6);
}

// The target for random and strongly non-uniform 8k spheres: eigenvalues l = 1..5 within
// 3 % on average (the paper's operator: 3.2 % and 10.3 %, robust-laplacian about 5 %).
TEST(HeatKernel, IrregularSphereEigenvalues)
{
  const HeatKernelOptions defaults;
  EXPECT_LT(SphereMeanError(Sampled(shapes::RandomSphere(8000, 7)), defaults), 0.03);
  EXPECT_LT(SphereMeanError(Sampled(shapes::NonUniformSphere(8000, 8)), defaults), 0.03);
}

// On a plane the crease-aware path is the straight line (the midpoint is on the tangent plane of
// every sample), so the operator is the same to round-off.
TEST(HeatKernel, CreaseAwareDistanceIsTheChordOnAPlane)
{
  const Sampled s(shapes::UnitSquareGrid(41));
  HeatKernelOptions options;
  const SparseMatrix straight = s.Stiffness(options);
  options.CreaseAwareDistance = true;
  const SparseMatrix path = s.Stiffness(options);
  EXPECT_LT((path - straight).norm(), 1e-12 * straight.norm());
}

// Across a 70 degree fold the straight line is up to sin(55 deg) = 0.82 times the path along the
// surface, which makes Delta u^2 off by a multiple of itself near the crease; the path through
// the crease point removes most of that: at least half of the error must go.
TEST(HeatKernel, CreaseAwareDistanceAtAFold)
{
  const Sampled s(shapes::FoldedSquare(101, 70.0 * M_PI / 180.0));
  HeatKernelOptions options;
  const double straight = CreaseError(s, options);
  options.CreaseAwareDistance = true;
  const double path = CreaseError(s, options);
  EXPECT_LT(path, 0.5 * straight) << "straight " << straight << ", crease-aware " << path;
  // The operator stays a symmetric graph Laplacian.
  const SparseMatrix S = s.Stiffness(options);
  EXPECT_EQ((S - SparseMatrix(S.transpose())).norm(), 0.0);
}
