// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiDistribution
 * @brief How the LaplaceBeltrami filters run on a cloud distributed over MPI ranks: this
 * serial back-end finds every input serial; the parallel module's back-end replaces it through
 * VTK's object factory (private, not wrapped).
 *
 * Every filter request asks vtkLaplaceBeltramiDistribution::New() for its back-end. Without the
 * parallel module (LaplaceBeltrami::FiltersParallel, built with VTK's MPI modules; its back-end
 * vtkLaplaceBeltramiMPIDistribution, Filters/Parallel/vtkLaplaceBeltramiMPI.h, says how a
 * distributed run goes), or on one process, each method below says "not distributed" at once,
 * without communicating, and the filter runs serially. The methods are collective in the
 * parallel back-end: every rank's filter calls them alike.
 */
#ifndef vtkLaplaceBeltramiDistribution_h
#define vtkLaplaceBeltramiDistribution_h

#include "vtkObject.h"

#include "lboNormals.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkInformationVector;
class vtkLaplaceBeltramiOperatorAlgorithm;
class vtkLaplaceBeltramiSpectralAlgorithm;
class vtkPointSet;

namespace vtkLaplaceBeltramiInternals
{
struct Geometry;
}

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
    Operator
  };

  /// The serial RequestData, called on the rank's piece with its ghosts.
  using SerialRequest = std::function<int(vtkInformationVector**, vtkInformationVector*)>;

  /// When the input is distributed: runs the filter on the rank's piece (normals agreed first,
  /// then `serial` on the piece grown by ghosts of width `reach`, unless reach is Normals), keeps
  /// the owned points in the output, sets `status` (what RequestData returns) and returns true.
  /// Returns false at once, without communicating on one process, when it is not distributed.
  /// Collective: every rank's filter must call it.
  virtual bool Run(vtkAlgorithm* self, const char* what, Reach reach, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector, const SerialRequest& serial, int& status);

  /// The same for the Eigenvectors filter (its `pairs` smallest eigenpairs): the operator rows of the owned points go into
  /// a distributed eigensolve (vtkLaplaceBeltramiSlepc.h), or, in a build without SLEPc, an error
  /// says that this build has no distributed eigensolver.
  virtual bool RunEigenvectors(vtkLaplaceBeltramiSpectralAlgorithm* self, int pairs,
    vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status);

  /// For the filters built on the first eigenpairs (vtkLaplaceBeltramiReconstruction,
  /// SpectralFilter, Signatures): the
  /// distributed counterpart of vtkLaplaceBeltramiInternals::Eigenbasis. When the input is
  /// distributed, the first `count` eigenpairs (at most the number of points of all ranks) on this
  /// rank's owned points: the input's Eigenvector_000... and AreaElement when every rank's piece
  /// has them, made with the filter's settings (else a warning, as in serial), otherwise the
  /// distributed eigensolve of RunEigenvectors. `g` gets the owned points centred on the whole
  /// cloud's per-axis median, as in serial (only InputPoints and Center are set), and `output`
  /// the owned points with the input passed through, the arrays the eigensolve computed (Normals,
  /// AreaElement, BoundaryPoints) and the recorded settings, as the serial filter's output holds
  /// them. With `values`, also the eigenvalues (the input's field data Eigenvalues are then
  /// required, as in serial), the same on every rank, a rank without points included. With
  /// `medianSpacing`, also the median point spacing of the whole cloud (the global median over the
  /// owned points of all ranks, each spacing computed on the piece with its ghosts: the serial
  /// lbo::Median of the cloud's spacings), on every rank. Returns -1 at once when the input is
  /// not distributed (no communication on one process; nothing set), 1 on success (a rank
  /// without points gets empty matrices and output), and 0 on every rank after one
  /// error, printed by rank 0 (EndedTogether).
  /// Collective.
  virtual int Eigenbasis(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
    vtkInformationVector** inputVector, vtkPointSet* output, int count, const char* countName,
    Geometry& g, Eigen::MatrixXd& basis, std::vector<double>& area,
    Eigen::VectorXd* values = nullptr, double* medianSpacing = nullptr);

  /// Fills the functions to filter (rows: g's owned points) or says why it cannot.
  using PointFunctions = std::function<std::string(Eigen::MatrixXd&)>;

  /// For SpectralFilter's Implicit method: when the input is distributed, the heat flow of
  /// lbo::ImplicitHeatFlow, `steps` backward-Euler steps (A + (time / steps) S) f_{j+1} = A f_j, on
  /// the whole cloud's operator: the owned points' operator rows as for the eigensolve (the piece
  /// grown by ghosts, global rows), one distributed factorization (vtkLaplaceBeltramiSlepc.h
  /// LinearSolver) for all steps and columns. `g` gets the owned points centred on the whole
  /// cloud's per-axis median (InputPoints, Center), then `functions` (called on every rank, also
  /// one without points) fills `f`; `r` gets the flowed functions. A `time` that is not positive
  /// becomes timeFactor h^2, h the whole cloud's median spacing. `output` as for Eigenbasis.
  /// Returns -1 at once when the input is not distributed (no communication on one process), 1 on
  /// success, 0 on every rank after one error (a build without SLEPc: that it has no distributed
  /// linear solver). Collective.
  virtual int ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
    vtkInformationVector** inputVector, vtkPointSet* output, int steps, double timeFactor,
    double& time, Geometry& g, const PointFunctions& functions,
    Eigen::MatrixXd& f, Eigen::MatrixXd& r);

  /// Fills the indices of the owned points that are sources or says why it cannot.
  using SourcePoints = std::function<std::string(std::vector<long long>&)>;

  /// For GeodesicDistance: when the input is distributed, the heat method of lbo::HeatGeodesics
  /// on the whole cloud's operator (the owned points' rows as for the eigensolve, each of its two
  /// matrices, A + t S and S + eps A, factorized by the distributed linear solver), t = timeFactor
  /// h^2 (h the whole cloud's median spacing, set in `time`), the sources given by `sources` on
  /// each rank (called on every rank, also one without points). The gradient and divergence steps
  /// are per point (lbo::HeatFlux): each rank computes them on its owned points from their columns
  /// of the operator on the piece, after u and then the field X were sent from their owners to the
  /// piece's ghosts, so the operator's ghost width suffices (both steps read only the operator's
  /// neighbours of an owned point). `distance` gets the owned points' distances, `output` as for
  /// Eigenbasis. Returns -1 at once when the input is not distributed, 1 on success, 0 after one
  /// error on every rank (a build without SLEPc: that it has no distributed linear solver).
  /// Collective.
  virtual int HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
    vtkInformationVector** inputVector, vtkPointSet* output, double timeFactor,
    const SourcePoints& sources, Eigen::VectorXd& distance, double& time);

  /// The point functions of the filter's selected array on `input`'s points (SelectedArray, then
  /// PointFunctions of vtkLaplaceBeltramiInternals.h; none when `input` is null or empty): false
  /// after one error "<what>: <why>." on this rank or, during a `distributed` run, on any rank
  /// (Agree, collective then). For the filters that take an array (Reconstruction, SpectralFilter).
  bool SelectedFunctions(vtkAlgorithm* self, const char* what, vtkPointSet* input, bool distributed,
    const Geometry& g, vtkDataArray*& selected, Eigen::MatrixXd& f);

  /// During a distributed run (after Eigenbasis returned 1): whether `ok` holds on every rank;
  /// when not, rank 0 prints the one error, the failing rank's own. Collective.
  virtual bool Agree(vtkAlgorithm* self, const char* what, bool ok);

  /// During a distributed run (after Eigenbasis returned 1): the sum over the ranks of each
  /// rank's `local`, added in rank order so that every rank gets the same bits whatever MPI's
  /// reduction order (a rank without points may pass an empty or smaller zero matrix). Collective.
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
