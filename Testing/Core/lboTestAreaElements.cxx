// SPDX-License-Identifier: BSD-3-Clause
#include "lboCloud.h"
#include "lboNormals.h"
#include "lboTestShapes.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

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

// Areas follow a scaling by s as s^2 and are unchanged by rigid motions, to round-off. The
// rigid motion is checked on a regular sampling: on an i.i.d. cloud an occasional large cell reaches
// past half the neighbourhood radius, and there a neighbour exactly at that radius enters or leaves
// the neighbourhood with the rounding of its distance (a known limit of the delta-ball cell).
TEST(AreaElements, Scale)
{
  const Points p = shapes::RandomSphere(3000, 5);
  CheckCongruent(p, 37.0 * p, 37.0 * 37.0);
  CheckCongruent(p, 1e-4 * p, 1e-8);
}

TEST(AreaElements, RigidMotion)
{
  const Points p = shapes::FibonacciSphere(3000);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 2, 0.5).normalized()).toRotationMatrix();
  CheckCongruent(p, (r * p).colwise() + Eigen::Vector3d(4.0, -2.0, 9.0), 1.0);
}
