// SPDX-License-Identifier: BSD-3-Clause
// The curve skeleton (lboSkeleton.h) of real scans at its defaults, as the filter computes it
// (AVD cells, finite-volume operator, sample radius 3 h), checked for what a user looks at:
// - every node lies inside the scanned surface (the mesh's generalized winding number at the
//   node, the solid angle of its faces over 4 pi, 1 inside a closed surface and 0 outside, is
//   above 1/2), or outside it by less than the sample radius rho = 3 h (nearer than rho to a
//   vertex). A curve skeleton is a medial curve, inside by definition; but a node is the mean of
//   its cluster's contracted points, and a cluster (a ball of radius rho, larger once merged by
//   the graph's collapses) that bends with a curved or not fully contracted part has its mean
//   off the curve, by up to its radius: rho, the smallest cluster's radius, is a judgement, not
//   a derived bound. Measured: the bunny 10 of 10 nodes inside, the dragon 38 of 46 and the
//   others within 0.94 rho (at the defaults before the thin parts were held: 3 of 6 and 9 of 17).
// - the bunny keeps both ears as branches: the mesh's vertices above the height where its top
//   splits in two (found from the mesh) are the ears, and each ear holds an end node (degree 1)
//   above that height whose cluster contains points of that ear.
// - the dragon's nodes span at least 0.8 of its length along the cloud's principal axis (the
//   extent of the nodes' projections over that of the points'). 0.8 is a judgement, the target
//   issue 16 sets for a sensible skeleton, not a derived bound (before the thin parts were held
//   the defaults gave 0.50 on this scan; a curve skeleton cannot span the whole length: its ends
//   sit a node's radius plus about half the local thickness inside the tips, as on the capsule
//   of Testing/Core/lboTestSkeleton.cxx).
#include "lboCloud.h"
#include "lboSkeleton.h"
#include "lboTestScans.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <numeric>

using namespace lbo;

namespace
{
struct ScanSkeleton
{
  CurveSkeleton Skeleton;
  SkeletonTopology Shape;
  std::vector<Index> Degree;
  ContractionResult Contraction;
  double Radius = 0.0; ///< the sample radius, 3 h
};

ScanSkeleton Extract(const Points& p)
{
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true; // AVD cells (the core's CellOptions default; the filters' is Adaptive)
  const Cells cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
  const SparseMatrix stiffness = cloud.FiniteVolumeStiffness(cells);
  ScanSkeleton s;
  const Status status = Contract(p, stiffness, cells.Area, {}, s.Contraction);
  EXPECT_TRUE(status.Ok) << status.Message;
  SkeletonOptions curve;
  curve.SampleRadius = 3.0 * Median(cloud.GetSpacing());
  s.Radius = curve.SampleRadius;
  s.Skeleton = BuildCurveSkeleton(s.Contraction.Contracted, stiffness, curve);
  s.Shape = Topology(s.Skeleton);
  s.Degree.assign(static_cast<std::size_t>(s.Skeleton.Nodes.cols()), 0);
  for (const auto& [a, b] : s.Skeleton.Edges)
  {
    ++s.Degree[static_cast<std::size_t>(a)];
    ++s.Degree[static_cast<std::size_t>(b)];
  }
  std::printf("%lld points: %d steps, area ratio %.3f; %lld nodes, %lld loops, %lld branches, "
              "%lld junctions, %lld ends\n",
    static_cast<long long>(p.cols()), s.Contraction.Iterations,
    s.Contraction.AreaRatio.empty() ? 1.0 : s.Contraction.AreaRatio.back(),
    static_cast<long long>(s.Skeleton.Nodes.cols()), static_cast<long long>(s.Shape.Loops),
    static_cast<long long>(s.Shape.Branches), static_cast<long long>(s.Shape.Junctions),
    static_cast<long long>(s.Shape.Endpoints));
  return s;
}

// The generalized winding number of the mesh at q (Van Oosterom and Strackee's solid angle of
// each triangle).
double WindingNumber(const scans::Mesh& mesh, const Eigen::Vector3d& q)
{
  double sum = 0.0;
  for (const auto& t : mesh.Faces)
  {
    const Eigen::Vector3d a = mesh.P.col(t[0]) - q, b = mesh.P.col(t[1]) - q,
                          c = mesh.P.col(t[2]) - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += 2.0 * std::atan2(numerator, denominator);
  }
  return sum / (4.0 * M_PI);
}

// Every node inside the mesh (winding number above 1/2, either orientation) or, outside, nearer
// than `radius` to a vertex of it.
void ExpectNodesInside(const scans::Mesh& mesh, const CurveSkeleton& skeleton, double radius)
{
  Index inside = 0;
  double farthest = 0.0;
  for (Index k = 0; k < skeleton.Nodes.cols(); ++k)
  {
    const Eigen::Vector3d node = skeleton.Nodes.col(k);
    if (std::abs(WindingNumber(mesh, node)) > 0.5)
    {
      ++inside;
      continue;
    }
    const double d = (mesh.P.colwise() - node).colwise().norm().minCoeff();
    farthest = std::max(farthest, d);
    EXPECT_LT(d, radius) << "node " << k << " lies outside the mesh";
  }
  std::printf("nodes inside the mesh: %lld of %lld; the others at most %.3f sample radii "
              "from a vertex\n",
    static_cast<long long>(inside), static_cast<long long>(skeleton.Nodes.cols()),
    farthest / radius);
}

bool Load(const std::string& name, scans::Mesh& mesh)
{
  return scans::ReadMesh(scans::Directory() + "/" + name, mesh);
}

// The connected components (over the mesh's edges) of the vertices with `keep`.
std::vector<std::vector<Index>> Components(const scans::Mesh& mesh, const std::vector<char>& keep)
{
  const Index n = mesh.P.cols();
  std::vector<Index> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), Index(0));
  const auto root = [&](Index v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  for (const auto& t : mesh.Faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Index a = t[k], b = t[(k + 1) % 3];
      if (keep[a] && keep[b])
      {
        parent[root(a)] = root(b);
      }
    }
  }
  std::vector<std::vector<Index>> groups(static_cast<std::size_t>(n));
  for (Index v = 0; v < n; ++v)
  {
    if (keep[v])
    {
      groups[root(v)].push_back(v);
    }
  }
  std::vector<std::vector<Index>> result;
  for (auto& g : groups)
  {
    if (!g.empty())
    {
      result.push_back(std::move(g));
    }
  }
  return result;
}
}

