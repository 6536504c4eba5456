// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiPiece.h
 * @brief What the files of a distributed run share (private to the parallel module, not
 * wrapped): a rank's Piece of the cloud with its ghosts and the functions that build and use it,
 * declared here in namespace vtkLaplaceBeltramiMPI::detail and defined by job in
 * vtkLaplaceBeltramiPiece.cxx (piece and ghosts, the ghost-width policy),
 * vtkLaplaceBeltramiRowExchange.cxx (rows of matrices distributed by global row),
 * vtkLaplaceBeltramiAgreedNormals.cxx (normals that agree across the pieces) and
 * vtkLaplaceBeltramiMPI.cxx (the preparation every distributed run starts with), for the runs
 * there and in vtkLaplaceBeltramiMPIEigensolve.cxx and vtkLaplaceBeltramiMPIHeat.cxx.
 * vtkLaplaceBeltramiMPI.h says how a distributed run works.
 */
#ifndef vtkLaplaceBeltramiPiece_h
#define vtkLaplaceBeltramiPiece_h

#include "vtkLaplaceBeltramiCommunicator.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiMPI.h"

#include "vtkCommunicator.h"
#include "vtkMPIController.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#if defined(LAPLACEBELTRAMI_HAVE_SLEPC)
#include "lboSlepc.h"
#endif

#include <functional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

class vtkAlgorithm;
class vtkInformationVector;
class vtkPointData;

namespace vtkLaplaceBeltramiMPI
{
namespace internals = vtkLaplaceBeltramiInternals;

namespace detail
{
// A filter's serial run on a rank's piece: with the whole cloud's median spacing (when known)
// and centre (internals::PieceRun).
struct Scope
{
  Scope(double medianSpacing, const Eigen::Vector3d& center)
    : Saved(internals::InPiece)
  {
    ++internals::InPiece.Depth;
    internals::InPiece.Center = center;
    internals::InPiece.MedianSpacing = medianSpacing;
  }
  ~Scope() { internals::InPiece = this->Saved; }
  internals::PieceRun Saved;
};

// The global MPI controller when it has more than one process and no piece's run is under way,
// else null.
vtkMPIController* Controller();

// The ghost reach per region (vtkLaplaceBeltramiMPI.h, "Ghost reach"): what each rank knows of
// the k-th neighbour distances r_k, for the widths of its requests.
struct GhostRegions
{
  bool Mapped = false;
  // The coarse grid over the whole cloud's box: cells of side Side (the power of two from three
  // to six median r_k: some 60 to 240 points of a surface, few enough that a cell's width
  // follows its own region) from Origin, a multiple of Side.
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Side = 1.0;
  double Median = 0.0;       // the median r_k of every 16th point (among its rank's points)
  std::vector<double> Reach; // per owned point: an upper bound of its r_k (exact when far)
  std::vector<char> Far;     // per owned point: far, its requests its own (see the header)
  // Every rank's occupied cells: the largest Reach of their points, and whether one of them is
  // not far.
  std::unordered_map<long long, std::pair<double, bool>> Cells;
  std::vector<double> FarPoints; // this rank's far points: x, y, z, r_k
  double Widest = 0.0;           // the largest r_k that set a width of the last requests
};

// A reach's width for the largest r_k of a region.
using Width = std::function<double(double)>;

// A rank's part of a distributed run: its owned points and, once extended, its piece with ghosts.
struct Piece
{
  vtkMPIController* Controller = nullptr;
  int Rank = 0;
  int Size = 1;
  vtkSmartPointer<vtkPointSet> Input;
  vtkIdType Owned = 0;
  vtkIdType GlobalSize = 0;
  vtkIdType FirstRow = 0;     // the global row of the first owned point (rank offset)
  std::vector<vtkIdType> RowFirst; // per rank its FirstRow, then GlobalSize
  std::vector<vtkIdType> Gid; // per owned point
  double Bounds[6] = { 1, -1, 1, -1, 1, -1 };
  double Diagonal = 0.0; // of the whole cloud's bounding box
  Eigen::Vector3d Center = Eigen::Vector3d::Zero(); // the whole cloud's per-axis median

