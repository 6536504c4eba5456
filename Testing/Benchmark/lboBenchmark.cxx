// SPDX-License-Identifier: BSD-3-Clause
// Benchmark: wall time of every stage of the operator and its spectrum on generated unit spheres,
// peak memory, nonzeros per row and threads, one configuration per child process (so that each
// peak RSS is its own). Not a test: it prints figures.
//
// usage: lboBenchmark [--sizes 8000,32000,128000,1000000] [--clouds uniform,random,noisy]
//                     [--threads 2] [--eigenpairs 36] [--operator fv|hk] [--factorization auto|ldlt]
//                     [--eigensolver block,single,spectra] [--ply FILE] [--pairs-per-slice P]
//                     [--pipeline 1] [--orderings auto,cholmod]
//                     [--block-size B] [--max-basis M] [--area avd|adaptive|geodesic]
//                     [--precision double|float] [--values FILE]
// --ply runs on the vertices of an ASCII PLY file (x y z first on every vertex line) instead of
// generated spheres (the sphere columns "area" and "max err" then mean nothing).
// --pairs-per-slice sets EigenOptions::PairsPerSlice for "block" (0: automatic); "single" is the
// block solver with a single shift whatever the number of pairs. --block-size and --max-basis set
// EigenOptions::BlockSize and MaxBasis (defaults 8 and 0, automatic); with slicing or either set a
// second line splits the eigensolve into factorizations, solves and the rest of the iteration.
// With several eigensolvers, each configuration runs them in turn (each in its own process) and
// the later rows print their eigensolve time as a ratio to the first one's.
// --orderings sets EigenOptions::Ordering (auto: Automatic, coordinates, cholmod; the points are
// always given); with several, every eigensolver runs with each in turn, as above. Every row is
// followed by its factorization: the ordering used, the analysis (ordering and symbolic), the
// numeric factorizations, the solve time per right-hand side, the entries in L and the
// factorization's flops (CHOLMOD's count: its cost whatever the machine's load).
// --area sets the cells' AreaMethod (default avd; the filters' default is adaptive), in the core rows and
// the pipeline: the cost of a placement is its "cells" column against avd's, run after run.
// --pipeline 1 also runs, after each configuration's core row and in a process of its own, the
// chained VTK filters Normals -> AreaElements -> Operator (mean curvature) and, with eigenpairs,
// AreaElements -> Eigenvectors (finite volume, the first solver) on the same cloud, and prints
// every filter's time against the core stages it corresponds to, and the chained build
// (Normals + AreaElements + Operator) against its floor: a bare 20-NN search of the same cloud
// in the same process (the tree and the queries, nothing else).
// The pipeline's Eigenvectors filter takes --pairs-per-slice and --precision (its
// EigenvectorPrecision, default double); its peak RSS is that of its process.
// --values writes the eigenvalues of the first core run, one per line with 17 digits, to FILE,
// so that runs of different builds or slice sizes can be compared.
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboTestShapes.h"
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "vtkCallbackCommand.h"
#include "vtkFieldData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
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
  std::vector<std::string> Eigensolvers{ "block" };
  std::vector<std::string> Orderings{ "auto" };
  std::string Ply;
  long PairsPerSlice = 0;
  long BlockSize = 8;
  long MaxBasis = 0;
  bool Pipeline = false;
  std::string Area = "avd";
  std::string Precision = "double";
  std::string Values;
};

AreaMethod MethodOf(const Settings& s)
{
  return s.Area == "adaptive" ? AreaMethod::Adaptive
    : s.Area == "geodesic"    ? AreaMethod::Geodesic
                              : AreaMethod::AVD;
}

// What a core run reports to the parent, in seconds: the stages of the benchmark's row and, with
// --pipeline, the cells without couplings (the area elements alone).
enum CoreTime
{
  CoreEigen,
  CoreValues,
  CoreNeighbors,
  CoreNormals,
  CoreAreaCells,
  CoreCells,
  CoreAssembly,
  CoreTimes
};

