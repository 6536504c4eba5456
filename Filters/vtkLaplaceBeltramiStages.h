// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiStages.h
 * @brief The stages the LaplaceBeltrami filters chain (private, not wrapped): normals, cells,
 * the operator, the memory check and the spectrum, each with the filter's settings.
 */
#ifndef vtkLaplaceBeltramiStages_h
#define vtkLaplaceBeltramiStages_h

#include "vtkLaplaceBeltramiGeometry.h"
#include "lboEigensolver.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkLaplaceBeltramiAlgorithm;
class vtkLaplaceBeltramiOperatorAlgorithm;
class vtkLaplaceBeltramiSpectralAlgorithm;
class vtkPointSet;

namespace vtkLaplaceBeltramiInternals
{
/// Takes the input's "Normals" when usable, else computes PCA normals (with a warning if an
/// unusable "Normals" array was present).
void EnsureNormals(vtkAlgorithm* self, vtkPointSet* input, Geometry& g);

/// The heat-kernel settings of a filter.
lbo::HeatKernelOptions HeatKernelOptionsOf(vtkLaplaceBeltramiOperatorAlgorithm* self);

/// The cell settings of a filter.
lbo::CellOptions CellOptionsOf(vtkLaplaceBeltramiAlgorithm* self);

/// Computes the cells with the filter's settings (normals first, from the input or estimated);
/// their areas and boundary flags go into g. Points whose cell has no area are detached and the
/// cells rebuilt (a warning says how many). Returns an empty string on success (or when aborted),
/// else what went wrong.
std::string ComputeCells(vtkLaplaceBeltramiAlgorithm* self, vtkPointSet* input, Geometry& g,
  bool couplings, lbo::Cells& cells);

/// Assembles the stiffness matrix S of the filter's OperatorType. The mass A goes into g.Area:
/// the input's "AreaElement" when it is usable (a warning when it is present but unusable),
/// else the computed cells' areas. With `boundary` the cells are computed in any case, for the
/// boundary flags (g.Boundary) of a Dirichlet eigenproblem. Returns an empty string on success,
/// else what went wrong.
std::string BuildOperator(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input,
  Geometry& g, lbo::SparseMatrix& stiffness, bool boundary = false);

/// Refuses (returns why and what to do) when the operator of the filter, and with
/// numberOfEigenpairs > 0 the eigensolve (with the filter's PairsPerSlice, its eigenvectors held
/// once more for outputPoints points), would need more memory than the machine has (or
/// LAPLACEBELTRAMI_MEMORY_LIMIT allows). Estimates by lboMemory.h; call after PrepareCloud.
std::string CheckMemory(vtkLaplaceBeltramiOperatorAlgorithm* self, const Geometry& g,
  lbo::Index numberOfEigenpairs, const char* countName, lbo::Index outputPoints,
  int pairsPerSlice = 0);

/// The NumberOfEigenpairs smallest eigenpairs of the filter's operator on the distinct points
/// (reduced to their number with a warning when larger), under the filter's BoundaryCondition
/// (Dirichlet: 0 on the boundary points, the count reduced to the points off the boundary; a
/// warning for every connected component without boundary points). Returns an empty string on
/// success, else what went wrong and what to do ("ask for fewer <countName>"), for the caller's error
/// message. Progress runs from 0.6 to 0.9 during the solve (per block iteration; with spectrum
/// slicing, the progress text names the slice). The filter's PairsPerSlice is passed to the
/// core. outputArrays: the caller writes the eigenvectors as point arrays (for the memory check;
/// otherwise only the basis itself, expanded to the input points when they differ, is counted).
std::string ComputeSpectrum(vtkLaplaceBeltramiSpectralAlgorithm* self, vtkPointSet* input,
  Geometry& g, int numberOfEigenpairs, const char* countName, lbo::EigenResult& spectrum,
  lbo::EigensolverType solver = lbo::EigensolverType::Block, bool outputArrays = false);

/// The first m eigenpairs of the filter's operator over the input points: from the input
/// (GetEigenbasis) when it has them, else computed (ComputeSpectrum, with "ask for fewer
/// <countName>"), expanded to every input point with its area share. `values` is filled when
/// given (and then also required from the input). Returns true to go on; false when the filter
/// must stop, `status` then what its RequestData returns: 1 when cancelled, 0 after one error
/// "<what>: <why>.".
bool Eigenbasis(vtkLaplaceBeltramiSpectralAlgorithm* self, const char* what, vtkPointSet* input,
  Geometry& g, int count, const char* countName, Eigen::MatrixXd& basis,
  std::vector<double>& area, Eigen::VectorXd* values, int& status);

/// CheckMemory for the operator alone, then BuildOperator. Returns an empty string on success.
std::string BuildOperatorWithinMemory(vtkLaplaceBeltramiOperatorAlgorithm* self,
  vtkPointSet* input, Geometry& g, lbo::SparseMatrix& stiffness);
}

#endif
