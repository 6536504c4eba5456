// SPDX-License-Identifier: BSD-3-Clause
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboNormals.h"
#include "lboTestShapes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

using namespace lbo;

namespace
{
double Sum(const std::vector<double>& v)
{
  return std::accumulate(v.begin(), v.end(), 0.0);
}

void CheckCongruent(const Points& p, const Points& q, double areaScale)
{
  const Cloud a(p, 20), b(q, 20);
  const std::vector<double> ap = a.ComputeAreaElements(a.ComputeNormals());
  const std::vector<double> aq = b.ComputeAreaElements(b.ComputeNormals());
  for (std::size_t i = 0; i < ap.size(); ++i)
  {
    EXPECT_NEAR(aq[i] / (areaScale * ap[i]), 1.0, 1e-10) << "point " << i;
  }
}
}

TEST(CellClipper, UnboundedCellIsTheDisk)
{
  EXPECT_NEAR(ClippedCellArea(Eigen::Matrix2Xd(2, 0), 2.0), M_PI * 4.0, 1e-12);
}

TEST(CellClipper, SquareLatticeCell)
{
  Eigen::Matrix2Xd sites(2, 8);
  sites << 1, -1, 0, 0, 1, 1, -1, -1, //
    0, 0, 1, -1, 1, -1, 1, -1;
  EXPECT_NEAR(ClippedCellArea(sites, 5.0), 1.0, 1e-12);
}

TEST(CellClipper, HexagonalLatticeCell)
{
  Eigen::Matrix2Xd sites(2, 6);
  for (int k = 0; k < 6; ++k)
  {
    sites.col(k) = Eigen::Vector2d(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3));
  }
  EXPECT_NEAR(ClippedCellArea(sites, 5.0), std::sqrt(3.0) / 2.0, 1e-12);
}

TEST(CellClipper, SitesAtTheOriginAreIgnored)
{
  Eigen::Matrix2Xd sites = Eigen::Matrix2Xd::Zero(2, 3);
  EXPECT_NEAR(ClippedCellArea(sites, 1.0), M_PI, 1e-12);
}

// Normals of a sphere by PCA: the k-NN patch is a spherical cap, symmetric about the true normal
// up to the sampling's irregularity. On a near-uniform sampling the patch's centroid is off p by
// at most about half a spacing h, which tilts the fitted plane by at most (h/2)/R.
TEST(Normals, SphereNormalsAreRadial)
{
  const Index count = 8000;
  const Points p = shapes::FibonacciSphere(count);
  const double maxTilt = 0.5 * std::sqrt(4.0 * M_PI / static_cast<double>(count));
  const Cloud cloud(p, 20);
  const Normals n = cloud.ComputeNormals();
  for (Index i = 0; i < p.cols(); ++i)
  {
    EXPECT_NEAR(n.col(i).norm(), 1.0, 1e-12);
    EXPECT_GT(n.col(i).dot(p.col(i)), std::cos(maxTilt)) << "point " << i;
  }
}

// The paper's Eq. 17 on the uniform unit sphere. The AVD cell of p projects the surface on T_p;
// the area it misses is of order (h/R)^2 of a cell, 0.2 % at 8000 points, so 1 % holds with room.
TEST(AreaElements, UnitSphereTotalArea)
{
  const Points p = shapes::FibonacciSphere(8000);
  const Cloud cloud(p, 20);
  const std::vector<double> a = cloud.ComputeAreaElements(cloud.ComputeNormals());
  EXPECT_NEAR(Sum(a) / (4.0 * M_PI), 1.0, 0.01);
  for (const double ai : a)
  {
    EXPECT_GT(ai, 0.0);
  }
}

TEST(AreaElements, RandomSphereTotalArea)
{
  const Points p = shapes::RandomSphere(8000, 11);
  const Cloud cloud(p, 20);
  const std::vector<double> a = cloud.ComputeAreaElements(shapes::SphereNormals(p));
  EXPECT_NEAR(Sum(a) / (4.0 * M_PI), 1.0, 0.01);
}

TEST(AreaElements, FlatGridCellsAreSquares)
{
  // A 30 x 30 grid of spacing 0.1 in a tilted plane: interior cells are exactly 0.01.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  Points p(3, 900);
  for (int i = 0; i < 30; ++i)
  {
    for (int j = 0; j < 30; ++j)
    {
      p.col(i * 30 + j) = r * Eigen::Vector3d(0.1 * i, 0.1 * j, 0.0);
    }
  }
  const Cloud cloud(p, 20);
  const std::vector<double> a = cloud.ComputeAreaElements(cloud.ComputeNormals());
  for (int i = 3; i < 27; ++i)
  {
    for (int j = 3; j < 27; ++j)
    {
      EXPECT_NEAR(a[i * 30 + j], 0.01, 1e-12);
    }
  }
}

