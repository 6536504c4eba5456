// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiDistribution
 * @brief How the LaplaceBeltrami filters run on a cloud distributed over MPI ranks: this
 * serial back-end finds every input serial; the parallel module's back-end replaces it through
 * VTK's object factory (private, not wrapped).
 *
 * Every filter request asks vtkLaplaceBeltramiDistribution::New() for its back-end. The filters
 * run one path whatever the back-end: they ask it the questions whose answers differ between one
 * process and many (the basis of my rows, the functions of my rows, the sums over the processes,
 * the heat flow and the heat distance of my rows), and this back-end answers each with the serial
 * computation. The parallel module's back-end (LaplaceBeltrami::FiltersParallel, built with
 * VTK's MPI modules: vtkLaplaceBeltramiMPIDistribution, Filters/Parallel/vtkLaplaceBeltramiMPI.h
 * says how a distributed run goes) overrides these hooks, as a VTK parallel class overrides its
 * serial one's, answers them with MPI on a distributed cloud and hands every other input back to
 * the serial answers here. Without it, or on one process, nothing communicates. The methods are
 * collective in the parallel back-end: every rank's filter calls them alike.
 */
#ifndef vtkLaplaceBeltramiDistribution_h
#define vtkLaplaceBeltramiDistribution_h

#include "vtkObject.h"

#include "vtkLaplaceBeltramiGeometry.h"

#include "lboGeodesic.h"
#include "lboNormals.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkInformationVector;
class vtkLaplaceBeltramiFilter;
class vtkLaplaceBeltramiOperatorAlgorithm;
class vtkLaplaceBeltramiRequest;
class vtkLaplaceBeltramiSpectralAlgorithm;
class vtkPointSet;

/// What a distributed run needs of a filter's own settings to grow its piece and agree its
/// normals; each filter class fills its part (vtkLaplaceBeltramiFilter::DescribePiece), so that
/// the parallel back-end reads no concrete filter.
struct vtkLaplaceBeltramiPieceSettings
{
  int NumberOfNeighbors = 20;
  double Radius = 0.0;       ///< the cell radius setting (0: RadiusFactor spacings)
  double RadiusFactor = 0.0; ///< 0 for a filter without cells
  lbo::NormalOptions Normals; ///< how the filter estimates the normals it computes
  bool KeepInputNormals = true; ///< whether usable input Normals are taken
  bool Smoothing = false;       ///< the Operator's Gaussian smoothing, and its width factor
  double SmoothingWidthFactor = 0.0;
  bool ExportOperator = false; ///< the Operator exports S (rows in the global numbering)
  int Eigenpairs = 0; ///< the pairs a filter of reach Spectrum computes
};

/// The serial heat method a filter keeps between runs (so that a second set of sources reuses
/// the factorizations): the geometry it was prepared on and the method; empty until
/// HeatGeodesics prepares it on a cloud that is not distributed.
struct vtkLaplaceBeltramiKeptHeat
{
  vtkLaplaceBeltramiInternals::Geometry Geometry;
  lbo::HeatGeodesics Method;
};

class vtkLaplaceBeltramiDistribution : public vtkObject
{
public:
  static vtkLaplaceBeltramiDistribution* New();
  vtkTypeMacro(vtkLaplaceBeltramiDistribution, vtkObject);
  using Geometry = vtkLaplaceBeltramiInternals::Geometry;

  /// What a filter computes on owned points, for the ghost width.
  enum class Reach
  {
    Normals,
    Cells,
    Operator,
    Spectrum ///< the filter's output is the spectrum itself (the eigensolve)
  };

  /// The serial RequestData, called on the rank's piece with its ghosts.
  using SerialRequest = std::function<int(vtkInformationVector**, vtkInformationVector*)>;

  /// When the input is distributed: runs the filter on the rank's piece (normals agreed first,
  /// then `serial` on the piece grown by ghosts of width `reach`, unless reach is Normals), keeps
  /// the owned points in the output, sets `status` (what RequestData returns) and returns true;
  /// for reach Spectrum, the distributed eigensolve of the filter's operator rows of the owned
  /// points (vtkLaplaceBeltramiPieceSettings::Eigenpairs pairs; a build without SLEPc: an
  /// error) into its point arrays and spectrum table.
  /// Returns false at once, without communicating on one process, when it is not distributed.
  /// Collective: every rank's filter must call it.
  virtual bool Run(vtkAlgorithm* self, const char* what, Reach reach, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, const SerialRequest& serial, int& status);

  /// The questions whose answers differ between one process and many, asked by every filter on
  /// its one path (its Execute never asks which back-end it has). Each method below does the
  /// serial work here; the parallel back-end answers for a distributed cloud and hands the
  /// others back to these. Each returns false when the filter must stop with `request.Status`
  /// (1: empty input or cancelled; 0: after one error, in `request.Error` or already printed).

