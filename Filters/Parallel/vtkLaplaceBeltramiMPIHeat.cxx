// SPDX-License-Identifier: BSD-3-Clause
// The distributed linear solves on the pieces' operator (OperatorOnPiece): SpectralFilter's
// Implicit method, backward-Euler steps of the heat flow with one factorization of the whole
// cloud's A + (t / m) S (ImplicitHeatFlow), and GeodesicDistance's heat method, the heat solve,
// the normalised gradient and its divergence on the owned rows with their neighbours' values
// sent by global row, and the Poisson solve (HeatGeodesics).
#include "vtkLaplaceBeltramiMPI.h"

#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
#include "vtkLaplaceBeltramiPiece.h"
#include "vtkLaplaceBeltramiStages.h"

#include "lboGeodesic.h"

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
    self->SetProgressText("distributed factorization");
    self->UpdateProgress(0.6);
    lbo::slepc::LinearSolver solver;
    why = solver.Factor(problem, 1.0, time / static_cast<double>(steps));
    if (!Proceed(self, what, "factorization", why.empty(), why))
    {
      return 0;
    }
    const Eigen::Map<const Eigen::VectorXd> a(
      problem.Mass.data(), static_cast<Eigen::Index>(problem.Mass.size()));
    self->SetProgressText("distributed solves");
    for (int s = 0; why.empty() && s < steps; ++s)
    {
      const Eigen::MatrixXd rhs = a.asDiagonal() * r;
      why = solver.Solve(rhs, r);
      self->UpdateProgress(0.6 + 0.3 * (s + 1) / steps);
    }
    if (!Proceed(self, what, "solve", why.empty(), why))
    {
      return 0;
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
  // 1. Heat: (A + t S) u = delta on the whole cloud, delta 1 at the sources' distinct points.
  self->SetProgressText("distributed heat solve");
  self->UpdateProgress(0.6);
  // (One factorization alive at a time: with SuperLU_dist, which PETSC_OPTIONS may choose, two
  // factorizations of PETSc 3.18 on one communicator, destroyed one after the other, corrupted
  // the heap on the open surface.)
  std::string failure;
  Eigen::MatrixXd u;
  {
    lbo::slepc::LinearSolver heat;
    failure = heat.Factor(problem, 1.0, time);
    if (!Proceed(self, what, "factorization", failure.empty(), failure))
    {
      return 0;
    }
    std::vector<vtkIdType> at;
    for (const vtkIdType i : chosen)
    {
      at.push_back(piece.DistinctOf[i]);
    }
    const Eigen::MatrixXd hits = AddToRows(
      piece, first, at, Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(at.size()), 1));
    const Eigen::MatrixXd delta = (hits.array() != 0.0).cast<double>().matrix();
    failure = heat.Solve(delta, u);
  }
  if (!Proceed(self, what, "solve", failure.empty(), failure))
  {
    return 0;
  }
  // 2. The normalised gradient on this rank's rows: their columns of the piece's operator and u
  // at their neighbours (from the ranks holding those rows).
  lbo::HeatFlux flux;
  const Eigen::MatrixXd uPiece = FetchRows(piece, first, pieceRows, u);
  if (piece.Owned > 0)
  {
    internals::EnsureNormals(self, piece.Extended, onPiece);
    flux.Prepare(onPiece.Merged->GetPoints(), onPiece.Normals, stiffness, rows);
  }
  const Eigen::Matrix3Xd x =
    piece.Owned > 0 ? flux.Field(uPiece.col(0)) : Eigen::Matrix3Xd();
  // 3. -A div X on this rank's rows, with X at their neighbours (from the ranks holding them).
  Eigen::MatrixXd xRows(static_cast<Eigen::Index>(rows.size()), 3);
  for (std::size_t k = 0; k < rows.size(); ++k)
  {
    xRows.row(static_cast<Eigen::Index>(k)) = x.col(rows[k]).transpose();
  }
  const Eigen::MatrixXd xPiece = FetchRows(piece, first, pieceRows, xRows);
  Eigen::MatrixXd b(static_cast<Eigen::Index>(rows.size()), 1);
  double localScale = 0.0;
  if (piece.Owned > 0)
  {
    const Eigen::VectorXd divergence = flux.Divergence(xPiece.transpose());
    for (std::size_t k = 0; k < rows.size(); ++k)
    {
      b(static_cast<Eigen::Index>(k), 0) = divergence[rows[k]];
      localScale += stiffness.coeff(rows[k], rows[k]) / onPiece.Area[rows[k]];
    }
  }
  // 4. Poisson: (S + eps A) phi = -A div X, eps = 1e-10 times the mean S_pp / A_p of all
  // distinct points (the ranks' sums added in rank order).
  self->SetProgressText("distributed Poisson solve");
  self->UpdateProgress(0.8);
  Eigen::MatrixXd sum = SumOverRanks(Eigen::MatrixXd::Constant(1, 1, localScale));
  const double scale = sum(0, 0) / static_cast<double>(first.back());
  lbo::slepc::LinearSolver poisson;
  failure = poisson.Factor(problem, 1e-10 * scale, 1.0);
  if (!Proceed(self, what, "factorization", failure.empty(), failure))
  {
    return 0;
  }
  Eigen::MatrixXd phi;
  failure = poisson.Solve(b, phi);
  if (failure.empty() && !phi.allFinite())
  {
    failure = "the Poisson solve gave non-finite values";
  }
  if (!Proceed(self, what, "solve", failure.empty(), failure))
  {
    return 0;
  }
  double lowest = phi.size() > 0 ? phi.minCoeff() : VTK_DOUBLE_MAX, least = 0.0;
  controller->AllReduce(&lowest, &least, 1, vtkCommunicator::MIN_OP);
  // 5. The shift of lbo::HeatGeodesics: every rank's sources (the pieces share the centre), the
  // ring's sums over the owned rows, added in rank order.
  const vtkIdType mineCoordinates = 3 * static_cast<vtkIdType>(chosen.size());
  std::vector<vtkIdType> lengths(static_cast<std::size_t>(piece.Size), 0), offsets(lengths);
  controller->AllGather(&mineCoordinates, lengths.data(), 1);
  vtkIdType totalCoordinates = 0;
  for (int r = 0; r < piece.Size; ++r)
  {
    offsets[r] = totalCoordinates;
    totalCoordinates += lengths[r];
  }
  std::vector<double> sent, gathered(static_cast<std::size_t>(totalCoordinates));
  for (const vtkIdType i : chosen)
  {
    const Eigen::Vector3d at = onPiece.Merged->GetPoints().col(map->Target[piece.OwnedAt[i]]);
    sent.insert(sent.end(), at.data(), at.data() + 3);
  }
  controller->AllGatherV(
    sent.data(), gathered.data(), mineCoordinates, lengths.data(), offsets.data());
  const lbo::Points sourcesAt =
    Eigen::Map<const lbo::Points>(gathered.data(), 3, totalCoordinates / 3);
  lbo::SourceRing ring;
  if (piece.Owned > 0)
  {
    Eigen::VectorXd phiPiece =
      Eigen::VectorXd::Constant(onPiece.Merged->GetPoints().cols(), VTK_DOUBLE_MAX);
    for (std::size_t k = 0; k < rows.size(); ++k)
    {
      phiPiece[rows[k]] = phi(static_cast<Eigen::Index>(k), 0);
    }
    const double root = std::sqrt(time);
    ring = lbo::RingDeviation(onPiece.Merged->GetPoints(), phiPiece, sourcesAt,
      lbo::RingInner * root, lbo::RingOuter * root, least, root, rows);
  }
  const Eigen::MatrixXd sums = SumOverRanks(Eigen::RowVector2d(ring.Sum, ring.Count));
  ring.Sum = sums(0, 0);
  ring.Count = sums(0, 1);
  if (first.back() < piece.GlobalSize)
  {
    phi = FetchRows(piece, first, piece.DistinctOf, phi); // every owned point: its distinct one's
  }
  distance = (phi.col(0).array() - ring.Shift(least)).cwiseMax(0.0);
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
