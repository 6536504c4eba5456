// SPDX-License-Identifier: BSD-3-Clause
#include "lboCells.h"

#include "lboPlacement.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace lbo
{
namespace
{
constexpr int DiskSides = 64;
constexpr int DiskLabel = -1; // edges on the bounding disk or the samples' hull: no flux

// A convex polygon in the plane, clipped by half-planes to build a Voronoi cell. Edge k runs from
// vertex k to vertex k+1 and carries the label of the site whose bisector it lies on.
class CellClipper
{
public:
  CellClipper()
  {
    // The regular polygon of area pi: circumradius sqrt(2 pi / (sides sin(2 pi / sides))).
    const double angle = 2.0 * M_PI / DiskSides;
    const double rc = std::sqrt(2.0 * M_PI / (DiskSides * std::sin(angle)));
    this->UnitDisk.resize(DiskSides);
    for (int k = 0; k < DiskSides; ++k)
    {
      this->UnitDisk[k] = rc * Eigen::Vector2d(std::cos(k * angle), std::sin(k * angle));
    }
    this->UnitMaxNorm2 = rc * rc;
  }

  /// Starts from the polygon of area pi r^2.
  void Reset(double radius)
  {
    this->Poly.resize(DiskSides);
    this->Label.assign(DiskSides, DiskLabel);
    for (int k = 0; k < DiskSides; ++k)
    {
      this->Poly[k] = radius * this->UnitDisk[k];
    }
    this->MaxNorm2 = radius * radius * this->UnitMaxNorm2;
  }

  /// Keeps {x : x.s <= |s|^2/2}; the new edge gets `label`.
  void Clip(const Eigen::Vector2d& s, int label)
  {
    const double s2 = s.squaredNorm();
    if (s2 >= 4.0 * this->MaxNorm2 || s2 <= 0.0)
    {
      return; // the bisector lies beyond every vertex
    }
    this->ClipHalfPlane(s, 0.5 * s2, label);
  }

  /// Keeps {x : x.a <= b}; the new edge gets `label`.
  void ClipHalfPlane(const Eigen::Vector2d& s, double b, int label)
  {
    this->NextPoly.clear();
    this->NextLabel.clear();
    const std::size_t m = this->Poly.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      const Eigen::Vector2d& a = this->Poly[k];
      const Eigen::Vector2d& c = this->Poly[(k + 1) % m];
      const double fa = a.dot(s) - b;
      const double fc = c.dot(s) - b;
      if (fa <= 0.0)
      {
        this->NextPoly.push_back(a);
        if (fc > 0.0)
        {
          // Leaving: the edge's inside part, then the new edge along the bisector.
          this->NextLabel.push_back(this->Label[k]);
          this->NextPoly.push_back(a + (fa / (fa - fc)) * (c - a));
          this->NextLabel.push_back(label);
        }
        else
        {
          this->NextLabel.push_back(this->Label[k]);
        }
      }
      else if (fc < 0.0)
      {
        // Entering: the rest of this edge keeps its label.
        this->NextPoly.push_back(a + (fa / (fa - fc)) * (c - a));
        this->NextLabel.push_back(this->Label[k]);
      }
    }
    this->Poly.swap(this->NextPoly);
    this->Label.swap(this->NextLabel);
    this->MaxNorm2 = 0.0;
    for (const auto& v : this->Poly)
    {
      this->MaxNorm2 = std::max(this->MaxNorm2, v.squaredNorm());
    }
  }

  /// Whether an edge of the cell lies on its bound (the disk) rather than on a bisector.
  bool TouchesBound() const
  {
    return std::find(this->Label.begin(), this->Label.end(), DiskLabel) != this->Label.end();
  }

  /// The squared distance from the origin to the farthest vertex.
  double GetMaxNorm2() const { return this->MaxNorm2; }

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

  /// The Belkin-Sun-Wang area: each Voronoi vertex v of the cell (consecutive vertices closer
  /// than `tiny` are one vertex) is dual to the Delaunay polygon of p and the sites on the circle
  /// about v through p; p gets 1 / (number of its corners) of that polygon's area.
  /// Vertices on the bound (disk or hull) have no Delaunay dual and give nothing.
  double DelaunayStarArea(const std::vector<Eigen::Vector2d>& sites, double tiny) const
  {
    const std::size_t m = this->Poly.size();
    if (m < 3)
    {
      return 0.0;
    }
    // Start after a real vertex: find an edge longer than tiny to begin the walk.
    std::size_t start = 0;
    while (start < m && (this->Poly[(start + 1) % m] - this->Poly[start]).norm() <= tiny)
    {
      ++start;
    }
    if (start == m)
    {
      return 0.0;
    }
    double area = 0.0;
    std::vector<int> incident;
    std::vector<std::pair<double, Eigen::Vector2d>> corners;
    // Edge e runs from vertex e to e+1; a Voronoi vertex gathers the edges that end in it.
    std::size_t e = (start + 1) % m;
    for (std::size_t visited = 0; visited < m;)
    {
      incident.assign(1, this->Label[(e + m - 1) % m]);
      const Eigen::Vector2d v = this->Poly[e];
      while (visited < m && (this->Poly[(e + 1) % m] - this->Poly[e]).norm() <= tiny)
      {
        incident.push_back(this->Label[e]);
        e = (e + 1) % m;
        ++visited;
      }
      incident.push_back(this->Label[e]);
      e = (e + 1) % m;
      ++visited;
      if (std::find(incident.begin(), incident.end(), DiskLabel) != incident.end())
      {
        continue;
      }
      // The Delaunay polygon dual to v: p and every site on the circle about v through p (the
      // sites whose bisectors meet at v, including co-circular ones that left no edge).
      corners.clear();
      corners.emplace_back(std::atan2(-v.y(), -v.x()), Eigen::Vector2d::Zero());
      const double radius = v.norm();
      for (const Eigen::Vector2d& site : sites)
      {
        if (std::abs((site - v).norm() - radius) <= 1e-9 * radius + tiny)
        {
          corners.emplace_back(std::atan2(site.y() - v.y(), site.x() - v.x()), site);
        }
      }
      std::sort(corners.begin(), corners.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      double twice = 0.0;
      for (std::size_t k = 0; k < corners.size(); ++k)
      {
        const Eigen::Vector2d& a = corners[k].second;
        const Eigen::Vector2d& b = corners[(k + 1) % corners.size()].second;
        twice += a.x() * b.y() - a.y() * b.x();
      }
      area += 0.5 * twice / static_cast<double>(corners.size());
    }
    return area;
  }

  /// Calls f(label, length) for every edge that lies on a site's bisector.
  template <class F>
  void ForEachSiteEdge(F&& f) const
  {
    const std::size_t m = this->Poly.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      if (this->Label[k] != DiskLabel)
      {
        f(this->Label[k], (this->Poly[(k + 1) % m] - this->Poly[k]).norm());
      }
    }
  }

  /// Calls f(a, b, v) for every vertex v where the edge on site a's bisector meets the edge on
  /// site b's (a != b, neither on the bound), in counter-clockwise order.
  template <typename F>
  void ForEachSiteVertex(F&& f) const
  {
    const std::size_t m = this->Poly.size();
    for (std::size_t k = 0; k < m; ++k)
    {
      const int a = this->Label[k], b = this->Label[(k + 1) % m];
      if (a != DiskLabel && b != DiskLabel && a != b)
      {
        f(a, b, this->Poly[(k + 1) % m]);
      }
    }
  }

private:
  std::vector<Eigen::Vector2d> UnitDisk, Poly, NextPoly;
  double UnitMaxNorm2 = 0.0;
  std::vector<int> Label, NextLabel;
  double MaxNorm2 = 0.0;
};

// The convex hull of the origin and the sites (Andrew's monotone chain), counter-clockwise, with
// collinear points dropped. Returns whether the origin lies on the hull's boundary, that is
// whether some half-plane through p holds every placed neighbour: then p is a boundary point.
bool HullWithOrigin(std::vector<Eigen::Vector2d>& pts, std::vector<Eigen::Vector2d>& hull, double tiny)
{
  pts.emplace_back(0.0, 0.0);
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  hull.assign(2 * pts.size(), Eigen::Vector2d::Zero());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0)
    {
      --k;
    }
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;)
  {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0.0)
    {
      --k;
    }
    hull[k++] = pts[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  // The origin is on the boundary when its distance to some hull edge is (up to round-off) zero.
  const std::size_t m = hull.size();
  for (std::size_t e = 0; e < m; ++e)
  {
    const Eigen::Vector2d& a = hull[e];
    const Eigen::Vector2d& b = hull[(e + 1) % m];
    const double length = (b - a).norm();
    if (length > 0.0 && cross(a, b, Eigen::Vector2d::Zero()) <= tiny * length)
    {
      return true;
    }
  }
  return m < 3;
}