// Areas follow a scaling by s as s^2 and are unchanged by rigid motions, to round-off: the cells
// are exact bounded Voronoi cells, so no neighbour at the edge of a search radius can enter or
// leave with the rounding of its distance.
TEST(Cells, Scale)
{
  const Points p = shapes::RandomSphere(3000, 5);
  CheckCongruent(p, 37.0 * p, 37.0 * 37.0);
  CheckCongruent(p, 1e-4 * p, 1e-8);
}

TEST(Cells, RigidMotion)
{
  const Points p = shapes::RandomSphere(3000, 5);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 2, 0.5).normalized()).toRotationMatrix();
  CheckCongruent(p, (r * p).colwise() + Eigen::Vector3d(4.0, -2.0, 9.0), 1.0);
}

// On a grid of the unit square the bounded Voronoi cells are exact: squares inside, halves on
// the edges, quarters at the corners, so the areas sum to 1 and exactly the edge points are
// flagged as boundary. AVD and PBMH agree on a plane, and so does BSW: each grid square is the
// Delaunay polygon dual to one cell vertex, shared by its four corners.
TEST(Cells, SquareGridBoundary)
{
  const Index n = 31;
  const Points p = shapes::UnitSquareGrid(n);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  for (const AreaMethod method :
       { AreaMethod::AVD, AreaMethod::PBMH, AreaMethod::BSW, AreaMethod::Geodesic,
         AreaMethod::Adaptive })
  {
    CellOptions options;
    options.Method = method;
    const Cells cells = cloud.ComputeCells(normals, options);
    EXPECT_NEAR(Sum(cells.Area), 1.0, 1e-12);
    const double h2 = 1.0 / static_cast<double>((n - 1) * (n - 1));
    for (Index i = 0; i < n; ++i)
    {
      for (Index j = 0; j < n; ++j)
      {
        const int onEdges = (i == 0 || i == n - 1) + (j == 0 || j == n - 1);
        EXPECT_EQ(cells.Boundary[i * n + j], onEdges > 0 ? 1 : 0) << i << " " << j;
        EXPECT_NEAR(cells.Area[i * n + j], h2 / (1 << onEdges), 1e-12 * h2) << i << " " << j;
      }
    }
  }
}

// PBMH projects orthogonally, so on a sphere its cells are those of AVD up to the second-order
// difference of the placed distances, and the Delaunay stars of BSW tile the projected
// neighbourhood like the cells do: both total areas are also within 1 % of 4 pi.
TEST(Cells, PbmhAndBswSphereArea)
{
  const Points p = shapes::FibonacciSphere(8000);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  for (const AreaMethod method : { AreaMethod::PBMH, AreaMethod::BSW })
  {
    CellOptions options;
    options.Method = method;
    EXPECT_NEAR(Sum(cloud.ComputeCells(normals, options).Area) / (4.0 * M_PI), 1.0, 0.01);
  }
}

// A closed surface has no boundary points.
TEST(Cells, SphereHasNoBoundary)
{
  const Points p = shapes::RandomSphere(4000, 8);
  const Cloud cloud(p, 20);
  const Cells cells = cloud.ComputeCells(cloud.ComputeNormals());
  EXPECT_EQ(std::count(cells.Boundary.begin(), cells.Boundary.end(), 1), 0);
}

// Normals at a crease: a square folded by 70, 90 and 120 degrees. A point whose k nearest
// neighbours all lie on its own face has an exact normal with either method; closer to the
// crease PCA mixes the two faces, and the robust refinement down-weights the other face. Compared
// beyond 1.5 spacings from the crease (closer, both faces are legitimately in play).
TEST(Normals, RobustRefinementAtCreases)
{
  const Index n = 41;
  const double h = 1.0 / static_cast<double>(n - 1);
  const Points grid = shapes::UnitSquareGrid(n);
  for (const double degrees : { 70.0, 90.0, 120.0 })
  {
    Normals truth;
    const Points p = shapes::FoldedSquare(n, degrees * M_PI / 180.0, &truth);
    const Cloud cloud(p, 20);
    NormalOptions pca;
    pca.RobustIterations = 0;
    const Normals plain = cloud.ComputeNormals(pca);
    NormalOptions refined;
    refined.RobustIterations = 20;
    const Normals robust = cloud.ComputeNormals(refined);
    double worstPlain = 0.0, worstRobust = 0.0;
    for (Index i = 0; i < p.cols(); ++i)
    {
      const double fromCrease = std::abs(grid(0, i) - 0.5);
      const double ePlain = std::acos(std::min(1.0, std::abs(plain.col(i).dot(truth.col(i)))));
      const double eRobust = std::acos(std::min(1.0, std::abs(robust.col(i).dot(truth.col(i)))));
      bool ownFace = true;
      for (Index k = 0; k < cloud.GetGraph().K; ++k)
      {
        ownFace = ownFace && (grid(0, cloud.GetGraph().Row(i)[k]) > 0.5) == (grid(0, i) > 0.5);
      }
      if (ownFace)
      {
        EXPECT_LT(eRobust, 1e-6) << degrees << " point " << i;
        EXPECT_LT(ePlain, 1e-6) << degrees << " point " << i;
      }
      if (fromCrease >= 1.5 * h)
      {
        worstPlain = std::max(worstPlain, ePlain);
        worstRobust = std::max(worstRobust, eRobust);
      }
    }
    EXPECT_LT(worstRobust, worstPlain / 5.0) << degrees << " degrees";
  }
}

