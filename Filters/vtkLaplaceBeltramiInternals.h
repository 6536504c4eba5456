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
#include "lboMerge.h"

#include "vtkSmartPointer.h"

#include <functional>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkDoubleArray;
class vtkInformationVector;
class vtkFieldData;
class vtkInformation;
class vtkLaplaceBeltramiAlgorithm;
class vtkLaplaceBeltramiOperatorAlgorithm;
class vtkLaplaceBeltramiSpectralAlgorithm;
class vtkPointData;
class vtkPointSet;
class vtkPolyData;

namespace vtkLaplaceBeltramiInternals
{
/// The name of the normals array the filters write and read.
constexpr const char* NormalsName = "Normals";
/// The name of the area element array the filters write and read.
constexpr const char* AreaElementName = "AreaElement";
/// The environment variable that caps the memory a filter plans for (bytes; default: the
/// machine's physical memory).
constexpr const char* MemoryLimitVariable = "LAPLACEBELTRAMI_MEMORY_LIMIT";

/// What the stages of a filter share: the points, their neighbour structures, and the normals and
/// area elements, taken from the input or computed.
///
/// The core works on the distinct points of the input (lboMerge.h: coincident points merged,
/// isolated outliers and degenerate points detached), centred on the middle of their bounding box
/// so that large coordinate offsets cost no precision. Normals, Area and Boundary hold one value
/// per distinct point; the Map gives every input point its distinct point and its area share.
struct Geometry
{
  lbo::Points InputPoints; ///< every input point, minus Center
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  std::unique_ptr<lbo::MergedCloud> Merged;
  const lbo::Cloud* Cloud = nullptr; ///< the distinct points' neighbour structures (in Merged)
  lbo::Normals Normals;
  bool NormalsComputed = false;
  std::vector<double> Area;
  bool AreaComputed = false;
  std::vector<unsigned char> Boundary; ///< set when the cells were computed
  double KernelWidth = 0.0;            ///< set when a heat kernel was assembled

  const lbo::PointMap& Map() const { return this->Merged->GetMap(); }
  /// The number of distinct points.
  lbo::Index Size() const { return this->Cloud->Size(); }
  /// The number of input points.
  lbo::Index InputSize() const { return this->InputPoints.cols(); }
};

/// Checks the input (at least 4 points, finite coordinates at a scale double can carry, memory
/// for the neighbour structures, at least 4 distinct points, not all on one line), merges
/// coincident points and detaches isolated outliers and off-surface background points (a warning
/// says how many), and builds the cloud with k-NN graph of `numberOfNeighbors` (a warning when it
/// exceeds the other points, and one when a tenth or more of the points look like a curve or a
/// volume rather than a surface, lboDimension.h).
/// Returns an empty string on success, else what is wrong and what to do, for the caller's error
/// message.
std::string PrepareCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g);

/// Set while a distributed run prepares a rank's piece or runs a filter on it
/// (vtkLaplaceBeltramiDistributed). With Depth > 0 the nested RequestData does not distribute
/// again, the Operator's smoothing takes MedianSpacing (the whole cloud's, when positive),
/// PrepareCloud gives no merge warnings (they would count the piece's points, ghosts
/// included: the distributed run gives them once, for the whole cloud, by WarnCoincident and
/// WarnDetached), and GetPoints centres the points on Center, the whole cloud's per-axis median
/// (the serial run's centre) instead of the piece's own, so that a piece's coordinates are those
/// of the serial run, bit for bit.
struct PieceRun
{
  int Depth = 0;
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  double MedianSpacing = 0.0;
};
extern thread_local PieceRun InPiece;

/// The warning that `count` of `n` points coincide with another, the first being point `first`.
void WarnCoincident(vtkAlgorithm* self, long long count, long long n, long long first);
/// The warning that `count` of `n` points are left out of the operator, the first being point
/// `first`, for the reason `why` (a predicate: "are isolated outliers (...)").
void WarnDetached(
  vtkAlgorithm* self, long long count, long long n, const std::string& why, long long first);

/// The filter's own settings check (vtkLaplaceBeltramiFilter::CheckSettings, each class
/// checking its settings); empty for another algorithm.
std::string CheckSettings(vtkAlgorithm* self);

/// A setting and its range, for FirstOutOfRange.
struct Setting
{
  const char* Name;
  double Value;
  double Min;
  double Max;
};

/// Empty when every setting is a finite number in its range (the clamp macros let NaN through),
/// else the error naming the first that is not.
std::string FirstOutOfRange(std::initializer_list<Setting> settings);

