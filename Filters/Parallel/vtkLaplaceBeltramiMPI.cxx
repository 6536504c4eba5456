// SPDX-License-Identifier: BSD-3-Clause
// The distributed runs' entry points and their common start: whether a run is distributed and
// supported (Distributed, SupportedRun, Refuse), the preparation of the piece with its ghosts,
// cloud and agreed normals with the whole cloud's merge warnings (Prepare), the filter's serial
// run on it restricted to the owned points (Run) and the Operator's export in global rows
// (ExportRows), the owned points centred as in serial (CentredPoints), and the reductions the
// filters use (Agree, SumOverRanks). The eigensolve and the heat solves on the pieces are in
// vtkLaplaceBeltramiMPIEigensolve.cxx and vtkLaplaceBeltramiMPIHeat.cxx.
#include "vtkLaplaceBeltramiMPI.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiCommunicator.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
#include "vtkLaplaceBeltramiPiece.h"
#include "vtkLaplaceBeltramiRequest.h"

#include "vtkAlgorithm.h"
#include "vtkVariant.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <climits>
#include <sstream>
#include <string>
#include <vector>

namespace vtkLaplaceBeltramiMPI
{
using namespace detail;

namespace detail
{
namespace
{
// What this build cannot do distributed, or empty.
std::string Unsupported(vtkAlgorithm* self)
{
  auto* o = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self);
  if (o && o->GetOperatorTypeInUse() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel)
  {
    return "the heat-kernel operator is not available on a distributed cloud (its default width "
           "is a median over the whole cloud and its adaptive widths spread over many neighbour "
           "rings); use OperatorType FiniteVolume, or run on one process";
  }
  return {};
}

// What the ranks must agree on of the filter's settings: every ranged setting (what its
// CheckSettings visits), what it says of them for its piece (DescribePiece) and what it records
// of them (RecordSettings), as text.
std::string SettingsText(vtkAlgorithm* self)
{
  auto* filter = vtkLaplaceBeltramiFilter::SafeDownCast(self);
  if (!filter)
  {
    return {};
  }
  const vtkLaplaceBeltramiPieceSettings p = vtkLaplaceBeltramiAccess::DescribePiece(filter);
  std::ostringstream text;
  text.precision(17);
  text << internals::DescribeSettings(self) << "; Radius " << p.Radius
       << ", RadiusFactor " << p.RadiusFactor << ", KeepInputNormals " << p.KeepInputNormals
       << ", Smoothing " << p.Smoothing << " " << p.SmoothingWidthFactor << ", ExportOperator "
       << p.ExportOperator;
  vtkNew<vtkFieldData> recorded;
  vtkLaplaceBeltramiAccess::RecordSettings(filter, recorded, true, 0.0);
  for (int a = 0; a < recorded->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = recorded->GetAbstractArray(a);
    text << ", " << (array->GetName() ? array->GetName() : "?");
    for (vtkIdType v = 0; v < array->GetNumberOfValues(); ++v)
    {
      text << " " << array->GetVariantValue(v).ToString();
    }
  }
  return text.str();
}

// What the ranks must agree on of their pieces' point arrays: each one's name, type and
// component count, in the order of their names (the order of the arrays may differ).
std::string ArraysText(vtkPointSet* input)
{
  std::vector<std::string> arrays;
  vtkPointData* pd = input ? input->GetPointData() : nullptr;
  for (int a = 0; pd && a < pd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = pd->GetAbstractArray(a);
    arrays.push_back(std::string(array->GetName() ? array->GetName() : "(unnamed)") + " " +
      array->GetDataTypeAsString() + " x" + std::to_string(array->GetNumberOfComponents()));
  }
  std::sort(arrays.begin(), arrays.end());
  std::string text;
  for (const std::string& a : arrays)
  {
    text += (text.empty() ? "" : ", ") + a;
  }
  return text;
}

// The checks every distributed run starts with, each stage decided by all ranks together: the
// filter's settings valid, available distributed and the same on every rank ("settings"); the
// point arrays of the pieces with points alike ("arrays"); this rank's coordinates usable
// ("piece"). False on every rank after one error (rank 0's). Collective.
bool Supported(vtkAlgorithm* self, const char* what, vtkPointSet* input)
{
  std::string why = internals::CheckSettings(self);
  if (why.empty())
  {
    why = Unsupported(self);
  }
  Communicator* ranks = Communicator::Current();
  if (!ranks)
  {
    return Proceed(self, what, "settings", why.empty(), why);
  }
  if (!ranks->Proceed(what, "settings", why.empty(), why) ||
    !ranks->Same(what, "settings", "settings", SettingsText(self), true))
  {
    return false;
  }
  const bool holds = input && input->GetNumberOfPoints() > 0;
  if (!ranks->Same(what, "arrays", "point arrays", ArraysText(input), holds))
  {
    return false;
  }
  lbo::Points points;
  Eigen::Vector3d center;
  why = holds ? internals::GetPoints(input, points, center) : std::string();
  return ranks->Proceed(what, "piece", why.empty(), why);
}

// ExportOperator on a distributed cloud, after Restrict: the piece's exported S (the rows of
// its distinct points, in its own numbering) made this rank's rows of the whole cloud's S, the
// rows of the groups whose representative it owns (the distributed solves' numbering), their
// columns in that global numbering, `StiffnessPointIds` the global ids of the rows' points and
// `StiffnessMass` their masses, with `StiffnessFirstRow` (this rank's first global row) and
// `StiffnessGlobalRows`. Returns 0 after one error on every rank. Collective.
int ExportRows(vtkAlgorithm* self, const char* what, const Piece& piece, vtkPointSet* output)
{
  if (!Settings(self).ExportOperator)
  {
    return 1;
  }
  vtkFieldData* fd = piece.Owned > 0 ? output->GetFieldData() : nullptr;
  auto ids = [&](const char* name)
  { return fd ? vtkIdTypeArray::SafeDownCast(fd->GetAbstractArray(name)) : nullptr; };
  vtkIdTypeArray* offsets = ids("StiffnessRowOffsets");
  vtkIdTypeArray* columns = ids("StiffnessColumns");
  vtkIdTypeArray* points = ids("StiffnessPointIds");
  auto* values = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray("StiffnessValues")) : nullptr;
  auto* mass = fd ? vtkDataArray::SafeDownCast(fd->GetAbstractArray("StiffnessMass")) : nullptr;
  int ok = piece.Owned == 0 || (offsets && columns && points && values && mass);
  if (!Proceed(self, what, "export", ok, "the piece's operator was not exported"))
  {
    return 0;
  }
  // The exported rows this rank holds (their point owned), numbered after the ranks before.
  std::vector<vtkIdType> ownedIndex(piece.ExtendedGid.size(), -1), kept;
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    ownedIndex[piece.OwnedAt[i]] = i;
  }
  const vtkIdType rows = points ? points->GetNumberOfTuples() : 0;
  for (vtkIdType r = 0; r < rows; ++r)
  {
    if (ownedIndex[points->GetValue(r)] >= 0)
    {
      kept.push_back(r);
    }
  }
  const vtkIdType local = static_cast<vtkIdType>(kept.size());
  std::vector<vtkIdType> counts(piece.Size, 0);
  piece.Controller->AllGather(&local, counts.data(), 1);
  vtkIdType first = 0, total = 0;
  for (int r = 0; r < piece.Size; ++r)
  {
    first += r < piece.Rank ? counts[r] : 0;
    total += counts[r];
  }
  Eigen::MatrixXd ownRow = Eigen::MatrixXd::Constant(piece.Owned, 1, -1.0);
  for (vtkIdType k = 0; k < local; ++k)
  {
    ownRow(ownedIndex[points->GetValue(kept[k])], 0) = static_cast<double>(first + k);
  }
  const Eigen::MatrixXd pieceRow = GhostValues(piece, ownRow);
  vtkNew<vtkIdTypeArray> newOffsets, newColumns, newPoints, firstRow, globalRows;
  vtkNew<vtkDoubleArray> newValues, newMass;
  newOffsets->SetName("StiffnessRowOffsets");
  newColumns->SetName("StiffnessColumns");
  newPoints->SetName("StiffnessPointIds");
  newValues->SetName("StiffnessValues");
  newMass->SetName("StiffnessMass");
  firstRow->SetName("StiffnessFirstRow");
  globalRows->SetName("StiffnessGlobalRows");
  newOffsets->InsertNextValue(0);
  for (vtkIdType k = 0; k < local && ok; ++k)
  {
    const vtkIdType r = kept[k];
    for (vtkIdType e = offsets->GetValue(r); e < offsets->GetValue(r + 1); ++e)
    {
      const double column = pieceRow(points->GetValue(columns->GetValue(e)), 0);
      ok = column >= 0.0 ? 1 : 0; // a neighbour the pieces merged differently: cannot be
      newColumns->InsertNextValue(static_cast<vtkIdType>(column));
      newValues->InsertNextValue(values->GetComponent(e, 0));
    }
    newOffsets->InsertNextValue(newColumns->GetNumberOfTuples());
    newPoints->InsertNextValue(piece.ExtendedGid[points->GetValue(r)]);
    newMass->InsertNextValue(mass->GetComponent(r, 0));
  }
  if (!Proceed(self, what, "export", ok,
        "the pieces disagree on which points coincide; run on one process, or report this "
        "cloud"))
  {
    return 0;
  }
  firstRow->InsertNextValue(first);
  globalRows->InsertNextValue(total);
  for (vtkAbstractArray* a : { static_cast<vtkAbstractArray*>(newOffsets),
         static_cast<vtkAbstractArray*>(newColumns), static_cast<vtkAbstractArray*>(newValues),
         static_cast<vtkAbstractArray*>(newPoints), static_cast<vtkAbstractArray*>(newMass),
         static_cast<vtkAbstractArray*>(firstRow), static_cast<vtkAbstractArray*>(globalRows) })
  {
    if (fd)
    {
      fd->AddArray(a);
    }
  }
  return 1;
}