  // The piece with its ghosts, in ascending global id.
  vtkSmartPointer<vtkPolyData> Extended;
  std::vector<vtkIdType> ExtendedGid;
  std::vector<int> ExtendedOwner;
  std::vector<vtkIdType> ExtendedRow;
  std::vector<vtkIdType> OwnedAt; // per owned point: its index in Extended
  // The piece's cloud (PrepareCloud on Extended with K neighbours), built once for the normals
  // and handed to the filter's run on the piece; empty when that run must build its own.
  internals::Geometry Cloud;
  int K = 20;

  // The whole cloud's distinct points (lboMerge.h: coincident points merged, outliers detached),
  // numbered over the ranks for the distributed solves (OperatorOnPiece): rank r's rows are the
  // distinct points whose representative (the group's lowest global id) it owns, in the order of
  // its owned points, from DistinctFirst[r]. With every point distinct and kept, these are the
  // rows above.
  std::vector<vtkIdType> DistinctFirst; // per rank, then the number of distinct points
  std::vector<vtkIdType> DistinctOf;    // per owned point: the global row of its distinct point
  std::vector<double> Share;            // per owned point: its share of its distinct point
  std::vector<double> OwnedArea;        // per owned point: its area element (Share times A)

  GhostRegions Regions; // MapReach: the r_k per region that set the ghost widths

