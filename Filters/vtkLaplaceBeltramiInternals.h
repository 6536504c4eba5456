// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiInternals.h
 * @brief Glue shared by the LaplaceBeltrami filters (not wrapped, not installed): conversion of
 * VTK data to and from the core's Eigen types, the vtkSMPTools schedule handed to the core, and
 * the pass-through of the input.
 */
#ifndef vtkLaplaceBeltramiInternals_h
#define vtkLaplaceBeltramiInternals_h

#include "lboCloud.h"
#include "lboEigensolver.h"

#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDoubleArray;
class vtkFieldData;
class vtkLaplaceBeltramiAlgorithm;
class vtkLaplaceBeltramiOperatorAlgorithm;
class vtkPointData;
class vtkPointSet;

namespace vtkLaplaceBeltramiInternals
{
/// The name of the normals array the filters write and read.
constexpr const char* NormalsName = "Normals";
/// The name of the area element array the filters write and read.
constexpr const char* AreaElementName = "AreaElement";

/// What the stages of a filter share: the points, their neighbour structures, and the normals and
/// area elements, taken from the input or computed.
struct Geometry
{
  lbo::Points Points;
  std::unique_ptr<lbo::Cloud> Cloud;
  lbo::Normals Normals;
  bool NormalsComputed = false;
  std::vector<double> Area;
  bool AreaComputed = false;
  std::vector<unsigned char> Boundary; ///< set when the cells were computed
  double KernelWidth = 0.0;            ///< set when a heat kernel was assembled
};

/// Checks the input (at least 4 points, finite coordinates) and builds the cloud with k-NN
/// graph of `numberOfNeighbors`. Returns an empty string on success, else what is wrong and
/// what to do, for the caller's error message.
std::string PrepareCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g);

/// Takes the input's "Normals" when usable, else computes PCA normals (with a warning if an
/// unusable "Normals" array was present).
void EnsureNormals(vtkAlgorithm* self, vtkPointSet* input, Geometry& g);

/// The cell settings of a filter.
lbo::CellOptions CellOptionsOf(vtkLaplaceBeltramiAlgorithm* self);

/// Computes the cells with the filter's settings (normals first, from the input or estimated);
/// their areas and boundary flags go into g.
lbo::Cells ComputeCells(vtkLaplaceBeltramiAlgorithm* self, vtkPointSet* input, Geometry& g, bool couplings);

/// Assembles the stiffness matrix S of the filter's OperatorType. The mass A goes into g.Area:
/// the input's "AreaElement" when it is usable (a warning when it is present but unusable),
/// else the computed cells' areas.
lbo::SparseMatrix BuildOperator(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input, Geometry& g);

/// The NumberOfEigenpairs smallest eigenpairs of the filter's operator (reduced to N with a
/// warning when larger). Returns an empty string on success, else what went wrong, for the
/// caller's error message.
std::string ComputeSpectrum(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input,
  Geometry& g, int numberOfEigenpairs, lbo::EigenResult& spectrum);

/// Adds to `pd` the arrays the filter computed rather than took from its input: "Normals" (also
/// the active normals), "AreaElement" and "BoundaryPoints".
void AddComputedArrays(const Geometry& g, vtkPointData* pd);

/// Gives `output` field data of its own (a shallow copy shares the input's) with the input's
/// arrays and string arrays recording the settings used (AreaMethod; with an operator also
/// OperatorType, and KernelWidth for the heat kernel).
vtkFieldData* RecordSettings(vtkLaplaceBeltramiAlgorithm* self, const Geometry& g, vtkPointSet* input, vtkPointSet* output);

/// Copies the input points into `points`. Returns an empty string on success, otherwise why the
/// points cannot be used (non-finite coordinates).
std::string GetPoints(vtkPointSet* input, lbo::Points& points);

/// The input's "Normals" array as unit vectors, if it is present and usable. `why` is set when
/// an array of that name exists but cannot be used.
bool GetNormals(vtkPointSet* input, lbo::Normals& normals, std::string& why);

/// The input's "AreaElement" array, if it is present and every value is finite and positive.
/// `why` is set when an array of that name exists but cannot be used.
bool GetAreaElement(vtkPointSet* input, std::vector<double>& area, std::string& why);

vtkSmartPointer<vtkDoubleArray> MakeNormalsArray(const lbo::Normals& normals);
vtkSmartPointer<vtkDoubleArray> MakeScalarArray(const char* name, const double* values, lbo::Index n);

/// Output = input (points, cells, all data, shallow); a vtkPolyData without cells gets one vertex
/// cell per point so that the cloud renders.
void PassInput(vtkPointSet* input, vtkPointSet* output);
}

#endif