// PrepareCloud's merge warnings, which the pieces leave out, for the whole cloud: the owned
// points that join the group of a point of lower global id, and those left out of the
// operator, counted over the ranks (rank 0 warns). Collective.
void WarnMerged(vtkAlgorithm* self, const Piece& piece)
{
  long long mine[2] = { 0, 0 }, counts[2] = { 0, 0 };
  long long lowest[2] = { LLONG_MAX, LLONG_MAX }, firsts[2] = { 0, 0 };
  if (piece.Owned > 0 && piece.Cloud.Merged)
  {
    const lbo::PointMap& map = piece.Cloud.Map();
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      const vtkIdType e = piece.OwnedAt[i];
      const int kind = map.Share[e] == 0.0 ? 1 : map.Source[map.Target[e]] != e ? 0 : -1;
      if (kind >= 0)
      {
        ++mine[kind];
        lowest[kind] = std::min<long long>(lowest[kind], piece.Gid[i]);
      }
    }
  }
  piece.Controller->AllReduce(mine, counts, 2, vtkCommunicator::SUM_OP);
  piece.Controller->AllReduce(lowest, firsts, 2, vtkCommunicator::MIN_OP);
  if (piece.Rank == 0 && counts[0] > 0)
  {
    internals::WarnCoincident(self, counts[0], piece.GlobalSize, firsts[0]);
  }
  if (piece.Rank == 0 && counts[1] > 0)
  {
    internals::WarnDetached(self, counts[1], piece.GlobalSize,
      "are isolated outliers or lie off the surface their neighbours sample", firsts[1]);
  }
}
}

