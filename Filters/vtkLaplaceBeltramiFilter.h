// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiFilter
 * @brief Base class of every LaplaceBeltrami filter: it owns the request, so that a filter only
 * holds its settings, their checks and one Execute.
 *
 * RequestData (a template method, the same for every filter):
 * 1. on a cloud distributed over MPI ranks, the whole request by the back-end for the reach
 *    the filter declares (GetPieceReach: the filter runs on its rank's piece grown by ghost
 *    points, or the distributed eigensolve); a filter that runs InExecute takes one path
 *    whatever the back-end, which answers the questions that differ (the request's
 *    Distribution, vtkLaplaceBeltramiDistribution.h);
 * 2. the input, as a vtkPolyData (below); an empty input gives empty outputs and no message,
 *    unless the filter must take part in a distributed run with an empty piece
 *    (ExecutesOnEmptyInput);
 * 3. the settings, by CheckSettings (each class checks its own and chains to its superclass;
 *    the ranges are those of the clamp macros, so each is written once);
 * 4. the input, by CheckInput (the filter's selected array, its sources);
 * 5. the geometry: the distinct points and their neighbour structures (unless the filter
 *    leaves it to the back-end's answers, PreparesGeometry);
 * 6. the output: the input passed through (points, cells, point and field data) with field
 *    data of its own; then Execute adds the filter's arrays;
 * 7. the arrays computed on the way (Normals, AreaElement, BoundaryPoints) and the settings
 *    they were computed with (RecordSettings, field data), which downstream filters read.
 * An exception from a library becomes one error; any error prints one message with the
 * filter's prefix (GetFailurePrefix) and leaves every output empty; a cancelled run returns
 * cleanly with empty outputs.
 *
 * Input and output: any vtkDataSet whose points the filters can use; the output is a
 * vtkPolyData with every input point in its order and all point and field data:
 * - a vtkPolyData keeps its cells and cell data;
 * - another point set (vtkUnstructuredGrid, vtkStructuredGrid, ...) keeps its surface: 2-D
 *   cells become polygons, 3-D cells give their boundary faces, lines and vertices stay, each
 *   with its cell data (as vtkGeometryFilter makes them, on the input's own points);
 * - image data and rectilinear grids, and point sets without cells, give one vertex cell per
 *   point, so that the cloud renders.
 * A vtkTable or another data object gives an error saying what is accepted.
 *
 * The number of neighbours is shared by every filter: k = 20 is enough for a stable tangent
 * plane (PCA) and a closed cell on irregular scans, and small enough for thin parts. Its default
 * FromInput takes the k the input's arrays were made with (field data NumberOfNeighbors, which
 * every filter records), so that a k chosen upstream flows down a chain, and 20 when the input
 * records none.
 *
 * @sa vtkLaplaceBeltramiAlgorithm vtkLaplaceBeltramiNormals
 */
#ifndef vtkLaplaceBeltramiFilter_h
#define vtkLaplaceBeltramiFilter_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class vtkFieldData;
class vtkLaplaceBeltramiRequest;
struct vtkLaplaceBeltramiPieceSettings;

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkLaplaceBeltramiFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The value of a setting that takes what the input's arrays were recorded with
  /// (ResolveSettings).
  enum SettingsFromInput
  {
    FromInput = -1
  };

  ///@{
  /**
   * The number k of nearest neighbours for the normals, the local spacing and the minimum
   * neighbourhood of a cell: FromInput (-1, the default) or 3-1000 (other values are clamped
   * to that range). FromInput takes the k recorded in the input's field data
   * (NumberOfNeighbors) and 20 when none is recorded. GetNumberOfNeighborsInUse() gives the k of
   * the last request.
   */
  void SetNumberOfNeighbors(int k);
  vtkGetMacro(NumberOfNeighbors, int);
  void SetNumberOfNeighborsToFromInput() { this->SetNumberOfNeighbors(FromInput); }
  int GetNumberOfNeighborsMinValue() const { return 3; }
  int GetNumberOfNeighborsMaxValue() const { return 1000; }
  int GetNumberOfNeighborsInUse() const { return this->NumberOfNeighborsInUse; }
  ///@}

  /**
   * The class of the back-end that runs this filter on clouds distributed over MPI ranks:
   * vtkLaplaceBeltramiMPIDistribution when the parallel module (LaplaceBeltrami::FiltersParallel)
   * is loaded, else vtkLaplaceBeltramiDistribution, which runs every input serially.
   */
  const char* GetDistributionClassName();

protected:
  vtkLaplaceBeltramiFilter() = default;
  ~vtkLaplaceBeltramiFilter() override = default;

  /// What a filter computes on its rank's piece of a distributed cloud, for the width of the
  /// ghost layer (Filters/Parallel/vtkLaplaceBeltramiMPI.h); ReachSpectrum: the spectrum of the
  /// whole cloud's operator (the distributed eigensolve; DescribePiece gives the pairs);
  /// InExecute: Execute runs on every rank, asking the back-end its questions (the basis, the
  /// functions and the sums of its rows); NotDistributed: the filter refuses a distributed cloud
  /// with an error.
  enum PieceReaches
  {
    ReachNormals = 0,
    ReachCells = 1,
    ReachOperator = 2,
    InExecute = 3,
    NotDistributed = 4,
    ReachSpectrum = 5
  };
  virtual int GetPieceReach() const = 0;

  /// The start of the filter's error messages, e.g. "Cannot compute area elements".
  virtual const char* GetFailurePrefix() const = 0;

  /// Chooses the value in use of each setting whose value is FromInput: what the input's arrays
  /// were recorded with (`recorded`, the input's field data, may be null), else the project's
  /// default. Called once per request, before everything else, so that a setting chosen upstream
  /// flows down a chain. Chain to the superclass first.
  virtual void ResolveSettings(vtkFieldData* recorded);

  /// Empty when every setting is a finite number in its range (the clamp macros let NaN
  /// through), else the error naming the first bad setting. Chain to the superclass first.
  virtual std::string CheckSettings();

  /// Adds to `fd` the settings the computed arrays were made with (`cells`: the cells were
  /// computed; `kernelWidth`: the t of an assembled heat kernel, else 0), which downstream
  /// filters compare with their own. Chain to the superclass first.
  virtual void RecordSettings(vtkFieldData* fd, bool cells, double kernelWidth);

  /// Empty when the input suits the filter (its selected array, its sources), else why not;
  /// called before the geometry is prepared, on a non-empty input. May keep what it read in the
  /// request (Selected, Given) for Execute.
  virtual std::string CheckInput(vtkLaplaceBeltramiRequest&) { return {}; }

  /// Whether the base class prepares the geometry before Execute (the default), or the
  /// back-end's answer does (the request's Distribution: serially it prepares the request's
  /// geometry, or a kept one; a distributed cloud's pieces have their own).
  virtual bool PreparesGeometry() const { return true; }

  /// Whether Execute runs on an empty input too (a rank of a distributed run must take part in
  /// its collective steps); then the back-end's answers stop Execute at once, with status 1, on
  /// an empty input that is not distributed.
  virtual bool ExecutesOnEmptyInput() const { return false; }

  /// Prepares the request's geometry (the distinct points, neighbour structures, settings checked
  /// against the cloud's scale). False when the filter must stop: the request's status is then
  /// what RequestData returns (1 when cancelled, 0 after one error).
  bool StartGeometry(vtkLaplaceBeltramiRequest& request);

  /// The filter's own work on a prepared request. Returns 1 on success (or when cancelled), 0 on
  /// an error (request.Fail(why) gives the message; the base class prints it with the prefix).
  virtual int Execute(vtkLaplaceBeltramiRequest& request) = 0;

  /// Fills in what a distributed run needs of this filter's settings (its neighbours, cells,
  /// normals, smoothing, export). Chain to the superclass first.
  virtual void DescribePiece(vtkLaplaceBeltramiPieceSettings& settings);

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) final;

  int NumberOfNeighbors = FromInput;
  int NumberOfNeighborsInUse = 20; // the k when the input records none

private:
  friend struct vtkLaplaceBeltramiAccess;
  /// On a distributed cloud: runs the whole request (by its Distribution, for the reach the
  /// filter declares) and returns true with `status` set; returns false at once, without
  /// communicating on one process, when the input is not distributed or the filter runs
  /// InExecute.
  bool RunDistributed(vtkLaplaceBeltramiRequest& request, int& status);
  int RequestDepth = 0; // a distributed run re-enters RequestData on its piece
  vtkLaplaceBeltramiFilter(const vtkLaplaceBeltramiFilter&) = delete;
  void operator=(const vtkLaplaceBeltramiFilter&) = delete;
};

#endif
