// SPDX-License-Identifier: BSD-3-Clause
// The time of vtkLaplaceBeltramiCorrespondence on two disjoint random samplings of the 100k
// dragon scan (30 000 points each by default; the second rotated, moved and scaled by 1.3), at
// its defaults, both eigenbases included, and the error of the map (in units of sqrt(source
// area), as RealScans.DragonCorrespondence measures it). Not a test.
//   lboCorrespondenceBenchmark [--ply path] [--points n] [--bases-end k] [--runs r]
#include "vtkLaplaceBeltramiCorrespondence.h"

#include "lboTestScans.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <random>

namespace
{
vtkSmartPointer<vtkPolyData> Cloud(const lbo::Points& p)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(p.cols());
  for (lbo::Index i = 0; i < p.cols(); ++i)
  {
    points->SetPoint(i, p(0, i), p(1, i), p(2, i));
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  return cloud;
}
}

int main(int argc, char* argv[])
{
  std::string ply = lbo::scans::Directory() + "/dragon_100k.ply";
  long n = 30000;
  int end = 100, runs = 1;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "--ply"))
      ply = argv[i + 1];
    else if (!std::strcmp(argv[i], "--points"))
      n = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--bases-end"))
      end = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--runs"))
      runs = std::atoi(argv[i + 1]);
    else
    {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  lbo::scans::Mesh mesh;
  if (!lbo::scans::ReadMesh(ply, mesh) || 2 * n > mesh.P.cols())
  {
    std::fprintf(stderr, "cannot read two sets of %ld vertices from %s\n", n, ply.c_str());
    return 2;
  }
  std::vector<lbo::Index> order(static_cast<std::size_t>(mesh.P.cols()));
  std::iota(order.begin(), order.end(), lbo::Index(0));
  std::mt19937_64 rng(28);
  std::shuffle(order.begin(), order.end(), rng);
  lbo::Points a(3, n), b(3, n);
  for (long i = 0; i < n; ++i)
  {
    a.col(i) = mesh.P.col(order[i]);
    b.col(i) = mesh.P.col(order[n + i]);
  }
  const Eigen::Matrix3d r =
    Eigen::AngleAxisd(1.0, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const lbo::Points moved = ((1.3 * r * b).colwise() + Eigen::Vector3d(0.5, -0.2, 0.3)).eval();
  const auto source = Cloud(a), target = Cloud(moved);
  for (int run = 0; run < runs; ++run)
  {
    vtkNew<vtkLaplaceBeltramiCorrespondence> filter;
    filter->SetInputData(0, source);
    filter->SetTargetData(target);
    filter->SetNumberOfBasesEnd(end);
    const auto t0 = std::chrono::steady_clock::now();
    filter->Update();
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    vtkPolyData* out = filter->GetOutput();
    vtkDataArray* ids = out->GetPointData()->GetArray("CorrespondingPointId");
    vtkDataArray* area = out->GetPointData()->GetArray("AreaElement");
    if (!ids || !area)
    {
      std::fprintf(stderr, "the filter failed\n");
      return 1;
    }
    double total = 0.0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      total += area->GetTuple1(i);
    }
    std::vector<double> e(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      e[i] = (a.col(i) - b.col(static_cast<lbo::Index>(ids->GetTuple1(i)))).norm() / std::sqrt(total);
    }
    const double mean = std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(n);
    std::sort(e.begin(), e.end());
    std::printf("%ld -> %ld points, %d to %d bases: %.1f s (eigenbases included); mean error "
                "%.3f %%, 95 %% within %.3f %% of sqrt(area)\n",
      n, n, filter->GetNumberOfBasesStart(), end, seconds, 100.0 * mean,
      100.0 * e[static_cast<std::size_t>(0.95 * static_cast<double>(n - 1))]);
  }
  return 0;
}