int Prepare(vtkAlgorithm* self, const char* what, Reach reach, vtkMPIController* controller,
  vtkPointSet* input, Piece& piece, std::set<std::string>& injected, bool& done,
  vtkPointSet* output, double& median, bool wantMedian)
{
  done = false;
  median = 0.0;
  if (!Supported(self, what, input))
  {
    return 0;
  }
  Stage(self, "reach", 0.01);
  Begin(piece, controller, input);
  piece.K = Settings(self).NumberOfNeighbors;
  const vtkLaplaceBeltramiPieceSettings settings = Settings(self);
  // The operator's smoothing reaches further, by a width from the median spacing of the cloud.
  const bool smoothing = reach == Reach::Operator && settings.Smoothing;
  const bool needMedian = wantMedian || smoothing;
  lbo::Normals given;
  std::string why;
  int useInput = piece.Owned == 0 ||
    (settings.KeepInputNormals && internals::GetNormals(piece.Input, given, why));
  useInput = piece.AllMin(useInput);
  if (reach == Reach::Normals && useInput)
  {
    if (piece.Owned > 0)
    {
      internals::PassInput(input, output);
      internals::SetNormals(output->GetPointData(), internals::MakeNormalsArray(given));
    }
    done = true;
    return 1;
  }
  // One piece for the normals and for the filter's run: the points within the filter's ghost
  // width. With the smoothing the normals' and the median's piece (3 r_k), then the wider one.
  const bool onePiece = reach != Reach::Normals && !smoothing;
  const Width normalsWidth = [](double rk) { return 3.0 * rk; };
  const Width filterWidth = [&](double rk) { return GhostWidth(self, reach, rk, 0.0); };
  if (!GrowPiece(self, what, piece, onePiece ? filterWidth : normalsWidth, onePiece))
  {
    return 0;
  }
  WarnMerged(self, piece);
  WarnWideBand(self, piece);
  lbo::Normals normals;
  if (!useInput)
  {
    AgreedNormals(self, piece, onePiece, normals);
  }
  if (needMedian)
  {
    median = WholeMedianSpacing(piece);
  }
  lbo::Normals owned(3, useInput ? 0 : piece.Owned);
  for (vtkIdType i = 0; i < owned.cols(); ++i)
  {
    owned.col(i) = normals.col(piece.OwnedAt[i]);
  }
  if (reach == Reach::Normals)
  {
    if (piece.Owned > 0)
    {
      internals::PassInput(input, output);
      internals::SetNormals(output->GetPointData(), internals::MakeNormalsArray(owned));
    }
    done = true;
    return 1;
  }
  if (!useInput)
  {
    injected.insert(internals::NormalsName);
  }
  if (!onePiece)
  {
    // The smoothing's piece, the owners' normals sent with its points; the filter's run on it
    // builds its cloud.
    Stage(self, "ghost points", 0.04);
    vtkNew<vtkPointData> extra;
    if (!useInput)
    {
      extra->AddArray(internals::MakeNormalsArray(owned));
    }
    vtkSmartPointer<vtkPolyData> source = Source(piece, extra, true);
    if (!useInput)
    {
      source->GetPointData()->SetActiveNormals(internals::NormalsName);
    }
    Extend(piece, source,
      Exchange(piece, source, [&](double rk) { return GhostWidth(self, reach, rk, median); }));
    piece.Cloud = internals::Geometry();
    if (!useInput)
    {
      // The filter's run takes the piece's cloud, prepared here, with the owners' normals as
      // they are (read from the array, the run would normalise them again: round-off).
      int status = 1;
      auto cloud = [&]() -> int
      {
        const Scope scope(median, piece.Center);
        return internals::StartRequest(self, piece.Extended, piece.K, what, piece.Cloud, status);
      };
      const int ok = piece.Owned == 0 || Local(self, what, cloud);
      if (!Proceed(self, what, "piece", ok))
      {
        return 0;
      }
      if (piece.Owned > 0)
      {
        vtkDataArray* sent = piece.Extended->GetPointData()->GetArray(internals::NormalsName);
        lbo::Normals received(3, piece.Extended->GetNumberOfPoints());
        for (vtkIdType e = 0; e < received.cols(); ++e)
        {
          sent->GetTuple(e, received.col(e).data());
        }
        TakeNormals(piece, received);
      }
    }
  }
  else if (!useInput && piece.Owned > 0)
  {
    internals::SetNormals(piece.Extended->GetPointData(), internals::MakeNormalsArray(normals));
    TakeNormals(piece, normals);
  }
  return 1;
}

