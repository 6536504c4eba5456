// SPDX-License-Identifier: BSD-3-Clause
// Curve skeletons by Laplacian contraction (lboSkeleton.h) on shapes with known medial curves:
// the torus's core circle, a capsule's axis segment, the three arms of a Y of capsules; the
// topology (loops, branches, junctions) exactly, the node positions within derived bounds.
#include "lboSkeleton.h"
#include "lboTestShapes.h"
#include "lboTestSkeletonShapes.h"
#include "lboTestSpectra.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

using namespace lbo;

namespace
{
struct Extraction
{
  ContractionResult Contraction;
  CurveSkeleton Skeleton;
  SkeletonTopology Shape;
  double Spacing = 0.0;
  double Radius = 0.0;
  double MeanDistance = 0.0, MaxDistance = 0.0; ///< nodes to the true curve
  std::vector<Eigen::Vector3d> Ends, Junction;  ///< nodes of degree 1, of degree >= 3
};

Extraction Extract(const Points& p, const std::function<double(const Eigen::Vector3d&)>& curve,
  double radiusFactor = 3.0)
{
  Extraction run;
  const shapes::FiniteVolumeSpectrum op = shapes::FiniteVolumeEigenpairs(p, 0);
  run.Spacing = op.Spacing;
  const Status status = Contract(p, op.Stiffness, op.Cell.Area, {}, run.Contraction);
  EXPECT_TRUE(status.Ok) << status.Message;
  SkeletonOptions options;
  options.SampleRadius = radiusFactor * op.Spacing;
  run.Radius = options.SampleRadius;
  run.Skeleton = BuildCurveSkeleton(run.Contraction.Contracted, op.Stiffness, options);
  run.Shape = Topology(run.Skeleton);
  for (Index k = 0; k < run.Skeleton.Nodes.cols(); ++k)
  {
    const double d = curve(run.Skeleton.Nodes.col(k));
    run.MeanDistance += d;
    run.MaxDistance = std::max(run.MaxDistance, d);
  }
  run.MeanDistance /= std::max<Index>(1, run.Skeleton.Nodes.cols());
  for (Index k = 0; k < run.Skeleton.Nodes.cols(); ++k)
  {
    Index degree = 0;
    for (const auto& [a, b] : run.Skeleton.Edges)
    {
      degree += (a == k) + (b == k);
    }
    if (degree == 1)
    {
      run.Ends.push_back(run.Skeleton.Nodes.col(k));
    }
    if (degree >= 3)
    {
      run.Junction.push_back(run.Skeleton.Nodes.col(k));
    }
  }
  std::printf("%lld points, h %.4f: %d steps, area ratio %.2e; %lld nodes, %zu edges, "
              "%lld loops, %lld branches, %lld junctions, %lld ends; node distance mean %.4f "
              "max %.4f\n",
    static_cast<long long>(p.cols()), run.Spacing, run.Contraction.Iterations,
    run.Contraction.AreaRatio.back(), static_cast<long long>(run.Skeleton.Nodes.cols()),
    run.Skeleton.Edges.size(), static_cast<long long>(run.Shape.Loops),
    static_cast<long long>(run.Shape.Branches), static_cast<long long>(run.Shape.Junctions),
    static_cast<long long>(run.Shape.Endpoints), run.MeanDistance, run.MaxDistance);
  for (std::size_t i = 0; i < run.Contraction.AreaRatio.size(); ++i)
  {
    std::printf(" %.2e", run.Contraction.AreaRatio[i]);
  }
  std::printf("\n");
  return run;
}
}

