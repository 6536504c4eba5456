// SPDX-License-Identifier: BSD-3-Clause
// The accuracy report: the paper's experiments for every area method and both operators, against
// analytic values. Prints Markdown tables, and with --csv FILE the series the plots need.
//
// usage: lboReport [--quick] [--scans-only] [--skeletons-only] [--csv series.csv]
#include "lboApply.h"
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboSkeleton.h"
#include "lboTestScans.h"
#include "lboTestShapes.h"
#include "lboTestSkeletonShapes.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

using namespace lbo;

namespace
{
struct Method
{
  const char* Name;
  bool FiniteVolume;
  AreaMethod Area;
  HeatKernelOptions Kernel = {};
};

HeatKernelOptions PaperKernel()
{
  HeatKernelOptions o;
  o.AdaptiveWidth = false;
  o.NormalizeKernel = false;
  return o;
}

HeatKernelOptions CreaseAwareKernel()
{
  HeatKernelOptions o;
  o.CreaseAwareDistance = true;
  return o;
}

const std::vector<Method> Methods = {
  { "HeatKernel+AVD", false, AreaMethod::AVD },
  { "HeatKernel+PBMH", false, AreaMethod::PBMH },
  { "HeatKernel+BSW", false, AreaMethod::BSW },
  { "HeatKernel+Geodesic", false, AreaMethod::Geodesic },
  { "HeatKernel+AVD (the paper's t and c)", false, AreaMethod::AVD, PaperKernel() },
  { "HeatKernel+AVD (crease-aware)", false, AreaMethod::AVD, CreaseAwareKernel() },
  { "FiniteVolume+AVD", true, AreaMethod::AVD },
  { "FiniteVolume+PBMH", true, AreaMethod::PBMH },
  { "FiniteVolume+Geodesic", true, AreaMethod::Geodesic },
  { "FiniteVolume+Adaptive", true, AreaMethod::Adaptive },
};

const char* AreaName(AreaMethod m)
{
  return m == AreaMethod::AVD        ? "AVD"
         : m == AreaMethod::PBMH     ? "PBMH"
         : m == AreaMethod::BSW      ? "BSW"
         : m == AreaMethod::Geodesic ? "Geodesic"
                                     : "Adaptive";
}

struct Operator
{
  std::vector<double> Area;
  SparseMatrix S;
};

Operator Build(const Cloud& cloud, const Normals& normals, const Method& m)
{
  CellOptions options;
  options.Method = m.Area;
  options.Couplings = m.FiniteVolume;
  Cells cells = cloud.ComputeCells(normals, options);
  Operator op;
  op.S = m.FiniteVolume ? cloud.FiniteVolumeStiffness(cells)
                        : cloud.HeatKernelStiffness(cells.Area, m.Kernel, &normals);
  op.Area = std::move(cells.Area);
  return op;
}

// A cloud ready for the operators: its points (owned, the Cloud refers to them), neighbour
// structures and normals.
struct Prepared
{
  explicit Prepared(Points p)
    : P(std::move(p))
    , C(this->P, 20)
    , N(this->C.ComputeNormals())
  {
  }
  Points P;
  Cloud C;
  Normals N;
};

std::vector<std::unique_ptr<Prepared>> Prepare(std::vector<Points> clouds)
{
  std::vector<std::unique_ptr<Prepared>> prepared;
  for (Points& p : clouds)
  {
    prepared.push_back(std::make_unique<Prepared>(std::move(p)));
  }
  return prepared;
}

// The relative error of `value` against `exact` in the A-weighted L2 norm.
double RelativeL2(const std::vector<double>& area, const Eigen::VectorXd& value, const Eigen::VectorXd& exact)
{
  double e2 = 0.0, n2 = 0.0;
  for (Index i = 0; i < exact.size(); ++i)
  {
    e2 += area[i] * std::pow(value[i] - exact[i], 2);
    n2 += area[i] * exact[i] * exact[i];
  }
  return std::sqrt(e2 / n2);
}

Eigen::VectorXd Spectrum(const Operator& op, Index nev, Eigen::MatrixXd* vectors = nullptr)
{
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  EigenResult r = SmallestEigenpairs(op.S, Eigen::Map<const Eigen::VectorXd>(op.Area.data(), op.S.rows()), options);
  if (!r.Outcome.Ok)
  {
    std::fprintf(stderr, "eigensolver: %s\n", r.Outcome.Message.c_str());
    return Eigen::VectorXd::Constant(nev, std::nan(""));
  }
  if (vectors)
  {
    *vectors = std::move(r.Vectors);
  }
  return r.Values;
}

double Sum(const std::vector<double>& v)
{
  double s = 0.0;
  for (const double x : v)
  {
    s += x;
  }
  return s;
}

std::string Percent(double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g %%", 100.0 * x);
  return buffer;
}

void Header(const char* title, const std::vector<std::string>& columns)
{
  std::printf("\n### %s\n\n| method |", title);
  for (const auto& c : columns)
  {
    std::printf(" %s |", c.c_str());
  }
  std::printf("\n|---|");
  for (std::size_t i = 0; i < columns.size(); ++i)
  {
    std::printf("---|");
  }
  std::printf("\n");
}

void Row(const char* name, const std::vector<std::string>& cells)
{
  std::printf("| %s |", name);
  for (const auto& c : cells)
  {
    std::printf(" %s |", c.c_str());
  }
  std::printf("\n");
  std::fflush(stdout);
}
}