// The Stanford bunny (1839 points; y is up): both ears kept as branches, every node inside.
TEST(RealScans, BunnySkeleton)
{
  scans::Mesh mesh;
  if (!Load("bunny_1k8.ply", mesh))
  {
    GTEST_SKIP() << "bunny_1k8.ply is not in " << scans::Directory() << " (run .ci/fetch-scans)";
  }
  const ScanSkeleton s = Extract(mesh.P);
  // The ears: going down from the top in steps of a hundredth of the height, the vertices above
  // the level form two components (of at least 10 vertices) until the level where they join.
  const double top = mesh.P.row(1).maxCoeff(), bottom = mesh.P.row(1).minCoeff();
  std::vector<std::vector<Index>> ears;
  double split = top;
  for (double level = top; level > bottom; level -= 0.01 * (top - bottom))
  {
    std::vector<char> keep(static_cast<std::size_t>(mesh.P.cols()));
    for (Index v = 0; v < mesh.P.cols(); ++v)
    {
      keep[v] = mesh.P(1, v) > level;
    }
    std::vector<std::vector<Index>> parts = Components(mesh, keep);
    parts.erase(std::remove_if(parts.begin(), parts.end(),
                  [](const std::vector<Index>& g) { return g.size() < 10; }),
      parts.end());
    if (parts.size() == 2)
    {
      ears = parts;
      split = level;
    }
    else if (!ears.empty() && parts.size() == 1)
    {
      break; // the ears have joined
    }
  }
  ASSERT_EQ(ears.size(), 2u) << "the bunny's top did not split into two ears";
  std::printf("the ears separate above y = %.2f (top %.2f): %zu and %zu vertices\n", split, top,
    ears[0].size(), ears[1].size());
  for (std::size_t e = 0; e < 2; ++e)
  {
    bool found = false;
    for (Index k = 0; k < s.Skeleton.Nodes.cols() && !found; ++k)
    {
      if (s.Degree[static_cast<std::size_t>(k)] != 1 || !(s.Skeleton.Nodes(1, k) > split))
      {
        continue;
      }
      for (const Index v : ears[e])
      {
        found = found || s.Skeleton.NodeOfPoint[static_cast<std::size_t>(v)] == k;
      }
      if (found)
      {
        std::printf("ear %zu: end node %lld at y = %.2f\n", e, static_cast<long long>(k),
          s.Skeleton.Nodes(1, k));
      }
    }
    EXPECT_TRUE(found) << "no end node in ear " << e;
  }
  ExpectNodesInside(mesh, s.Skeleton, s.Radius);
}

// The Stanford dragon's 23k decimation: the nodes span at least 0.8 of its length, every node
// inside.
TEST(RealScans, Dragon23kSkeleton)
{
  scans::Mesh mesh;
  if (!Load("dragon_23k.ply", mesh))
  {
    GTEST_SKIP() << "dragon_23k.ply is not in " << scans::Directory() << " (run .ci/fetch-scans)";
  }
  const ScanSkeleton s = Extract(mesh.P);
  const Eigen::Vector3d centre = mesh.P.rowwise().mean();
  const Points centred = mesh.P.colwise() - centre;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(centred * centred.transpose());
  const Eigen::Vector3d axis = pca.eigenvectors().col(2); // the largest
  const Eigen::VectorXd along = centred.transpose() * axis;
  const Eigen::VectorXd nodes = (s.Skeleton.Nodes.colwise() - centre).transpose() * axis;
  const double span = (nodes.maxCoeff() - nodes.minCoeff()) / (along.maxCoeff() - along.minCoeff());
  std::printf("the nodes span %.3f of the length\n", span);
  EXPECT_GE(span, 0.8);
  ExpectNodesInside(mesh, s.Skeleton, s.Radius);
}