// Consistent orientation: on a sphere every normal points outwards; on a plane all agree.
TEST(Normals, ConsistentOrientation)
{
  const Points sphere = shapes::RandomSphere(3000, 31);
  const Normals ns = Cloud(sphere, 20).ComputeNormals();
  for (Index i = 0; i < sphere.cols(); ++i)
  {
    EXPECT_GT(ns.col(i).dot(sphere.col(i)), 0.0) << i;
  }
  const Points fold = shapes::FoldedSquare(31, 1.0);
  const Normals nf = Cloud(fold, 20).ComputeNormals();
  for (Index i = 0; i < fold.cols(); ++i)
  {
    EXPECT_GT(nf(2, i), 0.0) << i; // both faces face up (+z side) for a 57 degree fold
  }
}

// Surfaces with boundary: an open cone (its rim a boundary) and the square folded by 120 degrees.
// Rim cells stop at the hull of the samples, so the total area must be as accurate as on the
// closed sphere; the project's target, 0.6 %, is what a disk-bounded cell misses by ten times
// (+6 % on this cone).
TEST(Cells, OpenSurfaceTotalArea)
{
  const Points cone = shapes::FibonacciCone(8000);
  const Cloud cc(cone, 20);
  EXPECT_NEAR(Sum(cc.ComputeCells(cc.ComputeNormals()).Area) / (M_PI * std::sqrt(2.0)), 1.0, 0.006);
  const Points fold = shapes::FoldedSquare(101, 120.0 * M_PI / 180.0);
  const Cloud cf(fold, 20);
  EXPECT_NEAR(Sum(cf.ComputeCells(cf.ComputeNormals()).Area), 1.0, 0.006);
}

// The Geodesic placement (the chord) on the uniform unit sphere: a Voronoi neighbour at geodesic
// distance s is placed short of it by s^3 / 24 (AVD: about s^3 / 8), so the cell of spacing
// h = sqrt(4 pi / 8000) misses a relative s^2 / 24 of its area, with s between h and about
// 2 h for the neighbours that bound it: at most h^2 / 6 = 2.6e-4 ... in fact the bounding
// neighbours lie at s ~ h, h^2 / 24 = 6.5e-5: within 1e-4 of 4 pi, and closer than AVD.
TEST(Cells, GeodesicSphereArea)
{
  const Points p = shapes::FibonacciSphere(8000);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  CellOptions options;
  options.Method = AreaMethod::Geodesic;
  const double geodesic = Sum(cloud.ComputeCells(normals, options).Area) / (4.0 * M_PI) - 1.0;
  options.Method = AreaMethod::AVD;
  const double avd = Sum(cloud.ComputeCells(normals, options).Area) / (4.0 * M_PI) - 1.0;
  EXPECT_LE(std::abs(geodesic), 1e-4);
  EXPECT_LT(std::abs(geodesic), std::abs(avd));
}

// A cone whose outermost samples lie on its rim: rim cells must stop at the rim (a cell that
// bulges out to its delta-disk adds up to delta h per rim point, 1.4 % here). Within 0.35 %,
// the project's target, for every placement.
TEST(Cells, RimConeTotalArea)
{
  const Points p = shapes::RimCone(8000);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  for (const AreaMethod method :
       { AreaMethod::AVD, AreaMethod::PBMH, AreaMethod::BSW, AreaMethod::Geodesic,
         AreaMethod::Adaptive })
  {
    CellOptions options;
    options.Method = method;
    EXPECT_NEAR(
      Sum(cloud.ComputeCells(normals, options).Area) / (M_PI * std::sqrt(2.0)), 1.0, 0.0035)
      << static_cast<int>(method);
  }
}

// Folded squares: the Geodesic chord is exact on each flat face and across the crease it is
// short of the unfolded distance by less than the projections are, so the total area is within
// 0.2 % (the project's target; AVD loses 0.53 % at 120 degrees) for 30, 70 and 120 degrees.
TEST(Cells, GeodesicFoldedSquareArea)
{
  for (const double degrees : { 30.0, 70.0, 120.0 })
  {
    const Points p = shapes::FoldedSquare(101, degrees * M_PI / 180.0);
    const Cloud cloud(p, 20);
    CellOptions options;
    options.Method = AreaMethod::Geodesic;
    EXPECT_NEAR(Sum(cloud.ComputeCells(cloud.ComputeNormals(), options).Area), 1.0, 0.002)
      << degrees;
  }
}