// The vertices of an ASCII PLY file (x, y, z the first three properties of a vertex), empty when
// the file cannot be read.
Points ReadPlyVertices(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  long count = -1;
  while (std::getline(in, line) && line.rfind("end_header", 0) != 0)
  {
    std::istringstream words(line);
    std::string a, b;
    words >> a >> b;
    if (a == "element" && b == "vertex")
    {
      words >> count;
    }
  }
  if (!in || count <= 0)
  {
    return Points();
  }
  Points p(3, count);
  for (long i = 0; i < count && std::getline(in, line); ++i)
  {
    std::istringstream words(line);
    words >> p(0, i) >> p(1, i) >> p(2, i);
    if (!words)
    {
      return Points();
    }
  }
  return p;
}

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

Points MakeCloud(const Settings& s, const std::string& kind, Index n)
{
  if (kind == "ply")
  {
    return ReadPlyVertices(s.Ply);
  }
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

// The CPU time of the process (all its threads) so far: under load, the figure to compare.
double CpuSeconds()
{
  timespec now;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double Seconds(std::chrono::steady_clock::time_point& t)
{
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

// One configuration, in the child process: prints one table row.
int Run(const Settings& s, const std::string& kind, long n, int threads, long nev,
  const std::string& solver, const std::string& ordering, int pipe)
{
  vtkSMPTools::Initialize(threads);
  const ParallelFor pfor = vtkLaplaceBeltramiInternals::MakeSchedule(nullptr);
  const Points p = MakeCloud(s, kind, n);
  auto t = std::chrono::steady_clock::now();
  const Cloud cloud(p, 20, pfor);
  const double tNeighbors = Seconds(t);
  const Normals normals = cloud.ComputeNormals();
  const double tNormals = Seconds(t);
  double tAreaCells = 0.0;
  if (s.Pipeline)
  {
    // The area elements alone, as vtkLaplaceBeltramiAreaElements computes them.
    CellOptions areaOptions;
    areaOptions.Method = MethodOf(s);
    const Cells areas = cloud.ComputeCells(normals, areaOptions);
    tAreaCells = Seconds(t);
  }
  CellOptions cellOptions;
  cellOptions.Method = MethodOf(s);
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
    // "single": the block solver with one shift whatever the number of pairs.
    options.PairsPerSlice =
      solver == "single" ? std::numeric_limits<Index>::max() : s.PairsPerSlice;
    options.Eigensolver = solver == "spectra" ? EigensolverType::Spectra : EigensolverType::Block;
    options.BlockSize = s.BlockSize;
    options.MaxBasis = s.MaxBasis;
    options.Schedule = pfor;
    options.Coordinates = &p;
    options.Ordering = ordering == "cholmod" ? OrderingType::Cholmod
      : ordering == "coordinates"            ? OrderingType::Coordinates
                                             : OrderingType::Automatic;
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
  std::printf("%-8s %8ld %3d %4ld %-7s | %6.2f %6.2f %6.2f %6.2f | %7.2f %s| %6.2f %6.2f %5ld | %6.1f | %+.4f%% %.3f%%\n",
    kind.c_str(), n, threads, nev, solver.c_str(), tNeighbors, tNormals, tCells, tAssembly, build,
    build > 0 ? "" : "", r.Statistics.FactorizationSeconds, r.Statistics.IterationSeconds,
    static_cast<long>(r.Statistics.Operations), static_cast<double>(S.nonZeros()) / n,
    100.0 * (total / (4.0 * M_PI) - 1.0), 100.0 * worst);
  if (nev > 0)
  {
    const EigenStatistics& e = r.Statistics;
    std::printf("%*s factorization, ordering %s (asked %s): analysis %.2f s, factorization %.2f s, "
                "together %.2f s; solve %.2f ms per right-hand side (%ld); %.2fM entries in L, "
                "%.1f Gflop\n",
      8, "", e.Ordering == OrderingType::Coordinates ? "coordinates" : "cholmod", ordering.c_str(),
      e.AnalysisSeconds, e.FactorizationSeconds - e.AnalysisSeconds, e.FactorizationSeconds,
      e.Operations > 0 ? 1000.0 * e.SolveSeconds / static_cast<double>(e.Operations) : 0.0,
      static_cast<long>(e.Operations), e.FactorEntries / 1e6, e.FactorFlops / 1e9);
  }
  if (r.Statistics.Slices > 0 || s.BlockSize != 8 || s.MaxBasis != 0)
  {
    // Where the eigensolve went: factorizations, solves, and the rest of the iteration
    // (orthogonalization, projected problems, rotations).
    std::printf("%*s %ld slices, %ld factorizations %.1f s, solves %.1f s, orthogonalization "
                "and projections %.1f s (%.0fk basis columns read), block %ld, max basis %ld\n",
      8, "", static_cast<long>(r.Statistics.Slices), static_cast<long>(r.Statistics.Factorizations),
      r.Statistics.FactorizationSeconds, r.Statistics.SolveSeconds,
      r.Statistics.IterationSeconds - r.Statistics.SolveSeconds,
      static_cast<double>(r.Statistics.BasisReads) / 1000.0, s.BlockSize, s.MaxBasis);
  }
  std::fflush(stdout);
  // The eigensolve time and the eigenvalues go back to the parent for the comparison.
  const double head[CoreTimes] = { tEigen, static_cast<double>(r.Values.size()), tNeighbors,
    tNormals, tAreaCells, tCells, tAssembly };
  bool ok = write(pipe, head, sizeof(head)) == sizeof(head);
  ok = ok && write(pipe, r.Values.data(), sizeof(double) * r.Values.size()) ==
      static_cast<ssize_t>(sizeof(double) * r.Values.size());
  return ok ? 0 : 1;
}

// What a pipeline run reports to the parent, in seconds (then the eigenvalues).
enum PipelineTime
{
  FilterFloor,
  FilterFloorCpu,
  FilterChainCpu,
  FilterNormals,
  FilterAreas,
  FilterOperator,
  FilterEigenBuild,
  FilterEigen,
  FilterValues,
  FilterTimes
};

// Records when the Eigenvectors filter starts its eigensolve (the progress text "factorization").
struct EigensolveStart
{
  std::chrono::steady_clock::time_point Time;
  bool Seen = false;
};

void OnProgress(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* start = static_cast<EigensolveStart*>(clientData);
  const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
  if (!start->Seen && text && !std::strcmp(text, "factorization"))
  {
    start->Time = std::chrono::steady_clock::now();
    start->Seen = true;
  }
}

// The chain's stage table: every filter's stages as its progress reports them (the progress text
// and value at which a stage starts), with the CPU time (both threads) and wall time of each.
struct StageClock
{
  struct Stage
  {
    std::string Name;
    double Cpu = 0.0, Wall = 0.0;
  };
  std::vector<Stage> Stages;
  std::string Current;
  double CpuStart = 0.0;
  std::chrono::steady_clock::time_point WallStart;

  void Mark(const std::string& name)
  {
    const double cpu = CpuSeconds();
    const auto now = std::chrono::steady_clock::now();
    if (!this->Current.empty())
    {
      this->Stages.push_back({ this->Current, cpu - this->CpuStart,
        std::chrono::duration<double>(now - this->WallStart).count() });
    }
    this->Current = name;
    this->CpuStart = cpu;
    this->WallStart = now;
  }
};

void OnStage(vtkObject* caller, unsigned long, void* clientData, void*)
{
  auto* clock = static_cast<StageClock*>(clientData);
  auto* filter = static_cast<vtkAlgorithm*>(caller);
  const char* text = filter->GetProgressText();
  char name[160];
  std::snprintf(name, sizeof(name), "%s: %s at %.2f",
    filter->GetClassName() + std::strlen("vtkLaplaceBeltrami"), text ? text : "(start)",
    filter->GetProgress());
  if (clock->Current != name)
  {
    clock->Mark(name);
  }
}

// The chained filters on the cloud of Run, in the child process: each Update() runs one filter
// (its input is up to date by then).
int RunPipeline(const Settings& s, const std::string& kind, long n, int threads, long nev,
  int pipe)
{
  vtkSMPTools::Initialize(threads);
  const Points p = MakeCloud(s, kind, n);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(p.cols());
  std::copy(p.data(), p.data() + p.size(), static_cast<double*>(points->GetVoidPointer(0)));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkLaplaceBeltramiNormals> normals;
  normals->SetInputData(cloud);
  vtkNew<vtkLaplaceBeltramiAreaElements> areas;
  areas->SetInputConnection(normals->GetOutputPort());
  vtkNew<vtkLaplaceBeltramiOperator> curvature;
  curvature->SetInputConnection(areas->GetOutputPort());
  curvature->SetComputeMeanCurvature(true);
  curvature->SetAreaMethod(static_cast<int>(MethodOf(s)));
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  eigen->SetInputConnection(areas->GetOutputPort());
  eigen->SetNumberOfEigenpairs(static_cast<int>(nev));
  eigen->SetPairsPerSlice(static_cast<int>(s.PairsPerSlice));
  if (s.Precision == "float")
  {
    eigen->SetEigenvectorPrecisionToFloat();
  }
  areas->SetAreaMethod(static_cast<int>(MethodOf(s)));
  eigen->SetAreaMethod(static_cast<int>(MethodOf(s)));
  if (s.Eigensolvers[0] == "spectra")
  {
    eigen->SetEigensolverToSpectra();
  }
  EigensolveStart start;
  vtkNew<vtkCallbackCommand> watch;
  watch->SetCallback(OnProgress);
  watch->SetClientData(&start);
  eigen->AddObserver(vtkCommand::ProgressEvent, watch);

  // The floor: the tree and the 20-NN queries on the distinct points (a unit sphere has no
  // coincident ones), with the filters' schedule, freed before the filters run.
  StageClock clock;
  vtkNew<vtkCallbackCommand> stages;
  stages->SetCallback(OnStage);
  stages->SetClientData(&clock);
  vtkAlgorithm* chain[] = { normals, areas, curvature };
  for (vtkAlgorithm* filter : chain)
  {
    filter->AddObserver(vtkCommand::ProgressEvent, stages);
  }
  auto t = std::chrono::steady_clock::now();
  double cpu = CpuSeconds();
  {
    const NeighborSearch search(p);
    const KnnGraph graph =
      BuildKnnGraph(search, 20, vtkLaplaceBeltramiInternals::MakeSchedule(nullptr));
  }
  const double tFloor = Seconds(t);
  const double cpuFloor = CpuSeconds() - cpu;
  cpu = CpuSeconds();
  normals->Update();
  const double tNormals = Seconds(t);
  areas->Update();
  const double tAreas = Seconds(t);
  curvature->Update();
  const double tOperator = Seconds(t);
  const double cpuChain = CpuSeconds() - cpu;
  clock.Mark("");
  std::printf("%*s the chain's stages (progress text and value at their start), %ld points:\n",
    8, "", n);
  std::printf("%*s %-44s %8s %8s\n", 8, "", "filter: stage", "CPU s", "wall s");
  for (const auto& stage : clock.Stages)
  {
    std::printf("%*s %-44s %8.2f %8.2f\n", 8, "", stage.Name.c_str(), stage.Cpu, stage.Wall);
  }
  std::fflush(stdout);
  const auto eigenStart = t;
  if (nev > 0)
  {
    eigen->Update();
  }
  const double tEigen = Seconds(t);
  const double tBuild =
    start.Seen ? std::chrono::duration<double>(start.Time - eigenStart).count() : 0.0;
  vtkDataArray* values =
    nev > 0 ? eigen->GetOutput()->GetFieldData()->GetArray("Eigenvalues") : nullptr;
  const long count = values ? values->GetNumberOfTuples() : 0;
  const bool curved = curvature->GetOutput()->GetPointData()->GetArray("MeanCurvature") != nullptr;
  std::vector<double> out = { tFloor, cpuFloor, cpuChain, tNormals, tAreas,
    curved ? tOperator : -1.0, tBuild, tEigen, static_cast<double>(count) };
  for (long k = 0; k < count; ++k)
  {
    out.push_back(values->GetComponent(k, 0));
  }
  const ssize_t bytes = static_cast<ssize_t>(sizeof(double) * out.size());
  return write(pipe, out.data(), bytes) == bytes && count == nev ? 0 : 1;
}

// The eigenvalues, one per line with 17 significant digits (--values).
void WriteValues(const std::string& path, const std::vector<double>& values)
{
  if (FILE* f = std::fopen(path.c_str(), "w"))
  {
    for (const double v : values)
    {
      std::fprintf(f, "%.17g\n", v);
    }
    std::fclose(f);
  }
}

// Runs the chained filters in a child process and prints each against the core stages of `core`
// (CoreTime, from Run on the same cloud) it corresponds to.
void ComparePipeline(const Settings& s, const std::string& kind, long n, int threads, long nev,
  const double* core, const std::vector<double>& coreValues)
{
  std::fflush(stdout);
  int fds[2];
  if (pipe(fds) != 0)
  {
    return;
  }
  const pid_t child = fork();
  if (child == 0)
  {
    close(fds[0]);
    std::_Exit(RunPipeline(s, kind, n, threads, nev, fds[1]));
  }
  close(fds[1]);
  std::vector<double> got(FilterTimes + static_cast<size_t>(nev), 0.0);
  const ssize_t want = static_cast<ssize_t>(sizeof(double) * got.size());
  ssize_t have = 0;
  for (ssize_t r = 1; have < want && r > 0; have += r)
  {
    r = read(fds[0], reinterpret_cast<char*>(got.data()) + have, static_cast<size_t>(want - have));
  }
  close(fds[0]);
  int status = 0;
  struct rusage usage;
  wait4(child, &status, 0, &usage);
  if (have != want || status != 0)
  {
    std::printf("%*s chained filters failed\n", 8, "");
    return;
  }
  double worst = 0.0;
  for (long k = 0; k < nev; ++k)
  {
    const double scale = std::abs(coreValues[k]) + (nev > 1 ? coreValues[1] : 1.0);
    worst = std::max(worst, std::abs(got[FilterTimes + k] - coreValues[k]) / scale);
  }
  const double build = core[CoreNeighbors] + core[CoreCells] + core[CoreAssembly];
  const double filterSolve = got[FilterEigen] - got[FilterEigenBuild];
  struct Row
  {
    const char* Filter;
    const char* Core;
    double FilterTime, CoreTime;
  };
  std::vector<Row> rows = {
    { "Normals", "neigh + normal", got[FilterNormals], core[CoreNeighbors] + core[CoreNormals] },
    { "AreaElements", "neigh + cells (areas only)", got[FilterAreas],
      core[CoreNeighbors] + core[CoreAreaCells] },
    { "Operator (mean curvature)", "neigh + cells + assem", got[FilterOperator], build },
  };
  if (nev > 0)
  {
    rows.push_back(
      { "Eigenvectors to its eigensolve", "neigh + cells + assem", got[FilterEigenBuild], build });
    rows.push_back({ "Eigenvectors' eigensolve and output", "eigensolve", filterSolve,
      core[CoreEigen] });
    rows.push_back({ "Eigenvectors", "neigh + cells + assem + eigensolve", got[FilterEigen],
      build + core[CoreEigen] });
    rows.push_back({ "Normals, AreaElements, Eigenvectors",
      "neigh + normal + cells + assem + eigensolve",
      got[FilterNormals] + got[FilterAreas] + got[FilterEigen],
      build + core[CoreNormals] + core[CoreEigen] });
  }
  std::printf("%*s chained filters, %s %ld points, %d threads, %ld pairs (peak RSS %.2f GB, "
              "eigenvalues equal to the core's to %.1e):\n",
    8, "", kind.c_str(), n, threads, nev, usage.ru_maxrss / 1048576.0, worst);
  std::printf("%*s %-36s %-44s %8s %8s %7s\n", 8, "", "filter", "core stages", "core s",
    "filter s", "ratio");
  for (const auto& row : rows)
  {
    std::printf("%*s %-36s %-44s %8.2f %8.2f %6.2fx\n", 8, "", row.Filter, row.Core, row.CoreTime,
      row.FilterTime, row.CoreTime > 0.0 ? row.FilterTime / row.CoreTime : 0.0);
  }
  // The chained build against the floor (targets of issue 30: at most 8 s at 1M, at most 5x).
  const double chain = got[FilterNormals] + got[FilterAreas] + got[FilterOperator];
  std::printf("%*s chained build Normals + AreaElements + Operator (mean curvature) %.2f s, "
              "bare 20-NN search %.2f s: %.2fx the floor; CPU time (both threads, the figure "
              "under load) %.2f s against %.2f s: %.2fx%s\n",
    8, "", chain, got[FilterFloor], got[FilterFloor] > 0.0 ? chain / got[FilterFloor] : 0.0,
    got[FilterChainCpu], got[FilterFloorCpu],
    got[FilterFloorCpu] > 0.0 ? got[FilterChainCpu] / got[FilterFloorCpu] : 0.0,
    got[FilterOperator] < 0.0 ? " (the Operator gave no MeanCurvature)" : "");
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
    else if (!std::strcmp(argv[i], "--eigensolver"))
      s.Eigensolvers = Split<std::string>(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--orderings"))
      s.Orderings = Split<std::string>(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--pairs-per-slice"))
      s.PairsPerSlice = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--pipeline"))
      s.Pipeline = std::atoi(argv[i + 1]) != 0;
    else if (!std::strcmp(argv[i], "--block-size"))
      s.BlockSize = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--max-basis"))
      s.MaxBasis = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--area"))
      s.Area = argv[i + 1];
    else if (!std::strcmp(argv[i], "--ply"))
      s.Ply = argv[i + 1];
    else if (!std::strcmp(argv[i], "--precision"))
      s.Precision = argv[i + 1];
    else if (!std::strcmp(argv[i], "--values"))
      s.Values = argv[i + 1];
    else
    {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (!s.Ply.empty())
  {
    const Points p = ReadPlyVertices(s.Ply);
    if (p.cols() == 0)
    {
      std::fprintf(stderr, "cannot read the vertices of %s\n", s.Ply.c_str());
      return 2;
    }
    s.Clouds = { "ply" };
    s.Sizes = { static_cast<long>(p.cols()) };
  }
  // The benchmark picks the thread count itself: make the schedule keep it.
  setenv("VTK_SMP_BACKEND_IN_USE", "STDThread", 1);
  std::printf("operator %s, factorization %s (CHOLMOD %s), k = 20, unit sphere; times in seconds\n",
    s.Operator.c_str(), s.Factorization.c_str(), HaveCholmod() ? "available" : "not built");
  std::printf("%-8s %8s %3s %4s %-7s | %6s %6s %6s %6s | %7s | %6s %6s %5s | %6s | %8s %s\n", "cloud", "points",
    "thr", "nev", "solver", "neigh", "normal", "cells", "assem", "build", "factor", "eigen", "ops", "nnz/r",
    "area", "max err l=1..5 | peak RSS");
  for (const auto& kind : s.Clouds)
  {
    for (const long n : s.Sizes)
    {
      for (const int threads : s.Threads)
      {
        for (const long nev : s.Eigenpairs)
        {
          double firstTime = 0.0;
          std::vector<double> firstValues;
          std::vector<std::pair<std::string, std::string>> runs; // solver, ordering
          for (const auto& solver : s.Eigensolvers)
          {
            for (const auto& ordering : s.Orderings)
            {
              runs.emplace_back(solver, ordering);
            }
          }
          for (size_t e = 0; e < runs.size(); ++e)
          {
            std::fflush(stdout);
            int fds[2];
            if (pipe(fds) != 0)
            {
              return 1;
            }
            const pid_t child = fork();
            if (child == 0)
            {
              close(fds[0]);
              std::_Exit(Run(s, kind, n, threads, nev, runs[e].first, runs[e].second, fds[1]));
            }
            close(fds[1]);
            double head[CoreTimes] = {};
            std::vector<double> values;
            if (read(fds[0], head, sizeof(head)) == sizeof(head))
            {
              values.resize(static_cast<size_t>(head[CoreValues]));
              const ssize_t want = static_cast<ssize_t>(sizeof(double) * values.size());
              if (read(fds[0], values.data(), want) != want)
              {
                values.clear();
              }
            }
            close(fds[0]);
            int status = 0;
            struct rusage usage;
            wait4(child, &status, 0, &usage);
            std::printf("%*s peak RSS %.2f GB, eigensolve %.2f s", 8, "", usage.ru_maxrss / 1048576.0,
              head[CoreEigen]);
            if (e == 0)
            {
              firstTime = head[CoreEigen];
              firstValues = values;
              if (!s.Values.empty())
              {
                WriteValues(s.Values, values);
              }
            }
            else if (firstTime > 0.0 && values.size() == firstValues.size())
            {
              // Largest eigenvalue difference relative to (|lambda| + lambda_1), the solvers'
              // convergence scale.
              double worst = 0.0;
              for (size_t k = 0; k < values.size(); ++k)
              {
                const double scale = std::abs(firstValues[k]) + (values.size() > 1 ? firstValues[1] : 1.0);
                worst = std::max(worst, std::abs(values[k] - firstValues[k]) / scale);
              }
              std::printf(" = %.2fx %s/%s's; eigenvalues equal to %.1e",
                head[CoreEigen] / firstTime, runs[0].first.c_str(), runs[0].second.c_str(), worst);
            }
            std::printf("\n");
            if (e == 0 && s.Pipeline && values.size() == static_cast<size_t>(nev))
            {
              ComparePipeline(s, kind, n, threads, nev, head, values);
            }
          }
        }
      }
    }
  }
  return 0;
}