// The Geodesic placement: the chord |q - p|. The geodesic exceeds it by s^3 kappa^2 / 24 on a
// normal section of curvature kappa (s the arc length), a third of the deficit of the
// projections, s^3 kappa^2 / 8. (The arc of the circle tangent to both tangent planes,
// |q - p| (theta / 2) / sin(theta / 2) with theta the angle between the normals, was measured
// too: the noise of estimated normals inflates theta, and it overestimated the areas of the
// bunny scan by 0.5 % and of the 120 degree fold by 0.27 %, against -0.17 % and 0.18 % for the
// chord.)
double GeodesicEstimate(const Eigen::Vector3d& v)
{
  return v.norm();
}

// A point whose placed neighbours within delta leave a wider angular gap than this lies at a rim.
constexpr double BoundaryGap = 150.0 * M_PI / 180.0;

// The widest angle between consecutive directions of the sites seen from the origin (2 pi for
// fewer than two sites). `direction` receives the unit bisector of that gap and `offset` where the
// rim lies along it: the smaller offset of the two sites that bound the gap, but not behind the
// origin (at a convex rim they lie behind p, which is itself on the rim).
double WidestGap(const std::vector<Eigen::Vector2d>& sites,
                 Eigen::Vector2d& direction,
                 double& offset)
{
  direction = Eigen::Vector2d::UnitX();
  offset = 0.0;
  if (sites.size() < 2)
  {
    return 2.0 * M_PI;
  }
  std::vector<std::pair<double, std::size_t>> angles(sites.size());
  for (std::size_t k = 0; k < sites.size(); ++k)
  {
    angles[k] = { std::atan2(sites[k].y(), sites[k].x()), k };
  }
  std::sort(angles.begin(), angles.end());
  // The gap from angles[k - 1] to angles[k] (k = 0: from the last around to the first).
  std::size_t end = 0;
  double widest = angles.front().first + 2.0 * M_PI - angles.back().first;
  for (std::size_t k = 1; k < angles.size(); ++k)
  {
    if (angles[k].first - angles[k - 1].first > widest)
    {
      widest = angles[k].first - angles[k - 1].first;
      end = k;
    }
  }
  const std::size_t start = end == 0 ? angles.size() - 1 : end - 1;
  const double middle = angles[start].first + 0.5 * widest;
  direction = Eigen::Vector2d(std::cos(middle), std::sin(middle));
  offset = std::max(
    0.0,
    std::min(sites[angles[start].second].dot(direction), sites[angles[end].second].dot(direction)));
  return widest;
}

