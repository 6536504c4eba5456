// SPDX-License-Identifier: BSD-3-Clause
// The operator and the eigensolve on the pieces: the whole cloud's operator assembled from the
// pieces' owned rows in the global numbering of the distinct points (OperatorOnPiece, with the
// owned points' output, OwnedOutput), its distributed eigensolve (the core's, on PETSc's
// factorization: SolveOnPiece), and the runs built on it: the Eigenvectors filter
// (RunEigenvectors) and the eigenbasis of the filters that use one, taken from the input when
// every piece holds it (Eigenbasis).
#include "vtkLaplaceBeltramiMPI.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiPiece.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"
#include "vtkLaplaceBeltramiStages.h"

#include "lboShiftInvert.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cstdio>

namespace vtkLaplaceBeltramiMPI
{
using namespace detail;

#if defined(LAPLACEBELTRAMI_HAVE_SLEPC)
namespace detail
{
int OperatorOnPiece(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkMPIController* controller, vtkPointSet* input, vtkPointSet* output, Piece& piece,
  std::set<std::string>& injected, internals::Geometry& g,
  lbo::slepc::Problem& problem, double* medianSpacing,
  lbo::SparseMatrix* pieceStiffness, std::vector<vtkIdType>* pieceRows)
{
  bool done = false;
  double median = 0.0;
  if (!Prepare(self, what, Reach::Operator, controller, input, piece, injected, done, output,
        median, medianSpacing != nullptr))
  {
    return 0;
  }
  if (medianSpacing)
  {
    *medianSpacing = median;
  }
  // The operator on the piece, its owned rows in global numbering.
  lbo::SparseMatrix stiffness;
  problem.Communicator =
    static_cast<vtkMPICommunicator*>(controller->GetCommunicator())->GetMPIComm()->GetHandle();
  problem.Offsets.assign(1, 0);
  std::string why;
  auto build = [&]() -> int
  {
    const Scope scope(median, piece.Center);
    const internals::PreparedCloud prepared(piece.Extended, piece.K, piece.Cloud);
    int st = 1;
    if (!internals::StartRequest(
          self, piece.Extended, self->GetNumberOfNeighborsInUse(), what, g, st))
    {
      return 0;
    }
    why = internals::BuildOperatorWithinMemory(self, piece.Extended, g, stiffness);
    return why.empty() ? 1 : 0;
  };
  const int ok = piece.Owned == 0 || Local(self, what, build);
  // The operator on the piece within the memory limit (StartRequest's own error held, else why).
  if (!Proceed(self, what, "memory", ok, why))
  {
    return 0;
  }
  // The distinct points in global numbering: each rank numbers the representatives it owns,
  // and the piece's points learn their rows from their owners (a point that represents no
  // group, -1).
  const lbo::PointMap* map = piece.Owned > 0 ? &g.Map() : nullptr;
  std::vector<vtkIdType> representative; // per local row: the owned point
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    const vtkIdType e = piece.OwnedAt[i];
    if (map->Source[map->Target[e]] == e)
    {
      representative.push_back(i);
    }
  }
  const vtkIdType local = static_cast<vtkIdType>(representative.size());
  std::vector<vtkIdType> counts(piece.Size, 0);
  controller->AllGather(&local, counts.data(), 1);
  piece.DistinctFirst.assign(1, 0);
  for (int r = 0; r < piece.Size; ++r)
  {
    piece.DistinctFirst.push_back(piece.DistinctFirst.back() + counts[r]);
  }
  const vtkIdType first = piece.DistinctFirst[piece.Rank];
  Eigen::MatrixXd ownRow = Eigen::MatrixXd::Constant(piece.Owned, 1, -1.0);
  for (vtkIdType k = 0; k < local; ++k)
  {
    ownRow(representative[k], 0) = static_cast<double>(first + k);
  }
  const Eigen::MatrixXd pieceRow = GhostValues(piece, ownRow);
  // The row of the piece's distinct point d: its representative's.
  auto rowOf = [&](lbo::Index d) { return static_cast<vtkIdType>(pieceRow(map->Source[d], 0)); };
  problem.FirstRow = first;
  problem.GlobalRows = piece.DistinctFirst.back();
  piece.DistinctOf.resize(piece.Owned);
  piece.Share.resize(piece.Owned);
  piece.OwnedArea.resize(piece.Owned);
  vtkIdType unmatched = -1;
  for (vtkIdType i = 0; i < piece.Owned && unmatched < 0; ++i)
  {
    const vtkIdType e = piece.OwnedAt[i];
    const lbo::Index d = map->Target[e];
    piece.DistinctOf[i] = rowOf(d);
    piece.Share[i] = map->Share[e];
    piece.OwnedArea[i] = g.Area[d] * map->Share[e];
    unmatched = piece.DistinctOf[i] < 0 ? piece.Gid[i] : -1;
  }
  for (vtkIdType k = 0; k < local && unmatched < 0; ++k)
  {
    const vtkIdType i = representative[k];
    const lbo::Index d = map->Target[piece.OwnedAt[i]];
    for (lbo::SparseMatrix::InnerIterator it(stiffness, d); it; ++it)
    {
      const vtkIdType column = rowOf(it.index());
      unmatched = column < 0 ? piece.Gid[i] : -1;
      if (unmatched >= 0)
      {
        break;
      }
      problem.Columns.push_back(column);
      problem.Values.push_back(it.value());
    }
    problem.Offsets.push_back(static_cast<std::int64_t>(problem.Columns.size()));
    problem.Mass.push_back(g.Area[d]);
    problem.Order.push_back(piece.Gid[i]);
  }
  // The merge of a point's neighbours differs between its piece and theirs: it cannot, with
  // the derived ghost widths; said rather than solved wrongly.
  if (!Proceed(self, what, "rows", unmatched < 0,
        "the pieces disagree on which points coincide near point " + std::to_string(unmatched) +
          "; run on one process, or report this cloud"))
  {
    return 0;
  }
  if (pieceRows)
  {
    pieceRows->resize(piece.Owned > 0 ? g.Size() : 0);
    for (std::size_t d = 0; d < pieceRows->size(); ++d)
    {
      (*pieceRows)[d] = rowOf(static_cast<lbo::Index>(d));
    }
  }
  if (pieceStiffness)
  {
    *pieceStiffness = std::move(stiffness);
  }
  return 1;
}

void OwnedOutput(vtkLaplaceBeltramiOperatorAlgorithm* self, const Piece& piece,
  const internals::Geometry& g, const std::set<std::string>& injected, vtkPointSet* output)
{
  vtkNew<vtkPolyData> result;
  internals::PassInput(piece.Extended, result);
  internals::AddComputedArrays(g, result->GetPointData());
  internals::RecordSettings(self, g, piece.Extended, result);
  Restrict(piece, result, injected, output);
}
}

