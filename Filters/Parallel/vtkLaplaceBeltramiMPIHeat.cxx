// SPDX-License-Identifier: BSD-3-Clause
// The distributed linear solves on the pieces' operator (OperatorOnPiece): SpectralFilter's
// Implicit method (ImplicitHeatFlow) and GeodesicDistance's heat method (HeatGeodesics). Both
// algorithms are the core's own (lbo::ImplicitHeatFlow, lbo::HeatDistance), run on this rank's
// rows through the core's two interfaces (lboCollective.h): PieceCollective
// (vtkLaplaceBeltramiPiece.h: sums in rank order, the row exchange, one agreed status before
// each collective) and lbo::slepc's ProblemSolver (the factorization of the whole cloud's
// a A + b S).
#include "vtkLaplaceBeltramiMPI.h"

#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
#include "vtkLaplaceBeltramiPiece.h"
#include "vtkLaplaceBeltramiStages.h"

#include "lboGeodesic.h"
#include "lboSpectral.h"

#include <algorithm>
#include <cmath>

namespace vtkLaplaceBeltramiMPI
{
using namespace detail;

int ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, int steps, double timeFactor,
  double& time, internals::Geometry& g, const PointFunctions& functions, Eigen::MatrixXd& f,
  Eigen::MatrixXd& r)
{
  vtkSmartPointer<vtkPointSet> input;
  int status = -1;
  vtkMPIController* controller = SupportedRun(self, what, inputVector, input, status);
  if (!controller)
  {
    return status;
  }
  if (!CentredPoints(self, what, controller, input, g))
  {
    return 0;
  }
  // The functions on the owned points (every rank: the filter's own checks), as many columns
  // on every rank (a rank without points has none of the array).
  std::string why = functions(f);
  if (!Proceed(self, what, "arrays", why.empty(), why))
  {
    return 0;
  }
  vtkIdType columns = f.cols(), widest = 0;
  controller->AllReduce(&columns, &widest, 1, vtkCommunicator::MAX_OP);
  if (f.rows() == 0)
  {
    f.resize(0, widest);
  }
  if (!Proceed(self, what, "settings", steps >= 1,
        "the heat flow needs at least one step"))
  {
    return 0;
  }
#if !defined(LAPLACEBELTRAMI_HAVE_SLEPC)
  (void)output;
  (void)timeFactor;
  (void)time;
  (void)r;
  return NoSolver(self, what, controller, "linear solver");
#else
  Piece piece;
  std::set<std::string> injected;
  internals::Geometry onPiece; // the piece's own, with its ghosts (g keeps the owned points)
  lbo::slepc::Problem problem;
  double h = 0.0;
  if (!OperatorOnPiece(self, what, controller, input, output, piece, injected, onPiece, problem,
        time > 0.0 ? nullptr : &h))
  {
    return 0;
  }
  if (!(time > 0.0))
  {
    time = timeFactor * h * h;
  }
  // lbo::ImplicitHeatFlow on the whole cloud's operator: (A + (t / m) S) f_{j+1} = A f_j,
  // factorized once, on the distinct points (as in serial: each the share-weighted mean of its
  // input points, then back to all of them).
  const bool merged = piece.DistinctFirst.back() < piece.GlobalSize;
  if (merged)
  {
    Eigen::MatrixXd weighted = f;
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      weighted.row(i) *= piece.Share[i];
    }
    r = AddToRows(piece, piece.DistinctFirst, piece.DistinctOf, weighted);
  }
  else
  {
    r = f;
  }
  if (time > 0.0)
  {
    self->SetProgressText("distributed heat flow");
    self->UpdateProgress(0.6);
    const PieceCollective ranks(self, what, controller, piece);
    lbo::slepc::ProblemSolver solver(problem);
    const Eigen::Map<const Eigen::VectorXd> a(
      problem.Mass.data(), static_cast<Eigen::Index>(problem.Mass.size()));
    if (!lbo::ImplicitHeatFlow(ranks, solver, a, time, steps, r,
          [self](double done) { self->UpdateProgress(0.6 + 0.3 * done); })
           .Ok)
    {
      return 0; // printed once, by rank 0
    }
  }
  if (merged)
  {
    r = FetchRows(piece, piece.DistinctFirst, piece.DistinctOf, r);
  }
  if (piece.Owned > 0)
  {
    OwnedOutput(self, piece, onPiece, injected, output);
  }
  return 1;
