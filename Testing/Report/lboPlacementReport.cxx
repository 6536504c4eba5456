// SPDX-License-Identifier: BSD-3-Clause
// The placements side by side (issue 25): every AreaMethod on the cases that tell them apart,
// clean and noisy spheres, folds (regular and jittered grids), cones with rim samples, the bunny
// scan and random subsets of the 100k dragon and the 437k scan, sunflower-sampled annulus and
// disk (Neumann eigenvalues), against analytic values or the mesh. k = 20,
// consistently oriented PCA normals, finite-volume operator for the eigenvalues; every other
// setting at its default. Prints one Markdown table, and the cost of the cell build.
//
// usage: lboPlacementReport [--dragon] [--timing N] [--only case,case]
// (cases: spheres, noisy, folds, cones, rims, bunny; --dragon adds the dragon scans)
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestScans.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <ctime>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

using namespace lbo;

namespace
{
const std::vector<std::pair<const char*, AreaMethod>> Placements = {
  { "AVD", AreaMethod::AVD },
  { "PBMH", AreaMethod::PBMH },
  { "BSW", AreaMethod::BSW },
  { "Geodesic", AreaMethod::Geodesic },
  { "Adaptive", AreaMethod::Adaptive },
};

double Sum(const std::vector<double>& v)
{
  return std::accumulate(v.begin(), v.end(), 0.0);
}

std::string Percent(double x)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%+.3f %%", 100.0 * x);
  return buffer;
}

Eigen::VectorXd Smallest(const SparseMatrix& s, const std::vector<double>& mass, Index nev)
{
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  const EigenResult r =
    SmallestEigenpairs(s, Eigen::Map<const Eigen::VectorXd>(mass.data(), s.rows()), options);
  if (!r.Outcome.Ok)
  {
    std::fprintf(stderr, "eigensolver: %s\n", r.Outcome.Message.c_str());
    return Eigen::VectorXd::Constant(nev, std::nan(""));
  }
  return r.Values;
}

// Mean relative error of eigenvalues 1..10 against a reference spectrum.
double MeanError(const Eigen::VectorXd& values, const Eigen::VectorXd& exact)
{
  double mean = 0.0;
  for (Index k = 1; k <= 10; ++k)
  {
    mean += std::abs(values[k] / exact[k] - 1.0) / 10.0;
  }
  return mean;
}

// One case: a cloud and what is measured on it with a given placement (one table cell).
struct Case
{
  std::string Name;
  std::string Target;
  std::function<std::string(AreaMethod)> Measure;
};

// A cloud with its neighbour structures and default normals, kept for every placement.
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

  Cells Build(AreaMethod method, bool couplings) const
  {
    CellOptions o;
    o.Method = method;
    o.Couplings = couplings;
    return this->C.ComputeCells(this->N, o);
  }
};

// The area error against `exact`.
Case AreaCase(const std::string& name, const std::string& target, Points p, double exact)
{
  auto prepared = std::make_shared<Prepared>(std::move(p));
  return { name, target, [prepared, exact](AreaMethod m) {
            return Percent(Sum(prepared->Build(m, false).Area) / exact - 1.0);
          } };
}

// The sphere's area error and its eigenvalues l = 1..5 (mean relative error, finite volume).
Case SphereCase(const std::string& name, const std::string& target, Points p)
{
  auto prepared = std::make_shared<Prepared>(std::move(p));
  return { name, target, [prepared](AreaMethod m) {
            const Cells cells = prepared->Build(m, true);
            const auto errors = shapes::SphereEigenvalueErrors(
              Smallest(prepared->C.FiniteVolumeStiffness(cells), cells.Area, 36));
            return Percent(Sum(cells.Area) / (4.0 * M_PI) - 1.0) + "; " + Percent(errors.first);
          } };
}

// A cloud of mesh vertices against the mesh's area and cotan spectrum (eigenvalues 1..10).
Case MeshCase(const std::string& name, const std::string& target, Points p, double area,
  const Eigen::VectorXd& exact)
{
  auto prepared = std::make_shared<Prepared>(std::move(p));
  return { name, target, [prepared, area, exact](AreaMethod m) {
            const Cells cells = prepared->Build(m, true);
            const Eigen::VectorXd values =
              Smallest(prepared->C.FiniteVolumeStiffness(cells), cells.Area, 11);
            return Percent(Sum(cells.Area) / area - 1.0) + "; " + Percent(MeanError(values, exact));
          } };
}