namespace
{
// The distributed eigensolve of the filter's operator (OperatorOnPiece): the core's
// lbo::ShiftInvertEigenpairs on this rank's rows (PieceCollective's sums, the factorization of
// lbo::slepc::ProblemSolver) for the `pairs` smallest pairs (at most the points of all ranks;
// a warning naming `countName` when fewer). On a rank with points, `output` as OwnedOutput
// gives it, and `area` the owned points' A; with `medianSpacing` also the global median
// spacing. Returns 0 after one error on every rank.
int SolveOnPiece(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkMPIController* controller, vtkPointSet* input, int pairs, const char* countName,
  vtkPointSet* output, Piece& piece, lbo::EigenResult& spectrum,
  std::vector<double>& area, double* medianSpacing = nullptr)
{
  // The distributed solve has no Dirichlet reduction: refused on every rank alike rather than
  // solved as Neumann.
  auto* spectral = vtkLaplaceBeltramiSpectralAlgorithm::SafeDownCast(self);
  const bool dirichlet = spectral &&
    spectral->GetBoundaryCondition() == vtkLaplaceBeltramiSpectralAlgorithm::Dirichlet;
  if (!Proceed(self, what, "settings", !dirichlet,
        "the distributed eigensolve supports only BoundaryCondition Neumann, not Dirichlet; set "
        "BoundaryCondition to Neumann, or run the filter on the whole cloud in one process "
        "(e.g. after a merge of the pieces)"))
  {
    return 0;
  }
  // The number of pairs asked for enters the collective eigensolve: the same on every rank.
  Communicator* ranks = Communicator::Current();
  if (ranks &&
    !ranks->Same(
      what, "settings", "settings", std::string(countName) + " " + std::to_string(pairs), true))
  {
    return 0;
  }
  std::set<std::string> injected;
  internals::Geometry g;
  lbo::slepc::Problem problem;
  if (!OperatorOnPiece(
        self, what, controller, input, output, piece, injected, g, problem, medianSpacing))
  {
    return 0;
  }
  const vtkIdType distinct = piece.DistinctFirst.back();
  lbo::EigenOptions options;
  options.NumberOfEigenpairs = std::min<vtkIdType>(pairs, distinct);
  if (options.NumberOfEigenpairs < pairs && piece.Rank == 0)
  {
    vtkWarningWithObjectMacro(self, "Asked for "
        << pairs << " " << countName << " of " << distinct
        << (distinct < piece.GlobalSize ? " distinct" : "") << " points; computing "
        << options.NumberOfEigenpairs << ".");
  }
  // The block solver needs the wanted pairs and two blocks in the space (lboBlockEigensolver.h):
  // smaller blocks for a cloud of few points, else an error (the constant modes are not deflated
  // here, so no room is gained from them).
  options.BlockSize = std::min<lbo::Index>(
    options.BlockSize, std::max<lbo::Index>(0, (distinct - options.NumberOfEigenpairs) / 2));
  if (!Proceed(self, what, "settings", options.BlockSize >= 1,
        "the distributed eigensolve needs at least 2 more distinct points than " +
          std::string(countName) + " (" + std::to_string(distinct) + " points); ask for fewer " +
          countName + ", or run the filter on one process"))
  {
    return 0;
  }
  if (piece.Owned > 0)
  {
    OwnedOutput(self, piece, g, injected, output);
  }
  // The piece's cloud and ghosts are not needed any more: freed before the factorization.
  g = internals::Geometry();
  piece.Cloud = internals::Geometry();
  piece.Extended = nullptr;
  self->SetProgressText("distributed eigensolve");
  self->UpdateProgress(0.6);
  options.Progress = [self](double converged) { self->UpdateProgress(0.6 + 0.3 * converged); };
  // Every rank enters the factorization and eigensolve (collective in PETSc) or none does.
  if (!Proceed(self, what, "factorization", true))
  {
    return 0;
  }
  const PieceCollective across(self, what, controller, piece);
  lbo::slepc::ProblemSolver solver(problem);
  lbo::PencilRows rows(across,
    Eigen::Map<const Eigen::VectorXd>(
      problem.Mass.data(), static_cast<Eigen::Index>(problem.Mass.size())),
    problem.GlobalRows, problem.FirstRow);
  rows.Keys = &problem.Order;
  rows.Advice = std::string("; ask for fewer ") + countName;
  lbo::ScaledShiftedSolver inverse(solver, rows);
  spectrum = lbo::ShiftInvertEigenpairs(across, inverse, rows, lbo::DisjointBasis{}, options);
  if (!spectrum.Outcome.Ok)
  {
    return 0; // printed once, by rank 0
  }
  if (lbo::slepc::Flag("-lbo_eigensolver_view") && piece.Rank == 0)
  {
    const lbo::EigenStatistics& s = spectrum.Statistics;
    std::printf("block Krylov-Schur (%d right-hand sides per solve), shift-invert, %s: "
                "factorization %.2f s, iteration %.2f s (solves %.2f s), %ld solves, %ld "
                "restarts\n",
      static_cast<int>(options.BlockSize), solver.Info().c_str(), s.FactorizationSeconds,
      s.IterationSeconds, s.SolveSeconds, static_cast<long>(s.Operations),
      static_cast<long>(s.Restarts));
    std::fflush(stdout);
  }
  if (distinct < piece.GlobalSize)
  {
    // Every owned point takes its distinct point's rows (from the rank representing it).
    spectrum.Vectors = FetchRows(piece, piece.DistinctFirst, piece.DistinctOf, spectrum.Vectors);
  }
  area = std::move(piece.OwnedArea);
  return 1;
}
}
#endif