  double AllMax(double v) const
  {
    double r = v;
    this->Controller->AllReduce(&v, &r, 1, vtkCommunicator::MAX_OP);
    return r;
  }
  int AllMin(int v) const
  {
    int r = v;
    this->Controller->AllReduce(&v, &r, 1, vtkCommunicator::MIN_OP);
    return r;
  }
};

// Piece and ghosts (vtkLaplaceBeltramiPiece.cxx).

// Owned point i's coordinates, in double.
void OwnedPoint(const Piece& piece, vtkIdType i, double x[3]);

// The median of the values of all ranks, the value the serial lbo::Median gives on the whole
// cloud (the one of rank (n - 1) / 2 in ascending order), the same on every rank: found by
// bisection on the values' order-preserving 64-bit keys, each step counting the values at or
// below a key over the ranks (64 reductions of one count; no rank holds more than its own
// values). Collective.
double GlobalMedian(vtkMPIController* controller, const std::vector<double>& mine);

// Every rank's values, concatenated in rank order, on every rank. Collective.
std::vector<double> GatherAll(vtkMPIController* controller, const std::vector<double>& mine);

// piece: this rank's owned points of `input`, their global ids and rows, the bounds, the whole
// cloud's diagonal and per-axis median centre. Collective.
void Begin(Piece& piece, vtkMPIController* controller, vtkPointSet* input);

// The owned points with the arrays of `extra` and, with `inputArrays`, the input's other point
// arrays, their coordinates in double, global ids, owner and global row, for an exchange. The
// normals' exchanges need no input array: each array left out is one less to send per point.
vtkSmartPointer<vtkPolyData> Source(const Piece& piece, vtkPointData* extra, bool inputArrays);


// piece.Extended: the owned points of `source` and the ghosts of `received`, in ascending global
// id, with the source's arrays (helpers excluded) and the input's field data.
void Extend(Piece& piece, vtkPolyData* source, vtkPolyData* received);

// The output on the owned points: the input passed through, plus the arrays the piece's run
// computed (or that were `injected` into the piece), restricted to the owned points.
void Restrict(const Piece& piece, vtkPointSet* extendedOutput,
  const std::set<std::string>& injected, vtkPointSet* output);

// Runs `serial` on piece.Extended; the piece's output on port 0 (a vtkPolyData) in `result`,
// the other ports in new objects of their types.
int RunOnPiece(Piece& piece, const SerialRequest& serial, vtkInformationVector* outputVector,
  double medianSpacing, vtkSmartPointer<vtkPolyData>& result);

// piece.Extended: the owned points and the other ranks' points that the `width` of their
// regions asks for (Exchange), with the input's arrays when `inputArrays`; and its cloud in
// piece.Cloud (PrepareCloud with piece.K neighbours). The far points whose piece did not hold
// what their own reach assumed (FarPointsHeld) then take their cell's width, and the piece is
// grown again. Maps the reach first (MapReach) when not yet done. Returns 0 on every rank after a
// failure on any (Proceed).
int GrowPiece(vtkAlgorithm* self, const char* what, Piece& piece, const Width& width,
  bool inputArrays);

// The number of ghost points of this process's last piece (Extend), for the tests and
// benchmarks (vtkLaplaceBeltramiMPIDistribution::GetLastGhostCount).
vtkIdType& LastGhostCount();

// The stage of a distributed run, shown beside ParaView's progress bar (before the piece's own
// stages, which start at 0.05).
void Stage(vtkAlgorithm* self, const char* text, double progress);

// The ghost-width policy (vtkLaplaceBeltramiPiece.cxx).

// What the filter says of its settings for its piece (vtkLaplaceBeltramiFilter::DescribePiece):
// neighbours, cells, normals, smoothing, export; the defaults for another algorithm.
vtkLaplaceBeltramiPieceSettings Settings(vtkAlgorithm* self);

// The ghost width of the filter's reach for a region whose largest r_k is `rk` (see the header).
double GhostWidth(vtkAlgorithm* self, Reach reach, double rk, double median);

// The ghost reach per region (vtkLaplaceBeltramiGhostReach.cxx).

// piece.Regions: each owned point's r_k among the owned points (an upper bound: a subset's k-th
// neighbour is no nearer; the whole cloud's diagonal on a rank of k points or fewer; a point
// with k others closer than its cell's largest so far gets that largest, so that each cell's
// largest is found at the cost of a count for most points) and the median of a sample; for the
// points whose bound exceeds twice the outlier factor (lboMerge.h) times that median, their k-th
// distinct distance (every rank's 2k nearest points merged, distances within 1e-6 of each other
// counted once), far when it still does and no other far point lies within it; the grid, and its
// cells (MapCells). The search runs on the filters' threads. Collective.
void MapReach(vtkAlgorithm* self, Piece& piece);

// piece.Regions.Cells and FarPoints from the owned points' Reach and Far. Collective.
void MapCells(Piece& piece);

// The width of the cell holding x: the fixed point w = width(rho), rho the largest r_k of the
// cells that meet the cell's box grown by w (in rho).
double CellWidth(const GhostRegions& g, const double x[3], const Width& width, double& rho);

// The other ranks' points of their `source` (Source) that this rank's regions ask for: each cell
// holding an owned point that is not far, its box grown by its CellWidth; each far point the
// ball of its r_k, then, about each point received within it, the ball of that point's
// CellWidth. Collective.
vtkSmartPointer<vtkPolyData> Exchange(Piece& piece, vtkPolyData* source, const Width& width);

// Per point of piece.Extended: whether it lies within three r_k of an owned point's cell (the
// cell's box grown by its CellWidth for 3 r_k), where the piece's normals are its own.
std::vector<char> NearOwnedCells(const Piece& piece);

// The global ids (as doubles, every rank's) of the far points whose piece (piece.Cloud) does not
// show them detached with k kept points within their r_k, as their own reach assumes. Collective.
std::vector<double> FarPointsHeld(const Piece& piece);

// The whole cloud's median spacing: the spacings of the owned distinct points of piece.Cloud
// gathered, then the serial Median. Collective.
double WholeMedianSpacing(const Piece& piece);

// A warning (rank 0) when the pieces' ghosts outnumber their owned points and a few far points
// set the widths: the largest r_k that set a width of any rank's requests (Regions.Widest) gives
// a spacing more than twice the outlier threshold (lboMerge.h OutlierFactor) times the median
// spacing. The far points that take their own reach never set one; those that cannot (a cluster
// of them, or one whose piece did not hold what its reach assumed) make the pieces about them
// hold much of the others, so the memory is not spread over the ranks. Collective.
void WarnWideBand(vtkAlgorithm* self, const Piece& piece);

// Row exchange (vtkLaplaceBeltramiRowExchange.cxx).

// Rows of a matrix distributed by rows over the ranks, rank r holding rows first[r] to
// first[r + 1] - 1 of it in `mine`: row rows[j] (a global row) in row j of the result. Each
// rank sends the rows it holds that another asks for (one request and one reply per pair of
// ranks); every rank passes as many columns. Collective.
Eigen::MatrixXd FetchRows(const Piece& piece, const std::vector<vtkIdType>& first,
  const std::vector<vtkIdType>& rows, const Eigen::MatrixXd& mine);

// The transpose of FetchRows: the rows `values` (one per entry of `rows`, global rows) added
// into the rows this rank holds (first[rank] to first[rank + 1] - 1), each row's contributions
// summed in the order of their rank, then of their place in `rows` (this rank's own sent through
// the exchange too, so that the order holds). Collective.
Eigen::MatrixXd AddToRows(const Piece& piece, const std::vector<vtkIdType>& first,
  const std::vector<vtkIdType>& rows, const Eigen::MatrixXd& values);

// The values of the piece's points (Extended x columns) from the owned points' values (Owned x
// columns, every rank the same columns): the owned rows copied, each ghost's row sent by its
// owner. Collective.
Eigen::MatrixXd GhostValues(const Piece& piece, const Eigen::MatrixXd& owned);

// Agreed normals (vtkLaplaceBeltramiAgreedNormals.cxx).

// The normals of the piece's points (3 x Extended) on the piece's cloud, made to agree across the
// pieces: the owned points' columns are the serial run's normals (a far point's those of its
// nearest kept point, sent by that point's owner); with `ghosts` each ghost's column is its
// owner's, else the piece's own. The pieces' agreement is measured on the ghosts within three
// r_k (their cell's) of the owned points' cells. Collective.
void AgreedNormals(vtkAlgorithm* self, const Piece& piece, bool ghosts, lbo::Normals& normals);

// The agreed normals of the piece's points (3 x Extended) as the normals of its cloud, for the
// filter's run on the piece: computed, as in the serial run, and used as they are.
void TakeNormals(Piece& piece, const lbo::Normals& normals);

// The start of every distributed run (vtkLaplaceBeltramiMPI.cxx).

// Both distributed runs up to the piece with its ghosts, its cloud (piece.Cloud, for the
// filter's run on the piece) and agreed normals (and the global median spacing when the
// operator's smoothing needs it or `wantMedian`). Returns 0 on every rank after a failure on any
// (Proceed).
int Prepare(vtkAlgorithm* self, const char* what, Reach reach, vtkMPIController* controller,
  vtkPointSet* input, Piece& piece, std::set<std::string>& injected, bool& done,
  vtkPointSet* output, double& median, bool wantMedian = false);

// The MPI controller when the input is distributed (more than one rank holds points), else null;
// from then on the request's decisions go through its communicator (Communicator::Open).
vtkMPIController* Distributed(
  vtkAlgorithm* self, vtkInformationVector** inputVector, vtkSmartPointer<vtkPointSet>& input);

// The MPI controller of a distributed run (Distributed) with settings that run distributed
// (Supported); null otherwise, with `status` 0 after the error, or left as it is when the input is
// not distributed.
vtkMPIController* SupportedRun(vtkAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkSmartPointer<vtkPointSet>& input, int& status);

// A distributed eigensolve or linear solve (`solver`) in a build without PETSc/SLEPc: the
// error saying so.
int NoSolver(vtkAlgorithm* self, const char* what, vtkMPIController* controller,
  const char* solver = "eigensolver");

// g.InputPoints: the owned points, centred on the per-axis median of all points (g.Center,
// the same on every rank), as in serial (GetPoints). Returns false on every rank after one
// error (Proceed). Collective.
bool CentredPoints(vtkAlgorithm* self, const char* what, vtkMPIController* controller,
  vtkPointSet* input, internals::Geometry& g);

#if defined(LAPLACEBELTRAMI_HAVE_SLEPC)
// The whole cloud's operator from the pieces (vtkLaplaceBeltramiMPIEigensolve.cxx).

// The whole cloud's operator for a distributed solve: the piece with its ghosts (Prepare), the
// operator on it, and in `problem` the rows of the distinct points this rank
// represents (Piece::DistinctFirst: as in serial, the operator is built on the distinct points,
// a group of coincident points being one row of their lowest global id), in the global distinct
// numbering, with their A in problem.Mass; piece.DistinctOf and OwnedArea say where each owned
// point's values come from and what its share of the area is. With `medianSpacing` also the
// global median spacing; with `pieceStiffness` the piece's operator, and `pieceRows` the global
// row of each of the piece's distinct points. Returns 0 on every rank after one error (Proceed).
// Collective.
int OperatorOnPiece(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkMPIController* controller, vtkPointSet* input, vtkPointSet* output, Piece& piece,
  std::set<std::string>& injected, internals::Geometry& g,
  lbo::slepc::Problem& problem, double* medianSpacing,
  lbo::SparseMatrix* pieceStiffness = nullptr, std::vector<vtkIdType>* pieceRows = nullptr);

// After OperatorOnPiece, on a rank with points: `output` gets the owned points with the input
// passed through, the arrays the piece computed (Normals, AreaElement, BoundaryPoints) and the
// recorded settings, as the serial filter's output holds them.
void OwnedOutput(vtkLaplaceBeltramiOperatorAlgorithm* self, const Piece& piece,
  const internals::Geometry& g, const std::set<std::string>& injected, vtkPointSet* output);

// The core's Collective (lboCollective.h) on this rank's rows (the piece's distinct points that
// are its global rows), for the algorithms the core writes once (the eigensolve, the implicit
// heat flow, the heat method): every decision through Proceed, so a failure on any rank ends the
// request on all, printed once by rank 0. RowsToPiece needs the piece's rows given.
class PieceCollective : public lbo::Collective
{
public:
  PieceCollective(vtkAlgorithm* self, const char* what, vtkMPIController* controller,
    const Piece& piece, const std::vector<vtkIdType>* pieceRows = nullptr)
    : Self(self)
    , What(what)
    , Controller(controller)
    , Part(piece)
    , PieceRows(pieceRows)
  {
  }
  bool Distributed() const override { return true; }
  lbo::Status Agree(const char* stage, const lbo::Status& local) const override
  {
    return Proceed(this->Self, this->What, stage, local.Ok, local.Message)
      ? lbo::Status::Success()
      : lbo::Status::Failure(local.Message);
  }
  Eigen::MatrixXd Sum(const Eigen::MatrixXd& local) const override { return SumOverRanks(local); }
  double Min(double local) const override
  {
    double least = local;
    this->Controller->AllReduce(&local, &least, 1, vtkCommunicator::MIN_OP);
    return least;
  }
  lbo::Points Gather(const lbo::Points& local) const override
  {
    const std::vector<double> all = GatherAll(
      this->Controller, std::vector<double>(local.data(), local.data() + local.size()));
    return Eigen::Map<const lbo::Points>(all.data(), 3, static_cast<Eigen::Index>(all.size() / 3));
  }
  Eigen::MatrixXd RowsToPiece(const Eigen::MatrixXd& rows) const override
  {
    return FetchRows(this->Part, this->Part.DistinctFirst, *this->PieceRows, rows);
  }

private:
  vtkAlgorithm* Self;
  const char* What;
  vtkMPIController* Controller;
  const Piece& Part;
  const std::vector<vtkIdType>* PieceRows; // per distinct point of the piece: its global row
};
#endif
}
}

#endif
