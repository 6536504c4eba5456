// SPDX-License-Identifier: BSD-3-Clause
#include "lboAreaElements.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace lbo
{
namespace
{
constexpr int DiskSides = 64;

// A convex polygon in the plane and the half-plane clipping that builds a Voronoi cell.
class CellClipper
{
public:
  void Reset(double radius)
  {
    // Circumradius of the regular polygon whose area equals pi r^2.
    const double angle = 2.0 * M_PI / DiskSides;
    const double rc = radius * std::sqrt(2.0 * M_PI / (DiskSides * std::sin(angle)));
    this->Poly.resize(DiskSides);
    for (int k = 0; k < DiskSides; ++k)
    {
      this->Poly[k] = rc * Eigen::Vector2d(std::cos(k * angle), std::sin(k * angle));
    }
    this->MaxNorm2 = rc * rc;
  }

  /// Keeps {x : x.s <= |s|^2/2}.
  void Clip(const Eigen::Vector2d& s)
  {
    const double s2 = s.squaredNorm();
    if (s2 >= 4.0 * this->MaxNorm2 || s2 <= 0.0)
    {
      return; // the bisector lies beyond every vertex
    }
    const double b = 0.5 * s2;
    this->Next.clear();
    const std::size_t m = this->Poly.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      const Eigen::Vector2d& a = this->Poly[k];
      const Eigen::Vector2d& c = this->Poly[(k + 1) % m];
      const double fa = a.dot(s) - b;
      const double fc = c.dot(s) - b;
      if (fa <= 0.0)
      {
        this->Next.push_back(a);
      }
      if ((fa < 0.0 && fc > 0.0) || (fa > 0.0 && fc < 0.0))
      {
        this->Next.push_back(a + (fa / (fa - fc)) * (c - a));
      }
    }
    this->Poly.swap(this->Next);
    this->MaxNorm2 = 0.0;
    for (const auto& v : this->Poly)
    {
      this->MaxNorm2 = std::max(this->MaxNorm2, v.squaredNorm());
    }
  }

  double Area() const
  {
    double twice = 0.0;
    const std::size_t m = this->Poly.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      const Eigen::Vector2d& a = this->Poly[k];
      const Eigen::Vector2d& c = this->Poly[(k + 1) % m];
      twice += a.x() * c.y() - a.y() * c.x();
    }
    return 0.5 * twice;
  }

private:
  std::vector<Eigen::Vector2d> Poly, Next;
  double MaxNorm2 = 0.0;
};

// An orthonormal basis (u, w) of the plane orthogonal to the unit vector n.
void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& w)
{
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(axis).normalized();
  w = n.cross(u);
}
}

double ClippedCellArea(const Eigen::Matrix2Xd& sites, double radius)
{
  CellClipper clipper;
  clipper.Reset(radius);
  for (Index j = 0; j < sites.cols(); ++j)
  {
    clipper.Clip(sites.col(j));
  }
  return clipper.Area();
}

std::vector<double> AvdAreaElements(const NeighborSearch& search, const Normals& normals,
  const KnnGraph& graph, const std::vector<double>& spacing, const AreaOptions& options,
  const ParallelFor& pfor)
{
  const Points& points = search.GetPoints();
  const Index n = points.cols();
  std::vector<double> area(static_cast<std::size_t>(n), 0.0);
  pfor(n, [&](Index begin, Index end) {
    CellClipper clipper;
    std::vector<Index> ids;
    std::vector<double> d2;
    Eigen::Vector3d u, w;
    for (Index i = begin; i < end; ++i)
    {
      const double delta = options.Radius > 0.0 ? options.Radius : options.RadiusFactor * spacing[i];
      const double reach2 = std::max(delta * delta, graph.K > 0 ? graph.FarthestDist2(i) : 0.0);
      const Eigen::Vector3d p = points.col(i);
      const Eigen::Vector3d np = normals.col(i);
      const double tiny = 1e-9 * spacing[i];
      search.WithinRadius2(p, reach2, ids, d2);
      TangentBasis(np, u, w);
      clipper.Reset(delta);
      for (const Index j : ids)
      {
        if (j == i)
        {
          continue;
        }
        const Eigen::Vector3d v = points.col(j) - p;
        const Eigen::Vector3d vp = v - v.dot(np) * np;
        const Eigen::Vector3d nq = normals.col(j);
        const double dp = vp.norm();
        if (dp <= tiny)
        {
          continue;
        }
        const double dq = (v - v.dot(nq) * nq).norm();
        const double placed = 0.5 * (dp + dq);
        clipper.Clip((placed / dp) * Eigen::Vector2d(vp.dot(u), vp.dot(w)));
      }
      area[i] = clipper.Area();
    }
  });
  return area;
}
}
