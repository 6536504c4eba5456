// SPDX-License-Identifier: BSD-3-Clause
// Real scanned meshes for the tests and the report: an ASCII PLY reader and the mesh's own
// reference quantities (area, area-weighted vertex normals, the cotangent Laplacian with lumped
// mass). The scans are fetched by .ci/fetch-scans into Testing/Data/scans (not tracked by git);
// LBO_SCAN_DIRECTORY names that folder.
#ifndef lboTestScans_h
#define lboTestScans_h

#include "lboCommon.h"
#include "lboSparse.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace lbo
{
namespace scans
{
/// The folder of the scans (Testing/Data/scans of the source tree).
inline std::string Directory()
{
#ifdef LBO_SCAN_DIRECTORY
  return LBO_SCAN_DIRECTORY;
#else
  return "Testing/Data/scans";
#endif
}

/// A triangle mesh: its vertices are the cloud, its faces the reference.
struct Mesh
{
  Points P;
  std::vector<std::array<Index, 3>> Faces;
};

/// Reads an ASCII PLY of triangles (x y z first among the vertex properties). Repeated faces (the
/// same three vertices; the dragon's decimations hold hundreds) are kept once, and vertices no
/// face uses are dropped, and so are all but the largest connected component, so that the cloud
/// is one sampled surface. Returns false if the file is
/// missing or not such a PLY.
inline bool ReadMesh(const std::string& path, Mesh& mesh)
{
  std::ifstream in(path);
  if (!in)
  {
    return false;
  }
  std::string line;
  Index vertices = -1, faces = -1, properties = 0;
  bool inVertex = false;
  while (std::getline(in, line) && line.rfind("end_header", 0) != 0)
  {
    std::istringstream words(line);
    std::string a, b;
    words >> a >> b;
    if (a == "format" && b != "ascii")
    {
      return false;
    }
    if (a == "element")
    {
      inVertex = b == "vertex";
      (inVertex ? vertices : faces) = [&]
      {
        Index c = -1;
        words >> c;
        return c;
      }();
    }
    else if (a == "property" && inVertex)
    {
      ++properties;
    }
  }
  if (vertices < 3 || faces < 1 || properties < 3)
  {
    return false;
  }
  Points all(3, vertices);
  for (Index i = 0; i < vertices; ++i)
  {
    std::getline(in, line);
    std::istringstream words(line);
    words >> all(0, i) >> all(1, i) >> all(2, i);
    if (!words)
    {
      return false;
    }
  }
  std::set<std::array<Index, 3>> seen;
  std::vector<std::array<Index, 3>> kept;
  for (Index f = 0; f < faces; ++f)
  {
    std::getline(in, line);
    std::istringstream words(line);
    int count = 0;
    std::array<Index, 3> t{};
    words >> count >> t[0] >> t[1] >> t[2];
    if (!words || count != 3 || *std::min_element(t.begin(), t.end()) < 0 ||
        *std::max_element(t.begin(), t.end()) >= vertices)
    {
      return false;
    }
    std::array<Index, 3> key = t;
    std::sort(key.begin(), key.end());
    if (key[0] != key[1] && key[1] != key[2] && seen.insert(key).second)
    {
      kept.push_back(t);
    }
  }
  // Only the largest connected component (by vertices; the 100k dragon has small detached
  // pieces, each of which would add a zero eigenvalue to the mesh's spectrum).
  std::vector<Index> parent(static_cast<std::size_t>(vertices));
  for (Index v = 0; v < vertices; ++v)
  {
    parent[v] = v;
  }
  const auto root = [&](Index v)
  {
    while (parent[v] != v)
    {
      v = parent[v] = parent[parent[v]];
    }
    return v;
  };
  for (const auto& t : kept)
  {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  std::vector<Index> size(static_cast<std::size_t>(vertices), 0);
  std::vector<char> inFace(static_cast<std::size_t>(vertices), 0);
  for (const auto& t : kept)
  {
    for (const Index v : t)
    {
      inFace[v] = 1;
    }
  }
  for (Index v = 0; v < vertices; ++v)
  {
    size[root(v)] += inFace[v];
  }
  const Index largest =
    static_cast<Index>(std::max_element(size.begin(), size.end()) - size.begin());
  kept.erase(std::remove_if(kept.begin(), kept.end(),
               [&](const std::array<Index, 3>& t) { return root(t[0]) != largest; }),
    kept.end());
  std::vector<Index> renumber(static_cast<std::size_t>(vertices), -1);
  for (const auto& t : kept)
  {
    for (const Index v : t)
    {
      renumber[v] = 0;
    }
  }
  Index used = 0;
  for (Index v = 0; v < vertices; ++v)
  {
    renumber[v] = renumber[v] < 0 ? -1 : used++;
  }
  mesh.P.resize(3, used);
  for (Index v = 0; v < vertices; ++v)
  {
    if (renumber[v] >= 0)
    {
      mesh.P.col(renumber[v]) = all.col(v);
    }
  }
  mesh.Faces.clear();
  for (const auto& t : kept)
  {
    mesh.Faces.push_back({ renumber[t[0]], renumber[t[1]], renumber[t[2]] });
  }
  return true;
}

/// What the mesh says about its surface.
struct Reference
{
  double Area = 0.0;
  Normals VertexNormals;    ///< unit, area-weighted face normals, as the faces are oriented
  std::vector<double> Mass; ///< lumped: a third of the area of every face at the vertex
  SparseMatrix Stiffness;   ///< the cotangent Laplacian, positive semi-definite
};

inline Reference MeshReference(const Mesh& mesh)
{
  const Index n = mesh.P.cols();
  Reference r;
  r.VertexNormals = Normals::Zero(3, n);
  r.Mass.assign(static_cast<std::size_t>(n), 0.0);
  std::vector<Eigen::Triplet<double>> entries;
  for (const auto& t : mesh.Faces)
  {
    const Eigen::Vector3d a = mesh.P.col(t[0]), b = mesh.P.col(t[1]), c = mesh.P.col(t[2]);
    const Eigen::Vector3d cross = (b - a).cross(c - a);
    const double area = 0.5 * cross.norm();
    r.Area += area;
    // A face with no area (collinear corners: the 437k dragon has some) has no cotangents; its
    // limit depends on how it collapsed, and it adds nothing to the area, so it is left out.
    const double longest2 = std::max({ (b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm() });
    if (!(cross.norm() > 1e-12 * longest2))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      r.VertexNormals.col(t[k]) += cross; // |cross| = twice the area: area-weighted
      r.Mass[t[k]] += area / 3.0;
      // The angle at corner k faces the edge (k+1, k+2): weight cot / 2 on that edge.
      const Index i = t[(k + 1) % 3], j = t[(k + 2) % 3];
      const Eigen::Vector3d u = mesh.P.col(i) - mesh.P.col(t[k]),
                            v = mesh.P.col(j) - mesh.P.col(t[k]);
      const double w = 0.5 * u.dot(v) / std::max(u.cross(v).norm(), 1e-300);
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  for (Index i = 0; i < n; ++i)
  {
    const double length = r.VertexNormals.col(i).norm();
    if (length > 0.0)
    {
      r.VertexNormals.col(i) /= length;
    }
  }
  r.Stiffness.resize(n, n);
  r.Stiffness.setFromTriplets(entries.begin(), entries.end());
  return r;
}

/// The fraction of normals pointing against the mesh's vertex normals, after the one global sign
/// that matches most of them (the cloud knows no inside and outside of the mesh's faces).
inline double FlippedFraction(const Normals& normals, const Normals& reference)
{
  Index against = 0;
  for (Index i = 0; i < normals.cols(); ++i)
  {
    against += normals.col(i).dot(reference.col(i)) < 0.0 ? 1 : 0;
  }
  const Index n = normals.cols();
  return n > 0 ? static_cast<double>(std::min(against, n - against)) / static_cast<double>(n) : 0.0;
}
}
}

#endif