// An annulus 0.3 <= r <= 1 on a polar grid: both rims are flagged, nothing inside is, and the
// total area exceeds pi (1 - 0.09) by no more than what the cut at the rim line allows on the
// concave inner rim: each of its m points reaches at most delta^2 / (2 r0) past the rim over a
// width h, m h delta^2 / (2 r0) in all (the outer rim is convex: its points are on the hull).
TEST(Cells, AnnulusRims)
{
  std::vector<int> rims;
  const Points p = shapes::PolarAnnulus(60, &rims);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  for (const AreaMethod method : { AreaMethod::AVD, AreaMethod::Geodesic, AreaMethod::Adaptive })
  {
    CellOptions options;
    options.Method = method;
    const Cells cells = cloud.ComputeCells(normals, options);
    for (Index i = 0; i < p.cols(); ++i)
    {
      EXPECT_EQ(cells.Boundary[i], rims[i] > 0 ? 1 : 0) << i << " at r = " << p.col(i).norm();
    }
    const double h = 0.7 / 59.0, delta = 3.0 * Median(cloud.GetSpacing());
    const double innerCount = static_cast<double>(std::count(rims.begin(), rims.end(), 1));
    const double exact = M_PI * (1.0 - 0.09), excess = innerCount * h * delta * delta / (2.0 * 0.3);
    const double total = Sum(cells.Area);
    EXPECT_GE(total, exact * (1.0 - 1e-3));
    EXPECT_LE(total, exact + excess);
  }
}

// Two parallel unit squares 5 and 8 spacings apart. Rim points have a larger local spacing (their
// k nearest neighbours reach farther), so the other square is within their search radius
// (2 delta, up to 10 spacings): its samples are across a gap, not on the surface, and must neither
// cut cells nor couple (at 5 spacings, placing them coupled 40 rim points). The finite-volume
// spectrum is that of two separate squares: two zero eigenvalues, then the first Neumann
// eigenvalue of one square, pi^2 (within the 1 % a flat 41 x 41 grid gets).
TEST(Cells, ParallelSquaresDecouple)
{
  for (const double gap : { 5.0, 8.0 })
  {
    const Points p = shapes::ParallelSquares(41, gap / 40.0);
    const Cloud cloud(p, 20);
    CellOptions options;
    options.Couplings = true;
    const Cells cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
    EXPECT_NEAR(Sum(cells.Area), 2.0, 1e-9) << gap;
    const Index half = p.cols() / 2;
    Index across = 0;
    for (Index i = 0; i < p.cols(); ++i)
    {
      for (Index e = cells.Offsets[i]; e < cells.Offsets[i + 1]; ++e)
      {
        across += (i < half) != (cells.Neighbor[e] < half) ? 1 : 0;
      }
    }
    EXPECT_EQ(across, 0) << gap;
    EigenOptions eigen;
    eigen.NumberOfEigenpairs = 4;
    const EigenResult r =
      SmallestEigenpairs(cloud.FiniteVolumeStiffness(cells),
                         Eigen::Map<const Eigen::VectorXd>(cells.Area.data(), p.cols()),
                         eigen);
    ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
    EXPECT_LT(std::abs(r.Values[1]), 1e-8) << gap;
    EXPECT_NEAR(r.Values[2] / (M_PI * M_PI), 1.0, 0.01) << gap;
  }
}

// Radius 2 on the unit sphere: the delta-disk holds the whole sphere, but far-side samples are
// not on p's sheet and cut no cell (placed, they roughly halved the total area). Every cell of the
// default radius is bounded by its Voronoi neighbours, not by the disk, so with Radius 2 each
// cell must be the same, to round-off. 2000 points: every cell sees all of them.
TEST(Cells, LargeRadiusKeepsTheArea)
{
  const Points p = shapes::FibonacciSphere(2000);
  const Cloud cloud(p, 20);
  const Normals normals = cloud.ComputeNormals();
  for (const AreaMethod method : { AreaMethod::AVD, AreaMethod::Geodesic, AreaMethod::Adaptive })
  {
    CellOptions options;
    options.Method = method;
    const std::vector<double> reference = cloud.ComputeCells(normals, options).Area;
    options.Radius = 2.0;
    const std::vector<double> area = cloud.ComputeCells(normals, options).Area;
    for (Index i = 0; i < p.cols(); ++i)
    {
      EXPECT_NEAR(area[i] / reference[i], 1.0, 1e-12) << i;
    }
  }
}