// A flat cloud with free rims: its area error and the largest relative error of its first seven
// non-zero Neumann eigenvalues (finite volume) against `exact`.
Case RimCase(const std::string& name, const std::string& target, Points p, double area,
  const double (&exact)[7])
{
  auto prepared = std::make_shared<Prepared>(std::move(p));
  return { name, target, [prepared, area, &exact](AreaMethod m) {
            const Cells cells = prepared->Build(m, true);
            const Eigen::VectorXd values =
              Smallest(prepared->C.FiniteVolumeStiffness(cells), cells.Area, 8);
            double largest = 0.0;
            for (Index k = 1; k <= 7; ++k)
            {
              largest = std::max(largest, std::abs(values[k] / exact[k - 1] - 1.0));
            }
            return Percent(Sum(cells.Area) / area - 1.0) + "; " + Percent(largest);
          } };
}

// The cell build's processor time (couplings on, as the finite-volume operator needs): one run.
double CellSeconds(const Prepared& prepared, AreaMethod method)
{
  const std::clock_t start = std::clock();
  const Cells cells = prepared.Build(method, true);
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

bool Wanted(const std::vector<std::string>& only, const std::string& key)
{
  return only.empty() || std::find(only.begin(), only.end(), key) != only.end();
}
}

int main(int argc, char* argv[])
{
  bool dragon = false;
  Index timing = 0;
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--dragon"))
      dragon = true;
    else if (!std::strcmp(argv[i], "--timing") && i + 1 < argc)
      timing = std::atol(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc)
    {
      std::string list = argv[++i];
      for (std::size_t start = 0, end; start <= list.size(); start = end + 1)
      {
        end = std::min(list.find(',', start), list.size());
        only.push_back(list.substr(start, end - start));
      }
    }
  }
  const Index n = 8000;
  // 1 % of the radius, in spacings of the 8k sphere (NoisySphere's unit).
  const double noise = 0.01 / std::sqrt(4.0 * M_PI / static_cast<double>(n));
  std::vector<Case> cases;
  if (Wanted(only, "spheres"))
  {
    cases.push_back(SphereCase("Fibonacci sphere 8k: area; eigenvalues l=1..5", "0.01 %",
      shapes::FibonacciSphere(n)));
    cases.push_back(SphereCase("random sphere 8k: area; eigenvalues", "", shapes::RandomSphere(n, 7)));
    cases.push_back(AreaCase("random torus 8k: area", "", shapes::RandomTorus(n, 1.0, 0.4, 3),
      4.0 * M_PI * M_PI * 0.4));
  }
  if (Wanted(only, "noisy"))
  {
    for (const unsigned seed : { 9u, 10u })
    {
      cases.push_back(SphereCase("sphere 8k, noise 1 % R (seed " + std::to_string(seed) +
          "): area; eigenvalues l=1..5",
        "0.2 %; AVD's", shapes::NoisySphere(n, noise, seed)));
    }
    cases.push_back(SphereCase("random sphere 8k, noise 1 % R: area; eigenvalues", "",
      shapes::NoisyRandomSphere(n, 0.01, 12)));
  }
  if (Wanted(only, "folds"))
  {
    for (const double degrees : { 30.0, 70.0, 120.0 })
    {
      const std::string d = std::to_string(static_cast<int>(degrees));
      cases.push_back(AreaCase("fold " + d + "°, 101² grid: area", "0.2 %",
        shapes::FoldedSquare(101, degrees * M_PI / 180.0), 1.0));
      cases.push_back(AreaCase("fold " + d + "°, jittered ±0.2 h: area", "0.2 %",
        shapes::JitteredFoldedSquare(101, degrees * M_PI / 180.0, 0.2, 5), 1.0));
    }
  }
  if (Wanted(only, "cones"))
  {
    cases.push_back(AreaCase("cone 8k, README's rim samples: area", "0.35 %", shapes::RimCone(n),
      M_PI * std::sqrt(2.0)));
    cases.push_back(AreaCase("cone 8k, golden angle to the rim: area", "0.35 %",
      shapes::FibonacciCone(n), M_PI * std::sqrt(2.0)));
  }
  if (Wanted(only, "rims"))
  {
    static const double disk[7] = { shapes::DiskNeumann[0], shapes::DiskNeumann[1],
      shapes::DiskNeumann[2], shapes::DiskNeumann[3], shapes::DiskNeumann[4],
      shapes::DiskNeumann[5], shapes::DiskNeumann[6] };
    cases.push_back(RimCase("annulus ½ ≤ r ≤ 1, sunflower 9k: area; Neumann eigenvalues 1..7, largest",
      "–; 0.6 %", shapes::SunflowerAnnulus(9000, 0.5), 0.75 * M_PI, shapes::HalfAnnulusNeumann));
    cases.push_back(RimCase("disk, sunflower 9k: area; Neumann eigenvalues 1..7, largest", "",
      shapes::SunflowerAnnulus(9000, 0.0), M_PI, disk));
  }
  scans::Mesh bunny;
  if (Wanted(only, "bunny") && scans::ReadMesh(scans::Directory() + "/bunny_1k8.ply", bunny))
  {
    const scans::Reference r = scans::MeshReference(bunny);
    cases.push_back(MeshCase("bunny 1839: area; eigenvalues k=1..10", "0.5 %; 1 %", bunny.P, r.Area,
      Smallest(r.Stiffness, r.Mass, 11)));
  }
  scans::Mesh whole;
  if (dragon && scans::ReadMesh(scans::Directory() + "/dragon_100k.ply", whole))
  {
    const scans::Reference r = scans::MeshReference(whole);
    const Eigen::VectorXd exact = Smallest(r.Stiffness, r.Mass, 11);
    cases.push_back(MeshCase("dragon 100k: area; eigenvalues k=1..10", "0.5 %; 1 %", whole.P,
      r.Area, exact));
    for (const Index count : { 25000, 40000 })
    {
      cases.push_back(MeshCase("dragon, " + std::to_string(count / 1000) +
          "k random vertices vs the 100k mesh: area; eigenvalues",
        "0.5 %; 1 %", shapes::RandomColumns(whole.P, count, 13), r.Area, exact));
    }
    for (const unsigned seed : { 13u, 14u })
    {
      cases.push_back(MeshCase("dragon, 20k random vertices (seed " + std::to_string(seed) +
          ") vs the 100k mesh: area; eigenvalues",
        "0.5 %; 1 %", shapes::RandomColumns(whole.P, 20000, seed), r.Area, exact));
    }
  }
  scans::Mesh scan;
  if (dragon && scans::ReadMesh(scans::Directory() + "/dragon_437k.ply", scan))
  {
    const scans::Reference r = scans::MeshReference(scan);
    const Eigen::VectorXd exact = Smallest(r.Stiffness, r.Mass, 11);
    for (const unsigned seed : { 13u, 14u })
    {
      cases.push_back(MeshCase("dragon scan, 20k random vertices (seed " + std::to_string(seed) +
          ") vs the 437k mesh: area; eigenvalues",
        "0.5 %; 1 %", shapes::RandomColumns(scan.P, 20000, seed), r.Area, exact));
    }
  }
  std::printf("| case | target |");
  for (const auto& p : Placements)
  {
    std::printf(" %s |", p.first);
  }
  std::printf("\n|---|---|");
  for (std::size_t k = 0; k < Placements.size(); ++k)
  {
    std::printf("---|");
  }
  std::printf("\n");
  for (const Case& c : cases)
  {
    std::printf("| %s | %s |", c.Name.c_str(), c.Target.c_str());
    for (const auto& p : Placements)
    {
      std::printf(" %s |", c.Measure(p.second).c_str());
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  if (timing > 0)
  {
    const Prepared sphere(shapes::FibonacciSphere(timing));
    const Prepared random(shapes::RandomSphere(timing, 3));
    for (const Prepared* p : { &sphere, &random })
    {
      // Interleaved, best of 5 each: the machine is shared, and the least disturbed run is the cost.
      double avd = 1e300, adaptive = 1e300, geodesic = 1e300;
      for (int r = 0; r < 5; ++r)
      {
        avd = std::min(avd, CellSeconds(*p, AreaMethod::AVD));
        adaptive = std::min(adaptive, CellSeconds(*p, AreaMethod::Adaptive));
        geodesic = std::min(geodesic, CellSeconds(*p, AreaMethod::Geodesic));
      }
      std::printf("\ncells of %ld %s points (couplings on, serial, CPU time, best of 5): AVD %.3f s, "
                  "Geodesic %.3f s, Adaptive %.3f s (%.3f of AVD)\n",
        static_cast<long>(timing), p == &sphere ? "Fibonacci" : "random", avd, geodesic, adaptive,
        adaptive / avd);
    }
  }
  return 0;
}
