// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the core's public entry points, run as the filters run them: MergedCloud,
// normals, cells (degenerate points detached), both operators and the eigensolver. Built by
// .ci/run with clang -fsanitize=fuzzer,address,undefined and run briefly; any crash, sanitizer
// report, hang or broken invariant (abort) is a finding.
//
// Input: byte 0 the number of neighbours (3-34), byte 1 flags (bit 0 PBMH, bit 6 Geodesic, bit 1
// the heat kernel, bits 2-5 the eigenpairs),
// then points as triples of little-endian int16 scaled by 2^-8: a lattice, so that duplicates,
// collinear and coplanar configurations are common.
#include "lboEigensolver.h"
#include "lboMerge.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

using namespace lbo;

namespace
{
void Require(bool condition)
{
  if (!condition)
  {
    std::abort();
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 2 + 6 * 4)
  {
    return 0;
  }
  const Index k = 3 + data[0] % 32;
  const std::uint8_t flags = data[1];
  const Index n = static_cast<Index>((size - 2) / 6);
  Points points(3, n);
  for (Index i = 0; i < n; ++i)
  {
    for (int d = 0; d < 3; ++d)
    {
      std::int16_t v;
      std::memcpy(&v, data + 2 + 6 * i + 2 * d, 2);
      points(d, i) = std::ldexp(static_cast<double>(v), -8);
    }
  }

  // What the VTK layer checks before calling the core (vtkLaplaceBeltramiInternals.cxx).
  MergedCloud merged(points, k);
  if (merged.GetMap().Size() < 4)
  {
    return 0;
  }
  const double h = Median(merged.GetCloud().GetSpacing());
  // The local-dimension estimate the filters warn with: one class per point.
  const ShapeCount shapes =
    CountShapes(Neighborhoods(merged.GetPoints(), merged.GetCloud().GetGraph()));
  if (shapes.Curve + shapes.Strip + shapes.Volume > merged.GetMap().Size())
  {
    std::abort();
  }
  if (PrincipalExtents(merged.GetPoints())[1] <=
    std::max(DuplicateTolerance * h, 16.0 * 2.2e-16 * 128.0))
  {
    return 0;
  }
  CellOptions options;
  options.Method = flags & 1 ? AreaMethod::PBMH : flags & 64 ? AreaMethod::Geodesic : AreaMethod::AVD;
  options.Couplings = true;
  Normals normals;
  Cells cells;
  for (int pass = 0;; ++pass)
  {
    normals = merged.GetCloud().ComputeNormals();
    cells = merged.GetCloud().ComputeCells(normals, options);
    const std::vector<Index> degenerate =
      DegenerateCells(cells.Area, merged.GetCloud().GetSpacing());
    if (degenerate.empty())
    {
      break;
    }
    if (pass == 3 || !merged.DetachDegenerate(degenerate))
    {
      return 0; // the filters report an error here
    }
  }
  const Cloud& cloud = merged.GetCloud();
  const Index m = cloud.Size();
  Require(normals.allFinite());
  for (const double a : cells.Area)
  {
    Require(std::isfinite(a) && a > 0.0);
  }
  for (const double a : ExpandArea(cells.Area, merged.GetMap()))
  {
    Require(std::isfinite(a) && a >= 0.0);
  }
  const SparseMatrix s =
    flags & 2 ? cloud.HeatKernelStiffness(cells.Area) : cloud.FiniteVolumeStiffness(cells);
  Require(s.rows() == m && s.cols() == m);
  const Eigen::VectorXd rowSums = s * Eigen::VectorXd::Ones(m);
  Require(rowSums.allFinite());
  EigenOptions eigen;
  eigen.NumberOfEigenpairs = std::min<Index>(m, 1 + (flags >> 2) % 16);
  const EigenResult r =
    SmallestEigenpairs(s, Eigen::Map<const Eigen::VectorXd>(cells.Area.data(), m), eigen);
  if (r.Outcome.Ok)
  {
    Require(r.Values.allFinite() && r.Vectors.allFinite());
  }
  return 0;
}