// Torus of radii R = 1, r = 0.3, 4000 i.i.d. points: the core circle, one loop, no branch.
// Bound: a cross-section contracts to a point between the circle and its area-weighted centroid,
// which lies r^2 / (2R) outside it (the area element grows as R + r cos(theta)); a node is the mean
// of a ball of radius rho on the contracted curve, an arc whose mean lies rho^2 / (6R) inside the
// circle. So every node lies within r^2 / (2R) + rho^2 / (6R) of the core circle (0.053, 0.18 r).
TEST(Skeleton, TorusCoreCircle)
{
  const double major = 1.0, minor = 0.3;
  const Points p = shapes::RandomTorus(4000, major, minor, 7);
  const Extraction run =
    Extract(p, [&](const Eigen::Vector3d& q) { return shapes::TorusCoreDistance(q, major); });
  EXPECT_EQ(run.Shape.Components, 1);
  EXPECT_EQ(run.Shape.Loops, 1);
  EXPECT_EQ(run.Shape.Branches, 0);
  EXPECT_LT(
    run.MaxDistance, minor * minor / (2.0 * major) + run.Radius * run.Radius / (6.0 * major));
  // The loop goes round: the nodes cover every sixth of the circle.
  std::vector<int> sixths(6, 0);
  for (Index k = 0; k < run.Skeleton.Nodes.cols(); ++k)
  {
    const double a = std::atan2(run.Skeleton.Nodes(1, k), run.Skeleton.Nodes(0, k)) + M_PI;
    ++sixths[std::min<std::size_t>(5, static_cast<std::size_t>(a / (M_PI / 3.0)))];
  }
  EXPECT_EQ(std::count(sixths.begin(), sixths.end(), 0), 0);
}

// Capsule of radius r = 0.2 around the segment z in [-1, 1], 3000 i.i.d. points: one branch, no
// loop. Bounds: the cross-sections are circles centred on the axis, and the i.i.d. sampling moves
// the mean of a strip one spacing h wide (2 pi r / h points) off it by r / sqrt(2 (2 pi r / h))
// per axis; three of those bound every node's distance to the segment. An end node is the mean of
// the last ball (radius rho) of the cover and a cap contracts to a point between its sphere's
// centre and the cap's centroid r / 2 beyond: each end within rho + r / 2 of an axis end.
TEST(Skeleton, CapsuleAxis)
{
  const double r = 0.2;
  const auto axis = shapes::CapsuleAxis(2.0);
  const Points p = shapes::CapsuleUnion(axis, r, 3000, 3);
  const Extraction run =
    Extract(p, [&](const Eigen::Vector3d& q) { return shapes::CurveDistance(axis, q); });
  EXPECT_EQ(run.Shape.Loops, 0);
  EXPECT_EQ(run.Shape.Branches, 1);
  EXPECT_EQ(run.Shape.Junctions, 0);
  EXPECT_LT(run.MaxDistance, 3.0 * r / std::sqrt(2.0 * 2.0 * M_PI * r / run.Spacing));
  ASSERT_EQ(run.Ends.size(), 2u);
  const double top = std::max(run.Ends[0].z(), run.Ends[1].z());
  const double bottom = std::min(run.Ends[0].z(), run.Ends[1].z());
  std::printf(
    "ends at z = %.4f and %.4f (axis ends +-1), bound %.4f\n", top, bottom, run.Radius + r / 2.0);
  EXPECT_LT(std::abs(top - 1.0), run.Radius + r / 2.0);
  EXPECT_LT(std::abs(bottom + 1.0), run.Radius + r / 2.0);
}

