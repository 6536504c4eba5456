// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiDistributed.h
 * @brief The LaplaceBeltrami filters on a cloud distributed over MPI ranks (ParaView's MPI
 * engine: pvbatch, pvserver): ghost points, reductions and the distributed eigensolve (private,
 * not wrapped).
 *
 * A filter's input is distributed when the global controller (vtkMultiProcessController) is an
 * MPI controller with more than one process and more than one rank holds points. Otherwise
 * nothing here communicates and the filter runs serially, exactly as without MPI.
 *
 * On distributed input every rank computes on its own (owned) points, with a layer of ghost
 * points from the other ranks within a width w of its points' bounding box, so that the values
 * on owned points equal those of the serial run on the whole cloud (to round-off):
 * 1. Normals: the rank's points plus ghosts within w_n = 3 r_k (r_k the largest k-th neighbour
 *    distance of any rank's owned points, reduced over the ranks: the PCA of a point needs its k
 *    nearest neighbours, whose merge and outlier decisions need theirs, and those the k-th
 *    distances of their neighbours). The consistent orientation is then made to agree across the
 *    pieces: every rank compares its normals on the ghost points within w_n of its box with
 *    their owners' (sent by global row), and whole pieces are flipped along a spanning tree of
 *    the pieces from the piece holding the highest point (the seed of the serial orientation).
 *    Centroid orientation instead points every normal away from the whole cloud's centroid, the
 *    ranks' sums of their owned distinct points added in rank order (no agreement needed).
 *    The other filters compute the normals on their own, wider piece (below), which holds w_n:
 *    one exchange and one neighbour structure (PrepareCloud) serve the normals and the filter's
 *    run on the piece (vtkLaplaceBeltramiInternals::PreparedCloud), the ghosts' normals being
 *    their owners'. Only the operator's smoothing, whose width needs the median spacing, builds
 *    the normals' piece first and then the wider one.
 * 2. Cells (areas, boundary flags): the rank's points, with the agreed normals, plus ghosts
 *    within w_c = 2 delta + 3 r_k (delta the largest cell radius, Radius or RadiusFactor times the
 *    largest local spacing: a cell is bounded by neighbours within 2 delta, and their merge and
 *    outlier decisions reach 3 r_k further).
 * 3. The finite-volume operator: w_o = 4 delta + 3 r_k (a row couples p to the points j that
 *    bound its cell, within 2 delta, and the weight l_jp needs j's cell too); with the operator's
 *    Smoothing also the Gaussian's radius 6 sqrt(SmoothingWidthFactor) h (h the median spacing,
 *    a global median over the owned points of all ranks).
 * Global ids order the points on every rank (the input's global-id attribute, else rank offset
 * plus local index), so that a piece sees its points in the serial order; a piece's coordinates
 * are centred on the whole cloud's per-axis median (GlobalMedian, a bisection over the ranks), as
 * the serial run's are, and neighbours equally far come by index (lboNeighbors.h), so that the
 * per-point arrays on owned points are the serial run's bit for bit (measured; the tests allow
 * round-off).
 *
 * The filters built on the eigenbasis (Reconstruction, SpectralFilter, Signatures) take the
 * owned points' rows of the distributed eigensolve (Eigenbasis); their only sums over the whole
 * cloud, the coefficients <f, h_k>_A, are the ranks' partial sums added in rank order
 * (SumOverRanks), and their parameters that follow the spectrum or the spacing use the global
 * eigenvalues and median spacing; the rest is per point.
 *
 * SpectralFilter's Implicit method (ImplicitHeatFlow) solves with the whole cloud's A + t S:
 * the same owned operator rows in global numbering go into a distributed factorization
 * (vtkLaplaceBeltramiSlepc.h LinearSolver: PETSc, MUMPS's Cholesky, assembled by the one
 * function that assembles the eigensolve's S), factorized once for all steps and components.
 *
 * GeodesicDistance (HeatGeodesics) factorizes A + t S and S + eps A the same way; its gradient and
 * divergence steps read only the operator neighbours of an owned point (within 2 delta, inside
 * w_o), so no wider ghost layer is needed: the heat solution u and then the field X are sent from
 * their owners to the piece's ghosts by global row (GhostValues), and each rank computes both
 * steps on its owned points.
 *
 * Coincident points and detached outliers (lboMerge.h) are decided on each piece, where an owned
 * point's decision is the whole cloud's (its neighbours are all there). The solves run on the
 * whole cloud's distinct points, as in serial: a group of coincident points is one row, held by
 * the rank owning its lowest global id, whether or not the group is split over the ranks. Each
 * rank numbers the groups it holds, the piece's points learn their rows from their owners, and
 * every owned point then takes its distinct point's values (FetchRows) and its share of the
 * area; functions given per point are reduced to the distinct points as share-weighted means
 * (AddToRows). The merge warnings count the whole cloud and come once, from rank 0.
 *
 * The widths follow the largest r_k of any point: a few far points (isolated outliers) widen
 * every piece's band, so that each rank holds much of the cloud (correct, but the memory is not
 * spread); rank 0 warns then (WarnWideBand).
 *
 * The Operator's ExportOperator gives each rank its rows of the whole cloud's S in that global
 * numbering (ExportRows; no solver needed).
 *
 * Not distributed (an error saying so): Skeleton (its contraction and searches run over the
 * whole cloud) and the heat-kernel operator (its default width is a global median and its
 * adaptive widths spread over many neighbour rings). The eigensolve and the linear solves need
 * PETSc/SLEPc in the build.
 */