  /// The first `count` eigenpairs of the filter's operator on this process's rows, into the
  /// request (vtkLaplaceBeltramiSpectralAlgorithm::GetBasis says what it holds): here the
  /// request's geometry prepared, then the input's eigenbasis when it has one made with the
  /// filter's settings, else the computed one ("ask for fewer <countName>").
  virtual bool Eigenbasis(vtkLaplaceBeltramiSpectralAlgorithm* self,
    vtkLaplaceBeltramiRequest& request, int count, const char* countName, bool values,
    bool spacing);

  /// The implicit heat flow (a filter's Implicit method) of lbo::ImplicitHeatFlow, `steps`
  /// backward-Euler steps (A + (time / steps) S) f_{j+1} = A f_j of the selected array's
  /// values on this process's rows (request.Selected and request.Given, as SelectedFunctions
  /// gives them) into `r`. `refusal`, when not empty, is why the filter's settings cannot run
  /// it (the first error). A `time` that is not positive becomes timeFactor h^2, h the cloud's
  /// median spacing. Here: the geometry prepared, the operator built within the memory limit and
  /// factorized once, on the distinct points (share-weighted means of coincident ones).
  virtual bool ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self,
    vtkLaplaceBeltramiRequest& request, int steps, double timeFactor, const std::string& refusal,
    double& time, Eigen::MatrixXd& r);

  /// The heat geodesics: the heat method of lbo::HeatGeodesics from the points where the selected
  /// array is nonzero (SourcePoints), t = timeFactor h^2 (h the cloud's median spacing; `time`
  /// gets t), `distance` one value per point of this process's output. Here the method `kept`
  /// (the caller's, between runs) is prepared on the request's geometry when it is not yet, and
  /// its geometry is the one the output records (request.Kept).
  virtual bool HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self,
    vtkLaplaceBeltramiRequest& request, double timeFactor, vtkLaplaceBeltramiKeptHeat& kept,
    Eigen::VectorXd& distance, double& time);

  /// The selected array's values on this process's rows (SelectedArray, then PointFunctions of
  /// vtkLaplaceBeltramiArrays.h; none on an empty input) into request.Selected and
  /// request.Given: false after one error "<what>: <why>." on this process or any other (Agree).
  bool SelectedFunctions(vtkLaplaceBeltramiFilter* self, vtkLaplaceBeltramiRequest& request);

  /// Whether `ok` holds on every process of the request (here `ok` itself); on a distributed
  /// cloud, when not, rank 0 prints the one error, the failing rank's own. Collective there.
  virtual bool Agree(vtkAlgorithm* self, const char* what, bool ok);

  /// The sum over the processes of the request of each one's `local` (here `local` itself);
  /// on a distributed cloud added in rank order so that every rank gets the same bits whatever
  /// MPI's reduction order (a rank without points may pass an empty or smaller zero matrix).
  /// Collective there.
  virtual Eigen::MatrixXd SumOverRanks(const Eigen::MatrixXd& local);

  /// For the filters that do not run distributed yet (Skeleton): on distributed input one error
  /// saying so (`why`, or by default that the filter's sums over the whole cloud do not run
  /// distributed yet), `status` 0, and true; false (no communication on one process) otherwise.
  /// Collective.
  virtual bool Refuse(vtkAlgorithm* self, const char* what, vtkInformationVector** inputVector, int& status,
    const char* why = nullptr);

  /// Whether a failure of this distributed request ended it on every rank together (the ranks
  /// decided so with one reduction of their status before a collective, and rank 0 printed the
  /// one error, naming the rank it came from): RequestData then returns 1 with empty outputs on
  /// every rank, so that VTK's executive adds no "returned failure" line on each rank. False in
  /// the serial back-end.
  virtual bool EndedTogether() const { return false; }

  /// The input points where the filter's selected array is nonzero into `chosen`, `sources` the
  /// array; empty, or why the array is unusable (none selected included).
  static std::string SourcePoints(
    vtkAlgorithm* self, vtkPointSet* input, std::vector<long long>& chosen, vtkDataArray*& sources);

  /// The median spacing of the whole cloud: the global median over all ranks during a
  /// distributed run, else the median of g's spacings.
  static double MedianSpacing(const Geometry& g);

protected:
  vtkLaplaceBeltramiDistribution() = default;
  ~vtkLaplaceBeltramiDistribution() override = default;

private:
  vtkLaplaceBeltramiDistribution(const vtkLaplaceBeltramiDistribution&) = delete;
  void operator=(const vtkLaplaceBeltramiDistribution&) = delete;
};

#endif
