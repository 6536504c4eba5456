// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiArrays.h
 * @brief VTK arrays to and from the core's Eigen types (private, not wrapped): the input's points,
 * normals, areas, eigenbasis and selected array; the arrays a filter writes; the input as a
 * vtkPolyData and its pass-through to the output.
 */
#ifndef vtkLaplaceBeltramiArrays_h
#define vtkLaplaceBeltramiArrays_h

#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkSmartPointer.h"

#include <Eigen/Core>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDoubleArray;
class vtkFieldData;
class vtkInformation;
class vtkInformationVector;
class vtkPointData;
class vtkPointSet;
class vtkPolyData;
class vtkTable;

namespace vtkLaplaceBeltramiInternals
{
/// The name of the normals array the filters write and read.
constexpr const char* NormalsName = "Normals";
/// The name of the area element array the filters write and read.
constexpr const char* AreaElementName = "AreaElement";

/// The point array selected with SetInputArrayToProcess(0, ...) (by name, or by attribute type
/// such as the active scalars), or null when none is selected or the attribute is absent. Returns
/// an error (and sets null) when a named array is missing, is cell data, is not numeric (a string
/// array), or has not one tuple per point. The name "None" (ParaView's entry for no array) selects
/// none unless the input has an array of that name.
std::string SelectedArray(vtkAlgorithm* self, vtkPointSet* input, vtkDataArray*& selected);

/// The first value of the string array `name` of the field data `fd` (a setting recorded by a
/// filter upstream, e.g. "AreaMethod"), or an empty string when `fd` has none.
std::string RecordedSetting(vtkFieldData* fd, const char* name);

/// The first value of the numeric array `name` of the field data `fd` (a number recorded by a
/// filter upstream, e.g. "NumberOfNeighbors"), or NaN when `fd` has none.
double RecordedNumber(vtkFieldData* fd, const char* name);

/// RecordedNumber(fd, name) when it lies in [low, high] (a value a filter could have used), else
/// `otherwise` (nothing recorded, or an unusable record).
double RecordedWithin(vtkFieldData* fd, const char* name, double low, double high,
  double otherwise);

/// Empty, or why the input's reusable arrays (AreaElement, eigenvectors) were made with other
/// settings than the filter's: the NumberOfNeighbors, Radius and AreaMethod (and with
/// `withOperator` the OperatorType and, for a spectral filter, the BoundaryCondition, Neumann when
/// none is recorded) recorded in its field data. An unrecorded number matches any value.
std::string RecordedMismatch(vtkAlgorithm* self, vtkPointSet* input, bool withOperator);

/// Removes the arrays named `prefix` followed by three digits (a family such as Eigenvector_000,
/// Eigenvector_001, ...), so that a filter writing the family replaces all of it.
void RemoveFamily(vtkPointData* pd, const char* prefix);

/// Adds `normals` and makes it the active normals without removing the previously active normals
/// array (an input array of another name is passed through).
void SetNormals(vtkPointData* pd, vtkDataArray* normals);

/// Adds to `pd` the arrays the filter computed rather than took from its input: "Normals" (also
/// the active normals), "AreaElement" and "BoundaryPoints", one value per input point.
void AddComputedArrays(const Geometry& g, vtkPointData* pd);

/// Gives `output` field data of its own (a shallow copy shares the input's) with the input's
/// arrays and the settings the filter records (vtkLaplaceBeltramiFilter::RecordSettings).
vtkFieldData* RecordSettings(vtkAlgorithm* self, const Geometry& g, vtkPointSet* input, vtkPointSet* output);

/// Copies the input points, minus the middle of their bounding box (returned in `center`), into
/// `points`. Returns an empty string on success, otherwise why the points cannot be used
/// (non-finite coordinates).
std::string GetPoints(vtkPointSet* input, lbo::Points& points, Eigen::Vector3d& center);

/// The input's "Normals" array as unit vectors, if it is present and usable. `why` is set when
/// an array of that name exists but cannot be used.
bool GetNormals(vtkPointSet* input, lbo::Normals& normals, std::string& why);

/// The input's "AreaElement" array (one value per input point), if it is present and every value
/// is finite and not negative (zeros are allowed: detached points have no area). `why` is set when
/// an array of that name exists but cannot be used.
bool GetAreaElement(vtkPointSet* input, std::vector<double>& area, std::string& why);

/// The first m input eigenvectors `Eigenvector_000` ... as the columns of `basis` and the input's
/// `AreaElement`, if the input has them all, one component each, finite; with `values` also the
/// first m entries of the field data array `Eigenvalues` (which must then hold them).
bool GetEigenbasis(vtkPointSet* input, int m, Eigen::MatrixXd& basis, std::vector<double>& area,
  Eigen::VectorXd* values = nullptr);

/// The eigenpairs as the filters write them: in `output` (when given) the family
/// Eigenvector_000... replaced by the first `rows` rows of the columns of `vectors` (one per
/// point; with `map`, `rows` is map->InputSize() and input point i takes row map->Target[i],
/// so the expanded matrix is never formed), as vtkFloatArray when `single` (each value rounded
/// once) else vtkDoubleArray, Eigenvector_001 as the active scalars, and the field data
/// Eigenvalues; in `table` the spectrum's columns Index and Eigenvalue. `vectors` is consumed
/// (empty afterwards): the arrays are written from the last column to the first and the memory
/// of the columns already written is returned to the system as they go (ReleaseColumns), so the
/// eigenvectors are never held twice in full.
void AddSpectrum(const double* values, lbo::Index count, Eigen::MatrixXd& vectors,
  lbo::Index rows, vtkPointSet* output, vtkTable* table, bool single = false,
  const lbo::PointMap* map = nullptr);

/// Returns to the system the whole memory pages of the columns [from, cols) of `m`, which must
/// not be read again (Linux: madvise MADV_DONTNEED, after which a page reads as zeros; elsewhere
/// nothing). The matrix keeps its size; it is freed as usual.
void ReleaseColumns(Eigen::MatrixXd& m, lbo::Index from);

/// A point array of the rows of `values` (N x c: c components).
vtkSmartPointer<vtkDoubleArray> MakeMatrixArray(const char* name, const Eigen::MatrixXd& values);

/// The functions a geometry filter works on, one row per input point: the centred coordinates
/// and, when `selected` is given, its components after them (N x (3 + c)). Returns an empty string
/// on success, else why the array cannot be used (non-finite values).
std::string PointFunctions(const Geometry& g, vtkDataArray* selected, Eigen::MatrixXd& f);

/// Replaces the points of `output` by the first three columns of `f` (centred, as from
/// PointFunctions) and, when `selected` is given, adds the columns after them as the array
/// `<name><suffix>`.
void SetPointFunctions(const Geometry& g, const Eigen::MatrixXd& f, vtkDataArray* selected,
  const char* suffix, vtkPointSet* output);

vtkSmartPointer<vtkDoubleArray> MakeNormalsArray(const lbo::Normals& normals);
vtkSmartPointer<vtkDoubleArray> MakeScalarArray(const char* name, const double* values, lbo::Index n);

/// The input port: any vtkDataSet (point sets; image data, rectilinear grids and other data sets
/// are taken as their points) and vtkTable (refused by AcceptInput with a message).
int FillInputPortInformation(vtkInformation* info);

/// Whether every input is a data set (or absent). Else one error saying what is accepted and
/// `status` is what RequestData returns: 0 for an input of its own, 1 for a block of a composite
/// input (a table in a multiblock): the message names the block, its output is left empty and
/// the pipeline goes on with the other blocks without a failure of its own.
bool AcceptInput(vtkAlgorithm* self, vtkInformationVector** inputVector, int& status);

/// The data set of an input port as a vtkPolyData with every point in its order and all point
/// and field data (shallow): a vtkPolyData itself; another point set with its surface cells
/// (2-D cells as polygons, the boundary faces of 3-D cells, lines and vertices, with their cell
/// data, by vtkGeometryFilter on the input's own points); image data and rectilinear grids as
/// their points. Null without a data set.
vtkSmartPointer<vtkPolyData> PolyDataInput(vtkInformationVector* port);

/// PolyDataInput of the first input port, as a point set.
vtkSmartPointer<vtkPointSet> PointSetInput(vtkInformationVector** inputVector);

/// Output = input (points, cells, all data, shallow); a vtkPolyData without cells gets one vertex
/// cell per point so that the cloud renders.
void PassInput(vtkPointSet* input, vtkPointSet* output);
}

#endif
