// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: wall time of every stage of the operator and its spectrum on generated unit spheres,
// peak memory, nonzeros per row and threads, one configuration per child process (so that each
// peak RSS is its own). Not a test: it prints figures.
//
// usage: lboBenchmark [--sizes 8000,32000,128000,1000000] [--clouds uniform,random,noisy]
//                     [--threads 2] [--eigenpairs 36] [--operator fv|hk] [--factorization auto|ldlt]
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "vtkSMPTools.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace lbo;

namespace
{
struct Settings
{
  std::vector<long> Sizes{ 8000, 32000, 128000, 1000000 };
  std::vector<std::string> Clouds{ "uniform" };
  std::vector<int> Threads{ 2 };
  std::vector<long> Eigenpairs{ 36 };
  std::string Operator = "fv";
  std::string Factorization = "auto";
};

template <class T>
std::vector<T> Split(const char* text)
{
  std::vector<T> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ','))
  {
    std::stringstream one(item);
    T value;
    one >> value;
    out.push_back(value);
  }
  return out;
}

Points MakeCloud(const std::string& kind, Index n)
{
  if (kind == "random")
  {
    return shapes::RandomSphere(n, 17);
  }
  Points p = shapes::FibonacciSphere(n);
  if (kind == "noisy")
  {
    // Radial noise of 5 % of the spacing.
    std::mt19937_64 rng(5);
    std::normal_distribution<double> g(0.0, 0.05 * std::sqrt(4.0 * M_PI / static_cast<double>(n)));
    for (Index i = 0; i < n; ++i)
    {
      p.col(i) *= 1.0 + g(rng);
    }
  }
  return p;
}

double Seconds(std::chrono::steady_clock::time_point& t)
{
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

// One configuration, in the child process: prints one table row.
int Run(const Settings& s, const std::string& kind, long n, int threads, long nev)
{
  vtkSMPTools::Initialize(threads);
  const ParallelFor pfor = vtkLaplaceBeltramiInternals::MakeSchedule(nullptr);
  const Points p = MakeCloud(kind, n);
  auto t = std::chrono::steady_clock::now();
  const Cloud cloud(p, 20, pfor);
  const double tNeighbors = Seconds(t);
  const Normals normals = cloud.ComputeNormals();
  const double tNormals = Seconds(t);
  CellOptions cellOptions;
  cellOptions.Couplings = s.Operator == "fv";
  const Cells cells = cloud.ComputeCells(normals, cellOptions);
  const double tCells = Seconds(t);
  const SparseMatrix S =
    s.Operator == "fv" ? cloud.FiniteVolumeStiffness(cells) : cloud.HeatKernelStiffness(cells.Area);
  const double tAssembly = Seconds(t);

  double total = 0.0;
  for (const double a : cells.Area)
  {
    total += a;
  }
  EigenResult r;
  if (nev > 0)
  {
    EigenOptions options;
    options.NumberOfEigenpairs = nev;
    options.Factorization = s.Factorization == "ldlt" ? FactorizationType::SimplicialLDLT : FactorizationType::Automatic;
    r = SmallestEigenpairs(S, Eigen::Map<const Eigen::VectorXd>(cells.Area.data(), n), options);
    if (!r.Outcome.Ok)
    {
      std::printf("%-8s %8ld  eigensolve failed: %s\n", kind.c_str(), n, r.Outcome.Message.c_str());
      return 1;
    }
  }
  const double tEigen = Seconds(t);
  // The largest relative error of eigenvalues l = 1..5 (those computed) against l(l+1).
  const double worst = shapes::SphereEigenvalueErrors(r.Values).second;
  const double build = tNeighbors + tNormals + tCells + tAssembly;
  std::printf("%-8s %8ld %3d %4ld | %6.2f %6.2f %6.2f %6.2f | %7.2f %s| %6.2f %6.2f %5ld | %6.1f | %+.4f%% %.3f%%\n",
    kind.c_str(), n, threads, nev, tNeighbors, tNormals, tCells, tAssembly, build,
    build > 0 ? "" : "", r.Statistics.FactorizationSeconds, r.Statistics.IterationSeconds,
    static_cast<long>(r.Statistics.Operations), static_cast<double>(S.nonZeros()) / n,
    100.0 * (total / (4.0 * M_PI) - 1.0), 100.0 * worst);
  (void)tEigen;
  std::fflush(stdout);
  return 0;
}
}

int main(int argc, char* argv[])
{
  Settings s;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--sizes"))
      s.Sizes = Split<long>(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--clouds"))
      s.Clouds = Split<std::string>(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--threads"))
      s.Threads = Split<int>(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--eigenpairs"))
      s.Eigenpairs = Split<long>(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--operator"))
      s.Operator = argv[i + 1];
    else if (!std::strcmp(argv[i], "--factorization"))
      s.Factorization = argv[i + 1];
    else
    {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  // The benchmark picks the thread count itself: make the schedule keep it.
  setenv("VTK_SMP_BACKEND_IN_USE", "STDThread", 1);
  std::printf("operator %s, factorization %s (CHOLMOD %s), k = 20, unit sphere; times in seconds\n",
    s.Operator.c_str(), s.Factorization.c_str(), HaveCholmod() ? "available" : "not built");
  std::printf("%-8s %8s %3s %4s | %6s %6s %6s %6s | %7s | %6s %6s %5s | %6s | %8s %s\n", "cloud", "points",
    "thr", "nev", "neigh", "normal", "cells", "assem", "build", "factor", "eigen", "ops", "nnz/r",
    "area", "max err l=1..5 | peak RSS");
  for (const auto& kind : s.Clouds)
  {
    for (const long n : s.Sizes)
    {
      for (const int threads : s.Threads)
      {
        for (const long nev : s.Eigenpairs)
        {
          std::fflush(stdout);
          const pid_t child = fork();
          if (child == 0)
          {
            std::_Exit(Run(s, kind, n, threads, nev));
          }
          int status = 0;
          struct rusage usage;
          wait4(child, &status, 0, &usage);
          std::printf("%*s peak RSS %.2f GB\n", 8, "", usage.ru_maxrss / 1048576.0);
        }
      }
    }
  }
  return 0;
}