bool RunEigenvectors(vtkLaplaceBeltramiSpectralAlgorithm* self, int pairs,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status)
{
  vtkSmartPointer<vtkPointSet> input;
  vtkMPIController* controller = Distributed(self, inputVector, input);
  if (!controller)
  {
    return false;
  }
  const char* what = "Cannot compute eigenvectors";
#if !defined(LAPLACEBELTRAMI_HAVE_SLEPC)
  status = NoSolver(self, what, controller);
  return true;
#else
  status = internals::Guard(self, what, outputVector,
    [&]() -> int
    {
      vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
      vtkTable* table = vtkTable::GetData(outputVector, 1);
      Piece piece;
      lbo::EigenResult spectrum;
      std::vector<double> area;
      if (!SolveOnPiece(self, what, controller, input, pairs,
            "eigenpairs", output, piece, spectrum, area))
      {
        return 0;
      }
      self->UpdateProgress(0.9);
      // A rank without points fills the spectrum table only.
      internals::AddSpectrum(spectrum.Values.data(),
        static_cast<lbo::Index>(spectrum.Values.size()), spectrum.Vectors, piece.Owned,
        piece.Owned > 0 ? output : nullptr, table,
        self->GetEigenvectorPrecision() == vtkLaplaceBeltramiSpectralAlgorithm::Float);
      self->UpdateProgress(1.0);
      return 1;
    });
  return true;
#endif
}