vtkMPIController* Distributed(
  vtkAlgorithm* self, vtkInformationVector** inputVector, vtkSmartPointer<vtkPointSet>& input)
{
  vtkMPIController* controller = Controller();
  if (!controller)
  {
    return nullptr;
  }
  input = internals::PointSetInput(inputVector);
  int mine = input && input->GetNumberOfPoints() > 0 ? 1 : 0, holding = 0;
  controller->AllReduce(&mine, &holding, 1, vtkCommunicator::SUM_OP);
  if (holding <= 1)
  {
    return nullptr;
  }
  Communicator::Open(self, controller); // the request's decisions from here on
  return controller;
}

vtkMPIController* SupportedRun(vtkAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkSmartPointer<vtkPointSet>& input, int& status)
{
  vtkMPIController* controller = Distributed(self, inputVector, input);
  if (controller && !Supported(self, what, input))
  {
    status = 0;
    return nullptr;
  }
  return controller;
}

int NoSolver(vtkAlgorithm* self, const char* what, vtkMPIController* controller,
  const char* solver)
{
  Proceed(self, what, "solver", false,
    "the cloud is distributed over " + std::to_string(controller->GetNumberOfProcesses()) +
      " processes and this build has no distributed " + solver +
      " (PETSc/SLEPc were not found when it was built: install libslepc-real-dev and rebuild), "
      "or run on one process");
  return 0;
}