#endif
}

int HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, double timeFactor,
  const SourcePoints& sources, Eigen::VectorXd& distance, double& time)
{
  vtkSmartPointer<vtkPointSet> input;
  int status = -1;
  vtkMPIController* controller = SupportedRun(self, what, inputVector, input, status);
  if (!controller)
  {
    return status;
  }
  std::vector<vtkIdType> chosen;
  const std::string why = sources(chosen);
  if (!Proceed(self, what, "arrays", why.empty(), why))
  {
    return 0;
  }
  vtkIdType mine = static_cast<vtkIdType>(chosen.size()), all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::SUM_OP);
  if (!Proceed(self, what, "arrays", all != 0,
        "the source array is zero at every point of every process; set it nonzero at the source "
        "points"))
  {
    return 0;
  }
#if !defined(LAPLACEBELTRAMI_HAVE_SLEPC)
  (void)output;
  (void)timeFactor;
  (void)distance;
  (void)time;
  return NoSolver(self, what, controller, "linear solver");
#else
  Piece piece;
  std::set<std::string> injected;
  internals::Geometry onPiece;
  lbo::slepc::Problem problem;
  lbo::SparseMatrix stiffness;
  std::vector<vtkIdType> pieceRows; // per distinct point of the piece: its global row
  double h = 0.0;
  if (!OperatorOnPiece(self, what, controller, input, output, piece, injected, onPiece, problem,
        &h, &stiffness, &pieceRows))
  {
    return 0;
  }
  time = timeFactor * h * h;
  const std::vector<vtkIdType>& first = piece.DistinctFirst;
  // The piece's distinct points that are this rank's rows, in row order.
  const lbo::PointMap* map = piece.Owned > 0 ? &onPiece.Map() : nullptr;
  std::vector<lbo::Index> rows;
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    const lbo::Index d = map->Target[piece.OwnedAt[i]];
    if (map->Source[d] == piece.OwnedAt[i])
    {
      rows.push_back(d);
    }
  }
  // The heat method of lbo::HeatDistance on this rank's rows: the sources' indicator at their
  // distinct points' rows, the gradient weights of the rows on the piece.
  std::vector<vtkIdType> at;
  for (const vtkIdType i : chosen)
  {
    at.push_back(piece.DistinctOf[i]);
  }
  const Eigen::MatrixXd hits = AddToRows(
    piece, first, at, Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(at.size()), 1));
  const Eigen::VectorXd delta = (hits.col(0).array() != 0.0).cast<double>().matrix();
  lbo::Points sourcesAt(3, static_cast<Eigen::Index>(chosen.size()));
  for (std::size_t k = 0; k < chosen.size(); ++k)
  {
    sourcesAt.col(static_cast<Eigen::Index>(k)) =
      onPiece.Merged->GetPoints().col(map->Target[piece.OwnedAt[chosen[k]]]);
  }
  lbo::HeatFlux flux;
  std::vector<double> area;
  if (piece.Owned > 0)
  {
    internals::EnsureNormals(self, piece.Extended, onPiece);
    flux.Prepare(onPiece.Merged->GetPoints(), onPiece.Normals, stiffness, rows);
    area = onPiece.Area;
  }
  self->SetProgressText("distributed heat method");
  self->UpdateProgress(0.6);
  const PieceCollective ranks(self, what, controller, piece, &pieceRows);
  lbo::slepc::ProblemSolver heat(problem), poisson(problem);
  Eigen::VectorXd phi;
  if (!lbo::HeatDistance(
        ranks, flux, area, &rows, time, delta, sourcesAt, heat, poisson, phi).Ok)
  {
    return 0; // printed once, by rank 0
  }
  distance = first.back() < piece.GlobalSize
    ? Eigen::VectorXd(FetchRows(piece, first, piece.DistinctOf, phi).col(0)) // its distinct one's
    : phi;
  for (const vtkIdType i : chosen)
  {
    distance[i] = 0.0; // as lbo::HeatGeodesics: the sources at zero
  }
  if (piece.Owned > 0)
  {
    OwnedOutput(self, piece, onPiece, injected, output);
  }
  return 1;
#endif
}
}