/// The setting `name` of `this` with the range of its vtkSetClampMacro, for FirstOutOfRange.
#define vtkLaplaceBeltramiSetting(name)                                                          \
  vtkLaplaceBeltramiInternals::Setting                                                           \
  {                                                                                              \
    #name, static_cast<double>(this->name), static_cast<double>(this->Get##name##MinValue()),    \
      static_cast<double>(this->Get##name##MaxValue())                                           \
  }

/// The settings in coordinate units against the cloud (after PrepareCloud): Radius, when set,
/// between a thousandth of the median spacing h and the bounding-box diagonal D; KernelWidth of a
/// heat kernel, when set, between h^2 / 100 and 100 D^2. Returns the error naming the setting.
std::string CheckScaledSettings(vtkAlgorithm* self, const Geometry& g);

/// Runs a RequestData body; an exception thrown by a library (Spectra, Eigen, CHOLMOD, the
/// standard library) becomes one error "<what>: <why>." and empty outputs, return 0.
int Guard(vtkAlgorithm* self, const char* what, vtkInformationVector* outputVector,
  const std::function<int()>& body);

/// The point array selected with SetInputArrayToProcess(0, ...) (by name, or by attribute type
/// such as the active scalars), or null when none is selected or the attribute is absent. Returns
/// an error (and sets null) when a named array is missing, is cell data, is not numeric (a string
/// array), or has not one tuple per point. The name "None" (ParaView's entry for no array) selects
/// none unless the input has an array of that name.
std::string SelectedArray(vtkAlgorithm* self, vtkPointSet* input, vtkDataArray*& selected);

/// Empty, or why the input's reusable arrays (AreaElement, eigenvectors) were made with other
/// settings than the filter's: the AreaMethod (and with `withOperator` the OperatorType) recorded
/// in its field data.
std::string RecordedMismatch(vtkAlgorithm* self, vtkPointSet* input, bool withOperator);

/// Removes the arrays named `prefix` followed by three digits (a family such as Eigenvector_000,
/// Eigenvector_001, ...), so that a filter writing the family replaces all of it.
void RemoveFamily(vtkPointData* pd, const char* prefix);

/// Adds `normals` and makes it the active normals without removing the previously active normals
/// array (an input array of another name is passed through).
void SetNormals(vtkPointData* pd, vtkDataArray* normals);

/// The start of a filter's work on a cloud (after its settings were checked): PrepareCloud and
/// CheckScaledSettings, with the abort checks before and after them. Returns true to go on; otherwise `status` is what RequestData returns (1 when
/// cancelled; 0 after one error "<what>: <why>.").
bool StartRequest(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, const char* what,
  Geometry& g, int& status);

/// While it lives, the next StartRequest on `input` with `numberOfNeighbors` takes `prepared`
/// (moved out, so it happens once) instead of running PrepareCloud again: a distributed run builds
/// a piece's neighbour structures once, for the piece's normals and for the filter's own run on
/// the same piece (vtkLaplaceBeltramiDistributed.cxx). `prepared` must come from PrepareCloud on
/// the same points.
class PreparedCloud
{
public:
  PreparedCloud(vtkPointSet* input, int numberOfNeighbors, Geometry& prepared);
  ~PreparedCloud();
  PreparedCloud(const PreparedCloud&) = delete;
  PreparedCloud& operator=(const PreparedCloud&) = delete;
};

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
/// else the computed cells' areas. Returns an empty string on success, else what went wrong.
std::string BuildOperator(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input,
  Geometry& g, lbo::SparseMatrix& stiffness);

/// Refuses (returns why and what to do) when the operator of the filter, and with
/// numberOfEigenpairs > 0 the eigensolve (with the filter's PairsPerSlice, its eigenvectors held
/// once more for outputPoints points), would need more memory than the machine has (or
/// LAPLACEBELTRAMI_MEMORY_LIMIT allows). Estimates by lboMemory.h; call after PrepareCloud.
std::string CheckMemory(vtkLaplaceBeltramiOperatorAlgorithm* self, const Geometry& g,
  lbo::Index numberOfEigenpairs, const char* countName, lbo::Index outputPoints,
  int pairsPerSlice = 0);

/// The NumberOfEigenpairs smallest eigenpairs of the filter's operator on the distinct points
/// (reduced to their number with a warning when larger). Returns an empty string on success,
/// else what went wrong and what to do ("ask for fewer <countName>"), for the caller's error
/// message. Progress runs from 0.6 to 0.9 during the solve (per block iteration; with spectrum
/// slicing, the progress text names the slice). The filter's PairsPerSlice is passed to the
/// core. outputArrays: the caller writes the eigenvectors as point arrays (for the memory check;
/// otherwise only the basis itself, expanded to the input points when they differ, is counted).
std::string ComputeSpectrum(vtkLaplaceBeltramiSpectralAlgorithm* self, vtkPointSet* input,
  Geometry& g, int numberOfEigenpairs, const char* countName, lbo::EigenResult& spectrum,
  lbo::EigensolverType solver = lbo::EigensolverType::Block, bool outputArrays = false);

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

/// Whether the first input is a data set (or absent); else one error saying what is accepted.
bool AcceptInput(vtkAlgorithm* self, vtkInformationVector** inputVector);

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