// The line from a to b of a cell vertex v where the bisectors of the sites a and b meet, when v
// lies beyond it (the origin, p, behind it: an obtuse Delaunay triangle at p). The line is a rim
// of the sampled surface when no sample beyond it closes a circle through a and b smaller than
// `radius` whose centre lies beyond the line. Inside a sampled surface the next sample across a-b
// (the Delaunay triangle on the far side) makes such a circle a spacing or two wide; across a rim
// there is none, and across a concave rim or a hole only one far along the rim, whose circle is
// as wide as the hole.
class RimLine
{
public:
  /// Whether v lies beyond the line (and p off it); then Normal points away from the origin.
  bool Set(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& v,
    double radius, double tiny)
  {
    this->M = 0.5 * (a + b);
    this->Normal = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x());
    const double length = this->Normal.norm();
    if (length <= tiny)
    {
      return false;
    }
    this->Normal /= length;
    if (this->Normal.dot(this->M) < 0.0)
    {
      this->Normal = -this->Normal;
    }
    this->Half2 = 0.25 * length * length;
    this->Radius = radius;
    this->Wide = std::sqrt(std::max(0.0, radius * radius - this->Half2));
    this->Tiny = tiny;
    return this->Normal.dot(this->M) > tiny && this->Normal.dot(v - a) > tiny;
  }

  /// Whether one of the sites closes a circle through a and b smaller than the radius beyond the
  /// line: the circle centred at M + t Normal holds x beyond the line once
  /// t < (|x - M|^2 - |a - M|^2) / (2 Normal . (x - M)); the widest empty one stops at the least.
  bool Closed(const std::vector<Eigen::Vector2d>& sites) const
  {
    return std::any_of(sites.begin(), sites.end(), [&](const Eigen::Vector2d& x) {
      const double e = this->Normal.dot(x - this->M);
      return e > this->Tiny &&
        ((x - this->M).squaredNorm() - this->Half2) / (2.0 * e) <= this->Wide;
    });
  }

  /// The farthest any sample that could close such a circle lies from the origin.
  double Reach() const { return (this->M + this->Wide * this->Normal).norm() + this->Radius; }

  Eigen::Vector2d M, Normal;
  double Half2 = 0.0, Radius = 0.0, Wide = 0.0, Tiny = 0.0;
};