bool CentredPoints(vtkAlgorithm* self, const char* what, vtkMPIController* controller,
  vtkPointSet* input, internals::Geometry& g)
{
  const vtkIdType owned = input ? input->GetNumberOfPoints() : 0;
  const std::string why =
    owned > 0 ? internals::GetPoints(input, g.InputPoints, g.Center) : std::string();
  if (!Proceed(self, what, "piece", why.empty(), why))
  {
    return false;
  }
  g.InputPoints.resize(3, owned);
  for (int d = 0; d < 3; ++d)
  {
    std::vector<double> axis(owned);
    for (vtkIdType i = 0; i < owned; ++i)
    {
      axis[i] = input->GetPoints()->GetData()->GetComponent(i, d);
    }
    g.Center[d] = GlobalMedian(controller, axis);
    for (vtkIdType i = 0; i < owned; ++i)
    {
      g.InputPoints(d, i) = axis[i] - g.Center[d];
    }
  }
  return true;
}
}

bool Refuse(vtkAlgorithm* self, const char* what, vtkInformationVector** inputVector, int& status,
  const char* why)
{
  vtkSmartPointer<vtkPointSet> input;
  vtkMPIController* controller = Distributed(self, inputVector, input);
  if (!controller)
  {
    return false;
  }
  Proceed(self, what, "settings", false,
    "the cloud is distributed over " + std::to_string(controller->GetNumberOfProcesses()) +
      " processes, and " +
      (why ? why : "this filter's sums over the whole cloud do not run distributed yet") +
      "; gather the cloud onto one rank first, or run on one process");
  status = 0;
  return true;
}

bool Run(vtkAlgorithm* self, const char* what, Reach reach, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const SerialRequest& serial, int& status)
{
  vtkSmartPointer<vtkPointSet> input;
  vtkMPIController* controller = Distributed(self, inputVector, input);
  if (!controller)
  {
    return false;
  }
  status = internals::Guard(self, what, outputVector,
    [&]() -> int
    {
      vtkPointSet* output = vtkPointSet::GetData(outputVector);
      Piece piece;
      std::set<std::string> injected;
      bool done = false;
      double median = 0.0;
      if (!Prepare(self, what, reach, controller, input, piece, injected, done, output, median))
      {
        return 0;
      }
      if (done)
      {
        return 1;
      }
      vtkSmartPointer<vtkPolyData> result;
      const int ok = piece.Owned == 0 ||
        Local(self, what, [&] { return RunOnPiece(piece, serial, outputVector, median, result); });
      if (!Proceed(self, what, "run", ok))
      {
        return 0;
      }
      if (piece.Owned > 0 && !self->GetAbortExecute())
      {
        Stage(self, "owned points", 0.95);
        Restrict(piece, result, injected, output);
      }
      return ExportRows(self, what, piece, output);
    });
  return true;
}

bool Agree(vtkAlgorithm* self, const char* what, bool ok)
{
  return Proceed(self, what, "check", ok);
}

Eigen::MatrixXd SumOverRanks(const Eigen::MatrixXd& local)
{
  vtkMPIController* controller = Controller();
  if (!controller)
  {
    return local;
  }
  const vtkIdType shape[2] = { local.rows(), local.cols() };
  vtkIdType largest[2] = { 0, 0 };
  controller->AllReduce(shape, largest, 2, vtkCommunicator::MAX_OP);
  Eigen::MatrixXd mine = Eigen::MatrixXd::Zero(largest[0], largest[1]);
  if (local.rows() == largest[0] && local.cols() == largest[1])
  {
    mine = local; // else an empty piece's: zero
  }
  const vtkIdType size = mine.size();
  if (size == 0)
  {
    return mine;
  }
  const int ranks = controller->GetNumberOfProcesses();
  std::vector<double> all(static_cast<std::size_t>(size) * ranks);
  controller->AllGather(mine.data(), all.data(), size);
  Eigen::MatrixXd sum = Eigen::Map<const Eigen::MatrixXd>(all.data(), largest[0], largest[1]);
  for (int r = 1; r < ranks; ++r)
  {
    sum += Eigen::Map<const Eigen::MatrixXd>(all.data() + r * size, largest[0], largest[1]);
  }
  return sum;
}
}
