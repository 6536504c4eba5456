// SPDX-License-Identifier: BSD-3-Clause
#include "lboCloud.h"

#include "lboFiniteVolume.h"
#include "lboNormals.h"

#include <stdexcept>

namespace lbo
{
Cloud::Cloud(const Points& points, Index numberOfNeighbors, ParallelFor pfor)
  : Schedule(std::move(pfor))
  , Search(points)
  , Graph(BuildKnnGraph(this->Search, numberOfNeighbors, this->Schedule))
  , Spacing(LocalSpacing(this->Graph))
{
}

Normals Cloud::ComputeNormals(const NormalOptions& options) const
{
  return EstimateNormals(this->GetPoints(), this->Graph, this->Spacing, options, this->Schedule);
}

Cells Cloud::ComputeCells(const Normals& normals, const CellOptions& options) const
{
  return lbo::ComputeCells(this->Search, normals, this->Graph, this->Spacing, options, this->Schedule);
}

std::vector<double> Cloud::ComputeAreaElements(const Normals& normals, const CellOptions& options) const
{
  CellOptions areaOnly = options;
  areaOnly.Couplings = false;
  return this->ComputeCells(normals, areaOnly).Area;
}

std::vector<double> Cloud::KernelWidths(const HeatKernelOptions& options) const
{
  return lbo::KernelWidths(this->Graph, this->Spacing, options, this->Schedule);
}

double Cloud::KernelWidth(const HeatKernelOptions& options) const
{
  return Median(this->KernelWidths(options));
}

SparseMatrix Cloud::HeatKernelStiffness(
  const std::vector<double>& area, const HeatKernelOptions& options, const Normals* normals) const
{
  return this->HeatKernelStiffness(area, this->KernelWidths(options), options, normals);
}

SparseMatrix Cloud::HeatKernelStiffness(const std::vector<double>& area,
  const std::vector<double>& widths, const HeatKernelOptions& options, const Normals* normals) const
{
  if (options.CreaseAwareDistance && (!normals || normals->cols() != this->Size()))
  {
    throw std::invalid_argument("the crease-aware kernel distance needs a normal for every point");
  }
  return lbo::HeatKernelStiffness(this->Search, area, widths, options.KernelSupport,
    options.NormalizeKernel, options.CreaseAwareDistance ? normals : nullptr, this->Schedule);
}
}

namespace lbo
{
SparseMatrix Cloud::FiniteVolumeStiffness(const Cells& cells) const
{
  return lbo::FiniteVolumeStiffness(cells, this->Schedule);
}
}