// A Y of three capsules (r = 0.2, arms of length 1 from the origin, 120 degrees apart), 4000 i.i.d.
// points: three branches meeting at one junction, no loop. Bounds: the arms' nodes as the
// capsule's; the junction node is a cluster merged by the graph's collapses around the centre, a
// ball of radius rho there, and the ends as the capsule's.
TEST(Skeleton, YJunction)
{
  const double r = 0.2;
  const auto axes = shapes::YAxes(1.0);
  const Points p = shapes::CapsuleUnion(axes, r, 4000, 5);
  const Extraction run =
    Extract(p, [&](const Eigen::Vector3d& q) { return shapes::CurveDistance(axes, q); });
  EXPECT_EQ(run.Shape.Loops, 0);
  EXPECT_EQ(run.Shape.Branches, 3);
  ASSERT_EQ(run.Junction.size(), 1u);
  ASSERT_EQ(run.Ends.size(), 3u);
  std::printf("junction %.4f from the centre, bound %.4f\n", run.Junction[0].norm(), run.Radius);
  EXPECT_LT(run.Junction[0].norm(), run.Radius);
  for (const Eigen::Vector3d& end : run.Ends)
  {
    EXPECT_LT(std::abs(end.norm() - 1.0), run.Radius + r / 2.0);
  }
  double arms = 0.0;
  for (Index k = 0; k < run.Skeleton.Nodes.cols(); ++k)
  {
    if (run.Skeleton.Nodes.col(k).norm() > run.Radius + r)
    {
      arms = std::max(arms, shapes::CurveDistance(axes, run.Skeleton.Nodes.col(k)));
    }
  }
  std::printf("arm nodes at most %.4f from the arms\n", arms);
  EXPECT_LT(arms, 3.0 * r / std::sqrt(2.0 * 2.0 * M_PI * r / run.Spacing));
}

// Scale invariance: S is dimensionless and W_L0 = ContractionWeight D / sqrt(mean A) is scale-free,
// so scaling the cloud by 10 scales the contracted points and the nodes by 10 (to round-off) and
// keeps the graph.
TEST(Skeleton, ScaleInvariant)
{
  const Points p = shapes::CapsuleUnion(shapes::YAxes(1.0), 0.2, 2000, 9);
  const shapes::FiniteVolumeSpectrum a = shapes::FiniteVolumeEigenpairs(p, 0);
  const shapes::FiniteVolumeSpectrum b = shapes::FiniteVolumeEigenpairs(10.0 * p, 0);
  ContractionResult ca, cb;
  ASSERT_TRUE(Contract(p, a.Stiffness, a.Cell.Area, {}, ca).Ok);
  ASSERT_TRUE(Contract(10.0 * p, b.Stiffness, b.Cell.Area, {}, cb).Ok);
  ASSERT_EQ(ca.Iterations, cb.Iterations);
  EXPECT_LT((10.0 * ca.Contracted - cb.Contracted).norm() / cb.Contracted.norm(), 1e-8);
  SkeletonOptions oa, ob;
  oa.SampleRadius = 3.0 * a.Spacing;
  ob.SampleRadius = 3.0 * b.Spacing;
  const CurveSkeleton sa = BuildCurveSkeleton(ca.Contracted, a.Stiffness, oa);
  const CurveSkeleton sb = BuildCurveSkeleton(cb.Contracted, b.Stiffness, ob);
  EXPECT_EQ(sa.Edges, sb.Edges);
  EXPECT_EQ(sa.NodeOfPoint, sb.NodeOfPoint);
}

// Every point belongs to a node, and empty input gives an empty skeleton.
TEST(Skeleton, EmptyAndMapping)
{
  CurveSkeleton empty = BuildCurveSkeleton(Points(3, 0), SparseMatrix(0, 0), {});
  EXPECT_EQ(empty.Nodes.cols(), 0);
  const Points p = shapes::CapsuleUnion(shapes::CapsuleAxis(2.0), 0.2, 1000, 1);
  const shapes::FiniteVolumeSpectrum op = shapes::FiniteVolumeEigenpairs(p, 0);
  ContractionResult c;
  ASSERT_TRUE(Contract(p, op.Stiffness, op.Cell.Area, {}, c).Ok);
  SkeletonOptions o;
  o.SampleRadius = 3.0 * op.Spacing;
  const CurveSkeleton s = BuildCurveSkeleton(c.Contracted, op.Stiffness, o);
  ASSERT_EQ(static_cast<Index>(s.NodeOfPoint.size()), p.cols());
  std::vector<int> used(static_cast<std::size_t>(s.Nodes.cols()), 0);
  for (const Index k : s.NodeOfPoint)
  {
    ASSERT_GE(k, 0);
    ASSERT_LT(k, s.Nodes.cols());
    used[static_cast<std::size_t>(k)] = 1;
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0); // no node without points
}