int main(int argc, char* argv[])
{
  bool quick = false, scansOnly = false, skeletonsOnly = false;
  std::ofstream csv;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[i], "--scans-only"))
      scansOnly = true;
    else if (!std::strcmp(argv[i], "--skeletons-only"))
      scansOnly = skeletonsOnly = true;
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
      csv.open(argv[++i]);
  }
  const Index n = 8000;
  std::printf("All clouds generated; k = 20 and every other parameter at its default. Errors are relative.\n");

  // Total area (Fig. 4, and the boundary-aware cells on open surfaces).
  if (!scansOnly)
  {
    Header("Total area error",
      { "sphere 8k", "open cone 8k", "cone 8k, samples on the rim", "torus 8k random",
        "annulus (polar grid)", "square", "square folded 30°", "70°", "120°" });
    const Points sphere = shapes::FibonacciSphere(n), cone = shapes::FibonacciCone(n),
                 rim = shapes::RimCone(n);
    const Points torus = shapes::RandomTorus(n, 1.0, 0.4, 3), annulus = shapes::PolarAnnulus(60);
    const Cloud cs(sphere, 20), cc(cone, 20), cr(rim, 20), ct(torus, 20), ca(annulus, 20);
    const Normals ns = cs.ComputeNormals(), nc = cc.ComputeNormals(), nr = cr.ComputeNormals();
    const Normals nt = ct.ComputeNormals(), na = ca.ComputeNormals();
    std::vector<Points> folds;
    for (const double deg : { 0.0, 30.0, 70.0, 120.0 })
    {
      folds.push_back(shapes::FoldedSquare(101, deg * M_PI / 180.0));
    }
    for (const AreaMethod method : { AreaMethod::AVD, AreaMethod::Geodesic, AreaMethod::PBMH,
           AreaMethod::BSW, AreaMethod::Adaptive })
    {
      CellOptions o;
      o.Method = method;
      std::vector<std::string> row = { Percent(
                                         Sum(cs.ComputeCells(ns, o).Area) / (4.0 * M_PI) - 1.0),
        Percent(Sum(cc.ComputeCells(nc, o).Area) / (M_PI * std::sqrt(2.0)) - 1.0),
        Percent(Sum(cr.ComputeCells(nr, o).Area) / (M_PI * std::sqrt(2.0)) - 1.0),
        Percent(Sum(ct.ComputeCells(nt, o).Area) / (4.0 * M_PI * M_PI * 0.4) - 1.0),
        Percent(Sum(ca.ComputeCells(na, o).Area) / (M_PI * (1.0 - 0.09)) - 1.0) };
      for (const Points& f : folds)
      {
        const Cloud cf(f, 20);
        row.push_back(Percent(Sum(cf.ComputeCells(cf.ComputeNormals(), o).Area) - 1.0));
      }
      Row(AreaName(method), row);
    }
  }

  // Delta f on the uniform sphere (Table 1): relative L2 / Linf.
  if (!scansOnly)
  {
    Header("Delta f on the unit sphere, 8k uniform points (relative L2 / Linf)", { "f = x", "f = x^2", "f = e^x" });
    const Points p = shapes::FibonacciSphere(n);
    const Cloud cloud(p, 20);
    const Normals normals = cloud.ComputeNormals();
    Eigen::MatrixXd f(n, 3), exact(n, 3);
    for (Index i = 0; i < n; ++i)
    {
      const double x = p(0, i);
      f.row(i) << x, x * x, std::exp(x);
      exact.row(i) << -2.0 * x, 2.0 - 6.0 * x * x, std::exp(x) * (1.0 - x * x - 2.0 * x);
    }
    const double h = Median(cloud.GetSpacing());
    for (const Method& m : Methods)
    {
      const Operator op = Build(cloud, normals, m);
      Eigen::MatrixXd d = ApplyLaplacian(op.S, op.Area, f);
      if (m.FiniteVolume)
      {
        d = GaussianSmooth(cloud.GetSearch(), op.Area, h * h, 9.0, d, cloud.GetSchedule());
      }
      std::vector<std::string> row;
      for (int c = 0; c < 3; ++c)
      {
        row.push_back(Percent(RelativeL2(op.Area, d.col(c), exact.col(c))) + " / " +
          Percent((d.col(c) - exact.col(c)).cwiseAbs().maxCoeff() / exact.col(c).cwiseAbs().maxCoeff()));
      }
      Row(m.Name, row);
    }
    std::printf("\n(finite volume: the pointwise mode, smoothed once with t_s = h^2)\n");
  }

  // Sphere eigenvalues (Figs. 5 and 7): mean / max relative error of l = 1..5.
  if (!scansOnly)
  {
    std::vector<Index> sizes = { 2000, 8000 };
    if (!quick)
    {
      sizes.push_back(32000);
    }
    std::vector<std::string> columns;
    for (const Index s : sizes)
    {
      columns.push_back("uniform " + std::to_string(s / 1000) + "k");
    }
    for (const char* c : { "random 8k", "non-uniform 8k", "noisy 8k (5 % of spacing)" })
    {
      columns.push_back(c);
    }
    Header("Sphere eigenvalues l = 1..5 (mean / max relative error)", columns);
    std::vector<Points> clouds;
    for (const Index s : sizes)
    {
      clouds.push_back(shapes::FibonacciSphere(s));
    }
    clouds.push_back(shapes::RandomSphere(n, 7));
    clouds.push_back(shapes::NonUniformSphere(n, 8));
    clouds.push_back(shapes::NoisySphere(n, 0.05, 9));
    const auto prepared = Prepare(std::move(clouds));
    for (const Method& m : Methods)
    {
      std::vector<std::string> row;
      for (std::size_t c = 0; c < prepared.size(); ++c)
      {
        const auto [mean, worst] = shapes::SphereEigenvalueErrors(Spectrum(Build(prepared[c]->C, prepared[c]->N, m), 36));
        row.push_back(Percent(mean) + " / " + Percent(worst));
        if (csv.is_open() && c < sizes.size())
        {
          csv << "convergence," << m.Name << "," << sizes[c] << "," << mean << "," << worst << "\n";
        }
      }
      Row(m.Name, row);
    }
  }

  // The heat kernel's one free parameter: t = KernelWidthFactor h^2 trades the smoothing bias
  // (grows with t) against the quadrature error of irregular samplings (shrinks with t).
  if (!scansOnly)
  {
    Header("Heat kernel (defaults otherwise) against its width t = factor h^2: eigenvalues l = 1..5 "
           "mean error, and Delta x relative L2, 8k spheres",
      { "uniform eigenvalues", "random eigenvalues", "non-uniform eigenvalues", "uniform Delta x" });
    const auto prepared =
      Prepare({ shapes::FibonacciSphere(n), shapes::RandomSphere(n, 7), shapes::NonUniformSphere(n, 8) });
    for (const double factor : { 0.5, 1.0, 2.0 })
    {
      Method m = Methods[0];
      m.Kernel.KernelWidthFactor = factor;
      std::vector<std::string> row;
      double deltaX = 0.0;
      for (std::size_t c = 0; c < prepared.size(); ++c)
      {
        const Operator op = Build(prepared[c]->C, prepared[c]->N, m);
        row.push_back(Percent(shapes::SphereEigenvalueErrors(Spectrum(op, 36)).first));
        if (c == 0)
        {
          const Eigen::VectorXd x = prepared[c]->P.row(0).transpose();
          deltaX = RelativeL2(op.Area, ApplyLaplacian(op.S, op.Area, x).col(0), -2.0 * x);
        }
      }
      row.push_back(Percent(deltaX));
      Row(factor == 0.5 ? "factor 0.5" : factor == 1.0 ? "factor 1 (default)" : "factor 2", row);
    }
    std::printf("\n(the trade the width makes: a larger t averages the pointwise quadrature noise out of "
                "Delta f but adds smoothing bias to the eigenvalues, about lambda t / 3; a smaller t "
                "lowers that bias on the uniform cloud while the irregular clouds' quadrature error "
                "grows faster. Factor 1 is the best compromise for the spectrum, which is what the "
                "filters mostly compute; the finite-volume operator has no such parameter)\n");
  }

  // Folded squares (Figs. 8-9): isometric, so the spectrum should not move; and Delta f along the
  // crease: f = u^2 in the unfolded coordinate u across the fold, Delta f = 2, RMS error relative
  // to 2 within one heat-kernel radius of the crease.
  if (!scansOnly)
  {
    const auto folds = Prepare({ shapes::FoldedSquare(101, 0.0),
      shapes::FoldedSquare(101, 30.0 * M_PI / 180.0), shapes::FoldedSquare(101, 70.0 * M_PI / 180.0),
      shapes::FoldedSquare(101, 120.0 * M_PI / 180.0) });
    Header("Square folded by 30° / 70° / 120°: largest drift of eigenvalues 1..10 from the flat square",
      { "30°", "70°", "120°" });
    for (const Method& m : Methods)
    {
      const Eigen::VectorXd reference = Spectrum(Build(folds[0]->C, folds[0]->N, m), 11);
      std::vector<std::string> row;
      for (std::size_t c = 1; c < folds.size(); ++c)
      {
        const Eigen::VectorXd values = Spectrum(Build(folds[c]->C, folds[c]->N, m), 11);
        double drift = 0.0;
        for (Index k = 1; k < 11; ++k)
        {
          drift = std::max(drift, std::abs(values[k] / reference[k] - 1.0));
        }
        row.push_back(Percent(drift));
      }
      Row(m.Name, row);
    }

    Header("Delta u^2 (u across the fold) within one kernel radius of the crease: RMS relative error",
      { "flat", "30°", "70°", "120°" });
    const double radius = 2.0 * std::sqrt(9.0 * folds[0]->C.KernelWidth(PaperKernel()));
    for (const Method& m : Methods)
    {
      std::vector<std::string> row;
      for (const auto& f : folds)
      {
        const Operator op = Build(f->C, f->N, m);
        row.push_back(Percent(shapes::FoldCreaseError(f->P, op.S, op.Area, radius)));
      }
      Row(m.Name, row);
    }
  }

  // Spectral reconstruction (Figs. 10-11) of a random torus.
  if (!scansOnly)
  {
    Header("Spectral reconstruction of an 8k random torus (R = 1, r = 0.4): mean / max distance to the input",
      { "10 bases", "50 bases", "200 bases" });
    const Points p = shapes::RandomTorus(n, 1.0, 0.4, 3);
    const Cloud cloud(p, 20);
    const Normals normals = cloud.ComputeNormals();
    const Eigen::MatrixXd x = p.transpose();
    for (const Method& m : Methods)
    {
      const Operator op = Build(cloud, normals, m);
      Eigen::MatrixXd basis;
      Spectrum(op, quick ? 50 : 200, &basis);
      std::vector<std::string> row;
      for (const Index b : { 10, 50, 200 })
      {
        if (b > basis.cols())
        {
          row.push_back("-");
          continue;
        }
        const Eigen::VectorXd d = (Reconstruct(basis.leftCols(b), op.Area, x) - x).rowwise().norm();
        char buffer[64];
        std::snprintf(buffer, sizeof(buffer), "%.4f / %.4f", d.mean(), d.maxCoeff());
        row.push_back(buffer);
        if (csv.is_open())
        {
          csv << "reconstruction," << m.Name << "," << b << "," << d.mean() << "," << d.maxCoeff() << "\n";
        }
      }
      Row(m.Name, row);
    }
  }
  // Real scans (Testing/Data/scans): the vertices as the cloud, the mesh as the reference (its
  // area, the spectrum of its cotan Laplacian with lumped mass, its vertex normals).
  if (!skeletonsOnly)
  {
    std::vector<std::string> names = { "bunny_1k8.ply", "dragon_5k.ply", "dragon_23k.ply",
      "dragon_100k.ply" };
    if (!quick)
    {
      names.push_back("dragon_437k.ply");
    }
    std::vector<std::string> columns = { "flipped normals" };
    for (const AreaMethod method : { AreaMethod::AVD, AreaMethod::Geodesic, AreaMethod::PBMH,
           AreaMethod::BSW, AreaMethod::Adaptive })
    {
      for (const char* op : { "FiniteVolume", "HeatKernel" })
      {
        columns.push_back(
          std::string(AreaName(method)) + ": area; " + op + " eigenvalues 1..10 mean / max");
      }
    }
    Header("Real scans against their meshes: total area error, eigenvalue errors against the "
           "mesh's cotan "
           "spectrum (lumped mass)",
      columns);
    for (const std::string& name : names)
    {
      scans::Mesh mesh;
      if (!scans::ReadMesh(scans::Directory() + "/" + name, mesh))
      {
        std::printf("| %s | not found in %s (run .ci/fetch-scans) |\n", name.c_str(),
          scans::Directory().c_str());
        continue;
      }
      const scans::Reference reference = scans::MeshReference(mesh);
      const Eigen::VectorXd exact = Spectrum({ reference.Mass, reference.Stiffness }, 11);
      const Cloud cloud(mesh.P, 20);
      const Normals normals = cloud.ComputeNormals();
      std::vector<std::string> row = { Percent(
        scans::FlippedFraction(normals, reference.VertexNormals)) };
      for (const AreaMethod method : { AreaMethod::AVD, AreaMethod::Geodesic, AreaMethod::PBMH,
             AreaMethod::BSW, AreaMethod::Adaptive })
      {
        for (const bool fv : { true, false })
        {
          const Operator op = Build(cloud, normals, { "", fv, method });
          const Eigen::VectorXd values = Spectrum(op, 11);
          double mean = 0.0, worst = 0.0;
          for (Index k = 1; k <= 10; ++k)
          {
            const double e = std::abs(values[k] / exact[k] - 1.0);
            mean += e / 10.0;
            worst = std::max(worst, e);
          }
          row.push_back(Percent(Sum(op.Area) / reference.Area - 1.0) + "; " + Percent(mean) +
                        " / " + Percent(worst));
        }
      }
      Row((name + " (" + std::to_string(mesh.P.cols()) + " points)").c_str(), row);
    }
  }
  // Skeletons (the paper's Fig. 12): Laplacian contraction on the finite-volume operator of each
  // area method's cells, then the curve skeleton (lboSkeleton.h, defaults, sample radius 3 h).
  // Sharp shapes with known medial curves: a square bar (its axis) and a Y of capsules (creases
  // where the arms meet); and the bunny scan (no reference curve: counts only).
  {
    Header("Skeletons (Fig. 12): nodes' distance to the true medial curve (mean / max, relative "
           "to the half-thickness), nodes, loops, branches, junctions",
      { "square bar (half-side 0.2, axis 1.6)", "Y of capsules (r = 0.2)", "bunny_1k8 (scan)" });
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double a = 0.2;
    Points bar(3, 4000);
    for (Index i = 0; i < bar.cols(); ++i)
    {
      // Four sides of 2a x 2 and two ends of 2a x 2a, uniform by area.
      const double pick = unit(rng) * (4 * 2 * a * 2 + 2 * 4 * a * a);
      const double u = (2 * unit(rng) - 1) * a, z = 2 * unit(rng) - 1;
      const int side = static_cast<int>(pick / (4 * a));
      if (side < 4)
      {
        const double s = side % 2 ? a : -a;
        bar.col(i) = side < 2 ? Eigen::Vector3d(s, u, z) : Eigen::Vector3d(u, s, z);
      }
      else
      {
        bar.col(i) = Eigen::Vector3d((2 * unit(rng) - 1) * a, u, side % 2 ? 1.0 : -1.0);
      }
    }
    const std::vector<shapes::Segment> barAxis = { { Eigen::Vector3d(0, 0, -(1 - a)),
      Eigen::Vector3d(0, 0, 1 - a) } };
    const std::vector<shapes::Segment> yAxes = shapes::YAxes(1.0);
    const Points y = shapes::CapsuleUnion(yAxes, 0.2, 4000, 5);
    scans::Mesh bunny;
    const bool haveBunny = scans::ReadMesh(scans::Directory() + "/bunny_1k8.ply", bunny);
    for (const AreaMethod method :
      { AreaMethod::AVD, AreaMethod::Geodesic, AreaMethod::PBMH, AreaMethod::Adaptive })
    {
      std::vector<std::string> row;
      for (int shape = 0; shape < 3; ++shape)
      {
        if (shape == 2 && !haveBunny)
        {
          row.push_back("not found (run .ci/fetch-scans)");
          continue;
        }
        const Points& p = shape == 0 ? bar : shape == 1 ? y : bunny.P;
        const Cloud cloud(p, 20);
        const Operator op = Build(cloud, cloud.ComputeNormals(), { "", true, method });
        ContractionResult contraction;
        const Status status = Contract(p, op.S, op.Area, {}, contraction);
        if (!status.Ok)
        {
          row.push_back(status.Message);
          continue;
        }
        SkeletonOptions options;
        options.SampleRadius = 3.0 * Median(cloud.GetSpacing());
        const CurveSkeleton skeleton = BuildCurveSkeleton(contraction.Contracted, op.S, options);
        const SkeletonTopology t = Topology(skeleton);
        char cell[160];
        std::string distance;
        if (shape < 2)
        {
          double mean = 0.0, worst = 0.0;
          for (Index k = 0; k < skeleton.Nodes.cols(); ++k)
          {
            const double d =
              shapes::CurveDistance(shape == 0 ? barAxis : yAxes, skeleton.Nodes.col(k)) / 0.2;
            mean += d / static_cast<double>(skeleton.Nodes.cols());
            worst = std::max(worst, d);
          }
          std::snprintf(cell, sizeof(cell), "%.3f / %.3f; ", mean, worst);
          distance = cell;
        }
        std::snprintf(cell, sizeof(cell), "%lld nodes, %lld loops, %lld branches, %lld junctions",
          static_cast<long long>(skeleton.Nodes.cols()), static_cast<long long>(t.Loops),
          static_cast<long long>(t.Branches), static_cast<long long>(t.Junctions));
        row.push_back(distance + cell);
      }
      Row((std::string("FiniteVolume+") + AreaName(method)).c_str(), row);
    }
  }
  return 0;
}