#ifndef vtkLaplaceBeltramiDistributed_h
#define vtkLaplaceBeltramiDistributed_h

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkInformationVector;
class vtkLaplaceBeltramiEigenvectors;
class vtkLaplaceBeltramiOperatorAlgorithm;
class vtkPointSet;

namespace vtkLaplaceBeltramiInternals
{
struct Geometry;
}

namespace vtkLaplaceBeltramiDistributed
{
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
bool Run(vtkAlgorithm* self, const char* what, Reach reach, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const SerialRequest& serial, int& status);

/// The same for vtkLaplaceBeltramiEigenvectors: the operator rows of the owned points go into
/// a distributed eigensolve (vtkLaplaceBeltramiSlepc.h), or, in a build without SLEPc, an error
/// says that this build has no distributed eigensolver.
bool RunEigenvectors(vtkLaplaceBeltramiEigenvectors* self, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, int& status);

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
/// without points gets empty matrices and output), and 0 after one error on every rank.
/// Collective.
int Eigenbasis(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, int count, const char* countName,
  vtkLaplaceBeltramiInternals::Geometry& g, Eigen::MatrixXd& basis, std::vector<double>& area,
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
/// success, 0 after one error on every rank (a build without SLEPc: that it has no distributed
/// linear solver). Collective.
int ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, int steps, double timeFactor,
  double& time, vtkLaplaceBeltramiInternals::Geometry& g, const PointFunctions& functions,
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
int HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, double timeFactor,
  const SourcePoints& sources, Eigen::VectorXd& distance, double& time);

/// The point functions of the filter's selected array on `input`'s points (SelectedArray, then
/// PointFunctions of vtkLaplaceBeltramiInternals.h; none when `input` is null or empty): false
/// after one error "<what>: <why>." on this rank or, during a `distributed` run, on any rank
/// (Agree, collective then). For the filters that take an array (Reconstruction, SpectralFilter).
bool SelectedFunctions(vtkAlgorithm* self, const char* what, vtkPointSet* input, bool distributed,
  const vtkLaplaceBeltramiInternals::Geometry& g, vtkDataArray*& selected, Eigen::MatrixXd& f);

/// During a distributed run (after Eigenbasis returned 1): whether `ok` holds on every rank;
/// the ranks where it held report that another process failed. Collective.
bool Agree(vtkAlgorithm* self, const char* what, bool ok);

/// During a distributed run (after Eigenbasis returned 1): the sum over the ranks of each
/// rank's `local`, added in rank order so that every rank gets the same bits whatever MPI's
/// reduction order (a rank without points may pass an empty or smaller zero matrix). Collective.
Eigen::MatrixXd SumOverRanks(const Eigen::MatrixXd& local);

/// For the filters that do not run distributed yet (Skeleton): on distributed input one error
/// saying so (`why`, or by default that the filter's sums over the whole cloud do not run
/// distributed yet), `status` 0, and true; false (no communication on one process) otherwise.
/// Collective.
bool Refuse(vtkAlgorithm* self, const char* what, vtkInformationVector** inputVector, int& status,
  const char* why = nullptr);

/// The median spacing of the whole cloud: the global median over all ranks during a
/// distributed run, else the median of g's spacings.
double MedianSpacing(const vtkLaplaceBeltramiInternals::Geometry& g);
}

#endif