// A rim line through two rim samples `chord` apart, h the local spacing, is moved outward by this
// much. Samples a spacing apart along the rim are a sampled rim, which passes through them (0).
// A longer chord misses rim samples: the surface was sampled with no row on its rim, and its
// outermost samples lie anywhere from 0 to half a spacing inside it, a quarter on average, which
// is the offset from a chord of two spacings on.
double RimGap(double chord, double h)
{
  return 0.25 * h * std::min(1.0, std::max(0.0, chord / h - 1.0));
}

// The longest step between consecutive samples along the hull edge from a to b: the hull drops
// the samples in between, which a sampled rim (a grid's edge) has a spacing apart.
double WidestStep(const std::vector<Eigen::Vector2d>& sites, const Eigen::Vector2d& a,
  const Eigen::Vector2d& b, double tiny)
{
  const Eigen::Vector2d along = b - a;
  const double length = along.norm();
  std::vector<double> steps{ 0.0, length };
  for (const Eigen::Vector2d& x : sites)
  {
    const Eigen::Vector2d d = x - a;
    const double t = d.dot(along) / length;
    if (t > 0.0 && t < length && std::abs(d.x() * along.y() - d.y() * along.x()) <= tiny * length)
    {
      steps.push_back(t);
    }
  }
  std::sort(steps.begin(), steps.end());
  double widest = 0.0;
  for (std::size_t k = 1; k < steps.size(); ++k)
  {
    widest = std::max(widest, steps[k] - steps[k - 1]);
  }
  return widest;
}

// A neighbour of a cell's point, as the cell's rounds on one neighbourhood see it: its place
// in the neighbourhood, its site in p's tangent plane at the placed distance, whether it passes
// the sheet test, and whether it was cut as not reached over the surface.
struct Candidate
{
  std::size_t Position;
  double Placed;
  Eigen::Vector2d Site;
  bool SameSheet;
  bool Cut;
};

}

double ClippedCellArea(const Eigen::Matrix2Xd& sites, double radius, std::vector<double>* edgeLengths)
{
  CellClipper clipper;
  clipper.Reset(radius);
  for (Index j = 0; j < sites.cols(); ++j)
  {
    clipper.Clip(sites.col(j), static_cast<int>(j));
  }
  if (edgeLengths)
  {
    edgeLengths->assign(static_cast<std::size_t>(sites.cols()), 0.0);
    clipper.ForEachSiteEdge([&](int label, double length) { (*edgeLengths)[label] += length; });
  }
  return clipper.Area();
}

