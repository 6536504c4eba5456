// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboCloud.h
 * @brief A point cloud with the neighbour structures every stage shares.
 *
 * A Cloud builds the k-d tree, the k-nearest-neighbour graph and the local spacing once; the
 * stages (normals, area elements, operator assembly) then run from it without searching again
 * for what an earlier stage found. This is the entry point the VTK filters and the examples use.
 */
#ifndef lboCloud_h
#define lboCloud_h

#include "lboCells.h"
#include "lboHeatKernel.h"
#include "lboNeighbors.h"
#include "lboNormals.h"

namespace lbo
{
class Cloud
{
public:
  /// `points` must outlive the Cloud and hold at least 2 points; `numberOfNeighbors` is the k of
  /// the k-NN graph (clamped to N - 1) used by the normals, the area neighbourhoods and the spacing.
  Cloud(const Points& points, Index numberOfNeighbors, ParallelFor pfor = SerialFor);

  const Points& GetPoints() const { return this->Search.GetPoints(); }
  Index Size() const { return this->Search.Size(); }
  const NeighborSearch& GetSearch() const { return this->Search; }
  const KnnGraph& GetGraph() const { return this->Graph; }
  /// h_p of every point (lboNeighbors.h).
  const std::vector<double>& GetSpacing() const { return this->Spacing; }
  const ParallelFor& GetSchedule() const { return this->Schedule; }

  /// Normals over the k-NN graph: PCA, robust refinement and orientation (lboNormals.h).
  Normals ComputeNormals(const NormalOptions& options = {}) const;
  /// The local cells: area elements and, on request, finite-volume couplings (lboCells.h).
  Cells ComputeCells(const Normals& normals, const CellOptions& options = {}) const;
  /// The area elements alone (ComputeCells(...).Area).
  std::vector<double> ComputeAreaElements(const Normals& normals, const CellOptions& options = {}) const;
  /// The kernel width t_i of every point that `options` selects (lbo::KernelWidths).
  std::vector<double> KernelWidths(const HeatKernelOptions& options) const;
  /// The median of KernelWidths(options): the t of a fixed width, or the typical adaptive one.
  double KernelWidth(const HeatKernelOptions& options) const;
  /// The heat-kernel stiffness matrix S (lboHeatKernel.h). `normals` are needed, and only used,
  /// when options.CreaseAwareDistance is on.
  SparseMatrix HeatKernelStiffness(const std::vector<double>& area,
    const HeatKernelOptions& options = {}, const Normals* normals = nullptr) const;
  /// The same with the widths already computed (KernelWidths(options)).
  SparseMatrix HeatKernelStiffness(const std::vector<double>& area,
    const std::vector<double>& widths, const HeatKernelOptions& options,
    const Normals* normals) const;
  /// The finite-volume stiffness matrix S (lboFiniteVolume.h) of cells with couplings.
  SparseMatrix FiniteVolumeStiffness(const Cells& cells) const;

private:
  ParallelFor Schedule;
  NeighborSearch Search;
  KnnGraph Graph;
  std::vector<double> Spacing;
};
}

#endif
