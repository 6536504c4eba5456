// SPDX-License-Identifier: BSD-3-Clause
#include "lboCloud.h"

#include "lboNormals.h"

namespace lbo
{
Cloud::Cloud(const Points& points, Index numberOfNeighbors, ParallelFor pfor)
  : Schedule(std::move(pfor))
  , Search(points)
  , Graph(BuildKnnGraph(this->Search, numberOfNeighbors, this->Schedule))
  , Spacing(LocalSpacing(this->Graph))
{
}

Normals Cloud::ComputeNormals() const
{
  return PcaNormals(this->GetPoints(), this->Graph, this->Schedule);
}

std::vector<double> Cloud::ComputeAreaElements(const Normals& normals, const AreaOptions& options) const
{
  return AvdAreaElements(this->Search, normals, this->Graph, this->Spacing, options, this->Schedule);
}

double Cloud::KernelWidth(const HeatKernelOptions& options) const
{
  return options.KernelWidth > 0.0 ? options.KernelWidth
                                   : DefaultKernelWidth(this->Spacing, options.KernelWidthFactor);
}

SparseMatrix Cloud::HeatKernelStiffness(const std::vector<double>& area, const HeatKernelOptions& options) const
{
  return lbo::HeatKernelStiffness(
    this->Search, area, this->KernelWidth(options), options.KernelSupport, this->Schedule);
}
}