int Eigenbasis(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, int count, const char* countName,
  internals::Geometry& g, Eigen::MatrixXd& basis, std::vector<double>& area,
  Eigen::VectorXd* values, double* medianSpacing)
{
  vtkSmartPointer<vtkPointSet> input;
  int status = -1;
  vtkMPIController* controller = SupportedRun(self, what, inputVector, input, status);
  if (!controller)
  {
    return status;
  }
  const vtkIdType owned = input ? input->GetNumberOfPoints() : 0;
  vtkIdType total = 0;
  controller->AllReduce(&owned, &total, 1, vtkCommunicator::SUM_OP);
  // The owned points, centred on the per-axis median of all points as in serial (GetPoints).
  if (!CentredPoints(self, what, controller, input, g))
  {
    return 0;
  }
  // The input's eigenbasis when every piece holds it, made with the filter's settings.
  const int m = static_cast<int>(std::min<vtkIdType>(count, total));
  int given = 1;
  if (owned > 0)
  {
    const bool has = input->GetPointData()->GetArray("Eigenvector_000") != nullptr;
    const std::string mismatch = has ? internals::RecordedMismatch(self, input, true) : "";
    given = mismatch.empty() && internals::GetEigenbasis(input, m, basis, area, values) ? 1 : 0;
    if (!mismatch.empty())
    {
      vtkWarningWithObjectMacro(
        self, "Computing the eigenvectors instead of using the input's: " << mismatch << ".");
    }
  }
  int all = 0;
  controller->AllReduce(&given, &all, 1, vtkCommunicator::MIN_OP);
  if (all)
  {
    if (medianSpacing)
    {
      // The spacings need the neighbours: the piece with ghosts of the normals' width.
      Piece piece;
      Begin(piece, controller, input);
      piece.K = Settings(self).NumberOfNeighbors;
      if (!GrowPiece(self, what, piece, [](double rk) { return 3.0 * rk; }, false))
      {
        return 0;
      }
      *medianSpacing = WholeMedianSpacing(piece);
    }
    if (values)
    {
      // The input's eigenvalues, from the first rank holding points (every piece holds the
      // same), onto every rank.
      const int rank = controller->GetLocalProcessId();
      int mine = owned > 0 ? rank : controller->GetNumberOfProcesses(), root = 0;
      controller->AllReduce(&mine, &root, 1, vtkCommunicator::MIN_OP);
      vtkIdType size = values->size();
      controller->Broadcast(&size, 1, root);
      values->resize(size);
      controller->Broadcast(values->data(), size, root);
    }
    if (owned > 0)
    {
      internals::PassInput(input, output);
      internals::RecordSettings(self, g, input, output);
    }
    else
    {
      basis.resize(0, m);
      area.clear();
    }
    return 1;
  }
#if !defined(LAPLACEBELTRAMI_HAVE_SLEPC)
  (void)countName;
  return NoSolver(self, what, controller);
#else
  Piece piece;
  lbo::EigenResult spectrum;
  area.clear();
  if (!SolveOnPiece(self, what, controller, input, count, countName, output, piece, spectrum, area,
        medianSpacing))
  {
    return 0;
  }
  basis = std::move(spectrum.Vectors);
  if (values)
  {
    *values = std::move(spectrum.Values);
  }
  return 1;
#endif
}
}