Cells ComputeCells(const NeighborSearch& search, const Normals& normals, const KnnGraph& graph,
  const std::vector<double>& spacing, const CellOptions& options, const ParallelFor& pfor)
{
  const Points& points = search.GetPoints();
  const Index n = points.cols();
  Cells cells;
  cells.Area.assign(static_cast<std::size_t>(n), 0.0);
  cells.Boundary.assign(static_cast<std::size_t>(n), 0);
  // Couplings are gathered per point, then packed.
  std::vector<std::vector<std::pair<Index, double>>> edges(options.Couplings ? n : 0);
  const std::vector<double> sheetTolerance = SheetTolerance(points, graph, normals, spacing, pfor);
  const PlacementNoise noise = options.Method == AreaMethod::Adaptive && graph.K > 0
    ? AnalyzeNoise(points, graph, normals, sheetTolerance, spacing, pfor)
    : PlacementNoise();
  const double cosPathAngle =
    options.Method == AreaMethod::Adaptive ? AdaptiveCosPathAngle : CosSurfacePathAngle;
  pfor(n, [&](Index begin, Index end) {
    CellClipper clipper;
    SurfacePaths paths;
    std::vector<Index> ids, placedIds, unreached, farIds;
    std::vector<std::size_t> placedCandidate;
    std::vector<Candidate> candidates;
    std::vector<double> d2, placedDist, farD2;
    std::vector<Eigen::Vector2d> placedAt, leftOut, near, hull, farSites;
    std::vector<std::pair<Eigen::Vector2d, double>> rimCuts;
    Eigen::Vector3d u, w;
    for (Index i = begin; i < end; ++i)
    {
      const double delta = options.Radius > 0.0 ? options.Radius : options.RadiusFactor * spacing[i];
      const Eigen::Vector3d p = points.col(i);
      const Eigen::Vector3d np = normals.col(i);
      const double tiny = 1e-9 * spacing[i];
      TangentBasis(np, u, w);
      // A site farther than twice the farthest cell vertex cannot clip the cell. Start from the
      // delta-ball (or the k-NN, if they reach farther) and widen the search until it holds every
      // site that could, up to 2 delta (the cell never leaves the delta-disk): the cell is then
      // the exact bounded Voronoi cell, whatever the sampling.
      const double cap2 = 4.0 * delta * delta * (1.0 + 1e-9);
      double reach2 = std::max(delta * delta, graph.K > 0 ? graph.FarthestDist2(i) : 0.0);
      // On a cloud too coarse for its curvature (a few points on a sphere) the normals cannot tell
      // sheets apart; when the test leaves fewer than 3 neighbours, all of them are placed.
      bool sheets = true;
      const Index direct = std::min<Index>(graph.K, SurfacePathNeighbors);
      const Index* nearest = graph.K > 0 ? graph.Row(i) : nullptr;
      // The neighbours cut so far, sorted: a wider search marks them again. A hostile cloud (many
      // tiny patches in each radius ball) may cut a neighbour at a time, for hundreds of rounds.
      unreached.clear();
      // A round that only cuts neighbours keeps the search radius: its neighbourhood and the
      // paths over it are those of the round before.
      double searched2 = -1.0;
      for (;;)
      {
        if (reach2 != searched2)
        {
          search.WithinRadius2(p, reach2, ids, d2);
          paths.Reset();
          searched2 = reach2;
          if (!noise.Empty())
          {
            // Each neighbour's record is read once below; fetched together, the misses overlap.
            for (const Index j : ids)
            {
              PrefetchNoise(noise, j);
            }
          }
          // Every neighbour's site and sheet test, for all the rounds on this neighbourhood.
          candidates.clear();
          for (std::size_t k = 0; k < ids.size(); ++k)
          {
            const Index j = ids[k];
            if (j == i)
            {
              continue;
            }
            const Eigen::Vector3d v = points.col(j) - p;
            const Eigen::Vector3d vp = v - v.dot(np) * np;
            const double dp = vp.norm();
            if (dp <= tiny)
            {
              continue;
            }
            Candidate c;
            c.Position = k;
            c.SameSheet = OnSameSheet(v, np, normals.col(j), sheetTolerance[i]);
            c.Cut = std::binary_search(unreached.begin(), unreached.end(), j);
            c.Placed = dp;
            if (options.Method == AreaMethod::AVD)
            {
              const Eigen::Vector3d nq = normals.col(j);
              c.Placed = 0.5 * (dp + (v - v.dot(nq) * nq).norm());
            }
            else if (options.Method == AreaMethod::Geodesic)
            {
              c.Placed = GeodesicEstimate(v);
            }
            else if (options.Method == AreaMethod::Adaptive)
            {
              c.Placed = noise.Empty() ? GeodesicEstimate(v)
                : AdaptiveDistance(noise, i, j, v, np, normals.col(j), Eigen::Vector2d(vp.dot(u), vp.dot(w)));
            }
            c.Site = (c.Placed / dp) * Eigen::Vector2d(vp.dot(u), vp.dot(w));
            candidates.push_back(c);
          }
        }
        clipper.Reset(delta);
        Index across = 0;
        placedIds.clear();
        placedCandidate.clear();
        placedDist.clear();
        placedAt.clear();
        leftOut.clear();
        for (std::size_t c = 0; c < candidates.size(); ++c)
        {
          const Candidate& candidate = candidates[c];
          if (sheets && (!candidate.SameSheet || candidate.Cut))
          {
            ++across;
            leftOut.push_back(candidate.Site);
            continue;
          }
          clipper.Clip(candidate.Site, static_cast<int>(placedIds.size()));
          placedIds.push_back(ids[candidate.Position]);
          placedCandidate.push_back(c);
          placedDist.push_back(candidate.Placed);
          placedAt.push_back(candidate.Site);
        }
        if (sheets && across > 0 && placedIds.size() < 3)
        {
          sheets = false;
          continue;
        }
        const double needed2 = 4.0 * clipper.GetMaxNorm2();
        if (needed2 <= reach2 || reach2 >= cap2)
        {
          // The neighbours that bound the cell at an angle where OnSameSheet cannot judge must be
          // reached over the surface (SurfacePaths, lboNeighbors.h); the nearest ones are reached
          // directly. Those that are not are left out, and the cell is made again (others may
          // bound it then).
          bool cut = false;
          if (sheets && graph.K > 0)
          {
            clipper.ForEachSiteEdge([&](int label, double length) {
              const Index j = placedIds[label];
              if (length > tiny && std::abs(np.dot(normals.col(j))) < cosPathAngle &&
                std::find(nearest, nearest + direct, j) == nearest + direct &&
                !candidates[placedCandidate[label]].Cut &&
                !paths.Reaches(points, graph, i, ids, candidates[placedCandidate[label]].Position))
              {
                candidates[placedCandidate[label]].Cut = true;
                unreached.insert(std::lower_bound(unreached.begin(), unreached.end(), j), j);
                cut = true;
              }
            });
          }
          if (!cut)
          {
            break;
          }
          continue;
        }
        reach2 = std::min(cap2, needed2 * (1.0 + 1e-9));
      }
      double starArea = 0.0;
      if (options.Method == AreaMethod::BSW)
      {
        starArea = clipper.DelaunayStarArea(placedAt, tiny);
      }
      // A cell vertex beyond the line of the two sites whose bisectors meet there (an obtuse
      // Delaunay triangle at p) lies outside the sampled surface when that line is a rim: the
      // cell is cut at the rim, as the Voronoi diagram restricted to the surface is (a point half
      // a spacing in, where the sampling meets the rim between two samples, bulged past it).
      const bool reachesBound = clipper.TouchesBound();
      // The samples the sheet or path tests left out count too: where one lies beyond the line
      // the surface turns there and goes on (a coarsely sampled thin part), which is no rim. So
      // do the samples beyond the search, where the circle reaches past it (their sites the
      // plain projections: only whether they lie in the circle matters).
      rimCuts.clear();
      clipper.ForEachSiteVertex([&](int a, int b, const Eigen::Vector2d& v) {
        RimLine line;
        if (!line.Set(placedAt[a], placedAt[b], v, delta, tiny) || line.Closed(placedAt) ||
          line.Closed(leftOut))
        {
          return;
        }
        const double reach = line.Reach();
        if (reach * reach > searched2)
        {
          search.WithinRadius2(p, reach * reach, farIds, farD2);
          farSites.clear();
          for (const Index j : farIds)
          {
            const Eigen::Vector3d x = points.col(j) - p;
            farSites.emplace_back(x.dot(u), x.dot(w));
          }
          if (line.Closed(farSites))
          {
            return;
          }
        }
        const double chord = (placedAt[a] - placedAt[b]).norm();
        rimCuts.emplace_back(
          line.Normal, line.Normal.dot(placedAt[a]) + RimGap(chord, spacing[i]));
      });
      for (const auto& cut : rimCuts)
      {
        clipper.ClipHalfPlane(cut.first, cut.second, DiskLabel);
      }
      // At a boundary p lies on the convex hull of its placed neighbours, or (a concave rim, a
      // hole, a point just inside a rim) its neighbours within delta leave an angular gap wider
      // than BoundaryGap; near one (a point a row in, between two boundary points) its cell may
      // still reach the delta-disk. Such cells are bounded by that hull, the samples' extent,
      // instead of bulging out to the disk; the search then already holds every neighbour within
      // 2 delta. A gap point off the hull is also cut at the rim line across its gap, where the
      // samples that bound the gap lie (never behind p). A cell that stays inside the disk with
      // no wide gap is left alone: next to a void the hull can pass closer to p than the cell's
      // true extent.
      near.clear();
      for (const Eigen::Vector2d& site : placedAt)
      {
        if (site.squaredNorm() <= delta * delta)
        {
          near.push_back(site);
        }
      }
      Eigen::Vector2d gapDirection;
      double rimOffset = 0.0;
      const double widest = WidestGap(near, gapDirection, rimOffset);
      bool wideGap = widest > BoundaryGap;
      if (wideGap && sheets)
      {
        // A gap that holds samples of the surface within delta, left out of the cell by the
        // sheet or path tests, is no rim: the surface turns there (a coarsely sampled thin part)
        // and goes on. Those samples bound the cell, without a coupling, instead of a rim line.
        const double cosHalf = std::cos(0.5 * widest);
        for (const Candidate& candidate : candidates)
        {
          const double r2 = candidate.Site.squaredNorm();
          if ((!candidate.SameSheet || candidate.Cut) && r2 <= delta * delta &&
            candidate.Site.dot(gapDirection) > cosHalf * std::sqrt(r2))
          {
            wideGap = false;
            clipper.Clip(candidate.Site, DiskLabel);
            placedAt.push_back(candidate.Site);
          }
        }
      }
      const bool onHull = HullWithOrigin(placedAt, hull, tiny);
      cells.Boundary[i] = onHull || wideGap ? 1 : 0;
      if (wideGap && !onHull)
      {
        clipper.ClipHalfPlane(gapDirection, rimOffset, DiskLabel);
      }
      if (onHull || wideGap || reachesBound)
      {
        for (std::size_t e = 0; e < hull.size(); ++e)
        {
          const Eigen::Vector2d& a = hull[e];
          const Eigen::Vector2d& b = hull[(e + 1) % hull.size()];
          const Eigen::Vector2d outward(b.y() - a.y(), a.x() - b.x());
          if (outward.squaredNorm() > 0.0)
          {
            const double chord = outward.norm();
            clipper.ClipHalfPlane(outward,
              outward.dot(a) + RimGap(WidestStep(placedAt, a, b, tiny), spacing[i]) * chord,
              DiskLabel);
          }
        }
      }
      cells.Area[i] = options.Method == AreaMethod::BSW ? starArea : clipper.Area();
      if (options.Couplings)
      {
        auto& row = edges[i];
        row.clear();
        clipper.ForEachSiteEdge([&](int label, double length) {
          if (length > tiny)
          {
            row.emplace_back(placedIds[label], length / placedDist[label]);
          }
        });
      }
    }
  });
  if (options.Couplings)
  {
    cells.Offsets.resize(static_cast<std::size_t>(n) + 1, 0);
    for (Index i = 0; i < n; ++i)
    {
      cells.Offsets[i + 1] = cells.Offsets[i] + static_cast<Index>(edges[i].size());
    }
    cells.Neighbor.reserve(static_cast<std::size_t>(cells.Offsets[n]));
    cells.Coupling.reserve(static_cast<std::size_t>(cells.Offsets[n]));
    for (auto& row : edges)
    {
      for (const auto& e : row)
      {
        cells.Neighbor.push_back(e.first);
        cells.Coupling.push_back(e.second);
      }
      std::vector<std::pair<Index, double>>().swap(row);
    }
  }
  return cells;
}
}
