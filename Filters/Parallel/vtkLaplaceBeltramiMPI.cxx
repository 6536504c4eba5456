// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiMPI.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiStages.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "vtkPointSet.h"

#include "lboGeodesic.h"
#include "lboNeighbors.h"


#include "vtkLaplaceBeltramiSpectralAlgorithm.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#if defined(LAPLACEBELTRAMI_HAVE_SLEPC)
#include "lboSlepc.h"
#endif

#include "vtkCommunicator.h"
#include "vtkDataObject.h"
#include "vtkDistributedPointCloudFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMPI.h"
#include "vtkMPICommunicator.h"
#include "vtkMPIController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <limits>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace vtkLaplaceBeltramiMPI
{
namespace internals = vtkLaplaceBeltramiInternals;

namespace
{
// Names of the helper arrays carried through the exchanges (never in an output).
constexpr const char* GidName = "vtkLaplaceBeltramiGlobalId";
constexpr const char* OwnerName = "vtkLaplaceBeltramiOwner";
constexpr const char* RowName = "vtkLaplaceBeltramiRow";
constexpr const char* CoordinatesName = "vtkLaplaceBeltramiCoordinates";

bool IsHelper(const char* name)
{
  const std::string n = name ? name : "";
  return n == GidName || n == OwnerName || n == RowName || n == CoordinatesName;
}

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

vtkMPIController* Controller()
{
  if (internals::InPiece.Depth > 0)
  {
    return nullptr;
  }
  auto* c = vtkMPIController::SafeDownCast(vtkMultiProcessController::GetGlobalController());
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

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

// Owned point i's coordinates, in double.
void OwnedPoint(const Piece& piece, vtkIdType i, double x[3])
{
  piece.Input->GetPoints()->GetData()->GetTuple(i, x);
}

// The median of the values of all ranks, the value the serial lbo::Median gives on the whole
// cloud (the one of rank (n - 1) / 2 in ascending order), the same on every rank: found by
// bisection on the values' order-preserving 64-bit keys, each step counting the values at or
// below a key over the ranks (64 reductions of one count; no rank holds more than its own
// values). Collective.
double GlobalMedian(vtkMPIController* controller, const std::vector<double>& mine)
{
  constexpr std::uint64_t sign = std::uint64_t(1) << 63;
  std::vector<std::uint64_t> keys(mine.size());
  for (std::size_t i = 0; i < mine.size(); ++i)
  {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &mine[i], sizeof(bits));
    keys[i] = (bits & sign) ? ~bits : (bits | sign);
  }
  std::sort(keys.begin(), keys.end());
  vtkIdType count = static_cast<vtkIdType>(keys.size()), total = 0;
  controller->AllReduce(&count, &total, 1, vtkCommunicator::SUM_OP);
  if (total == 0)
  {
    return 0.0;
  }
  // The smallest key with more than (total - 1) / 2 values at or below it.
  const vtkIdType wanted = (total - 1) / 2 + 1;
  std::uint64_t low = 0, high = ~std::uint64_t(0);
  while (low < high)
  {
    const std::uint64_t middle = low + (high - low) / 2;
    vtkIdType below =
      static_cast<vtkIdType>(std::upper_bound(keys.begin(), keys.end(), middle) - keys.begin());
    vtkIdType all = 0;
    controller->AllReduce(&below, &all, 1, vtkCommunicator::SUM_OP);
    if (all >= wanted)
    {
      high = middle;
    }
    else
    {
      low = middle + 1;
    }
  }
  const std::uint64_t bits = (low & sign) ? (low & ~sign) : ~low;
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

void Begin(Piece& piece, vtkMPIController* controller, vtkPointSet* input)
{
  piece.Controller = controller;
  piece.Rank = controller->GetLocalProcessId();
  piece.Size = controller->GetNumberOfProcesses();
  piece.Input = input;
  piece.Owned = input ? input->GetNumberOfPoints() : 0;
  std::vector<vtkIdType> counts(piece.Size, 0);
  controller->AllGather(&piece.Owned, counts.data(), 1);
  piece.FirstRow = 0;
  piece.RowFirst.assign(1, 0);
  for (int r = 0; r < piece.Size; ++r)
  {
    piece.FirstRow += r < piece.Rank ? counts[r] : 0;
    piece.GlobalSize += counts[r];
    piece.RowFirst.push_back(piece.GlobalSize);
  }
  // Global ids: the input's global-id attribute when it is one id per point, else the row.
  auto* ids = vtkIdTypeArray::SafeDownCast(input ? input->GetPointData()->GetGlobalIds() : nullptr);
  int haveIds = piece.Owned == 0 || (ids && ids->GetNumberOfComponents() == 1 &&
                                      ids->GetNumberOfTuples() == piece.Owned);
  haveIds = piece.AllMin(haveIds);
  piece.Gid.resize(piece.Owned);
  double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    piece.Gid[i] = haveIds ? ids->GetValue(i) : piece.FirstRow + i;
    double x[3];
    OwnedPoint(piece, i, x);
    for (int d = 0; d < 3; ++d)
    {
      low[d] = std::min(low[d], x[d]);
      high[d] = std::max(high[d], x[d]);
    }
  }
  if (piece.Owned > 0)
  {
    for (int d = 0; d < 3; ++d)
    {
      piece.Bounds[2 * d] = low[d];
      piece.Bounds[2 * d + 1] = high[d];
    }
  }
  // The serial run's centre (internals::GetPoints), for the pieces' coordinates.
  std::vector<double> axis(piece.Owned);
  for (int d = 0; d < 3; ++d)
  {
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      axis[i] = input->GetPoints()->GetData()->GetComponent(i, d);
    }
    piece.Center[d] = GlobalMedian(controller, axis);
  }
  double all[6];
  double mine[6] = { -low[0], -low[1], -low[2], high[0], high[1], high[2] };
  controller->AllReduce(mine, all, 6, vtkCommunicator::MAX_OP);
  piece.Diagonal = std::sqrt(
    std::pow(all[3] + all[0], 2) + std::pow(all[4] + all[1], 2) + std::pow(all[5] + all[2], 2));
}

// The largest k-th neighbour distance r_k of the owned points among themselves (at least the
// distance among all points, so an upper bound), maximised over the ranks; the whole cloud's
// diagonal when a rank has too few points to tell. The search runs on the filters' threads.
double LargestReach(vtkAlgorithm* self, const Piece& piece, int k)
{
  double local = 0.0;
  if (piece.Owned > k)
  {
    lbo::Points points(3, piece.Owned);
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      double x[3];
      OwnedPoint(piece, i, x);
      points.col(i) =
        Eigen::Vector3d(x[0] - piece.Bounds[0], x[1] - piece.Bounds[2], x[2] - piece.Bounds[4]);
    }
    const lbo::NeighborSearch search(points);
    local = lbo::LargestKthDistance(search, k, internals::MakeSchedule(self));
  }
  else if (piece.Owned > 0)
  {
    local = piece.Diagonal;
  }
  return std::min(piece.AllMax(local), piece.Diagonal);
}

// The owned points with the arrays of `extra` and, with `inputArrays`, the input's other point
// arrays, their coordinates in double, global ids, owner and global row, for an exchange. The
// normals' exchanges need no input array: each array left out is one less to send per point.
vtkSmartPointer<vtkPolyData> Source(const Piece& piece, vtkPointData* extra, bool inputArrays)
{
  auto source = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(piece.Owned);
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetName(CoordinatesName);
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(piece.Owned);
  vtkNew<vtkIdTypeArray> gid, row;
  gid->SetName(GidName);
  gid->SetNumberOfTuples(piece.Owned);
  row->SetName(RowName);
  row->SetNumberOfTuples(piece.Owned);
  vtkNew<vtkIntArray> owner;
  owner->SetName(OwnerName);
  owner->SetNumberOfTuples(piece.Owned);
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    double x[3];
    OwnedPoint(piece, i, x);
    points->SetPoint(i, x);
    xyz->SetTuple(i, x);
    gid->SetValue(i, piece.Gid[i]);
    row->SetValue(i, piece.FirstRow + i);
    owner->SetValue(i, piece.Rank);
  }
  source->SetPoints(points);
  vtkPointData* pd = source->GetPointData();
  if (piece.Input && inputArrays)
  {
    vtkPointData* in = piece.Input->GetPointData();
    for (int a = 0; a < in->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = in->GetAbstractArray(a);
      const char* name = array->GetName();
      if (name && !IsHelper(name) && !(extra && extra->GetAbstractArray(name)) &&
          array->GetNumberOfTuples() == piece.Owned)
      {
        pd->AddArray(array);
      }
    }
    // Active attributes, except global and pedigree ids: point-data copies (as in the
    // exchange) drop those.
    for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
    {
      vtkAbstractArray* active = in->GetAbstractAttribute(t);
      if (t != vtkDataSetAttributes::GLOBALIDS && t != vtkDataSetAttributes::PEDIGREEIDS &&
          active && active->GetName() && pd->GetAbstractArray(active->GetName()))
      {
        pd->SetActiveAttribute(active->GetName(), t);
      }
    }
  }
  for (int a = 0; extra && a < extra->GetNumberOfArrays(); ++a)
  {
    pd->AddArray(extra->GetAbstractArray(a));
  }
  pd->AddArray(xyz);
  pd->AddArray(gid);
  pd->AddArray(row);
  pd->AddArray(owner);
  return source;
}

// Every other rank's points within `width` of this rank's bounding box (collective).
vtkSmartPointer<vtkPolyData> Exchange(const Piece& piece, vtkPolyData* source, double width)
{
  double box[6];
  for (int d = 0; d < 3; ++d)
  {
    box[2 * d] = piece.Owned > 0 ? piece.Bounds[2 * d] - width : 1.0;
    box[2 * d + 1] = piece.Owned > 0 ? piece.Bounds[2 * d + 1] + width : -1.0;
  }
  auto received = vtkSmartPointer<vtkPolyData>::New();
  vtkDistributedPointCloudFilter::GetPointsInsideBounds(piece.Controller, source, received, box);
  return received;
}

// piece.Extended: the owned points of `source` and the ghosts of `received`, in ascending global
// id, with the source's arrays (helpers excluded) and the input's field data.
void Extend(Piece& piece, vtkPolyData* source, vtkPolyData* received)
{
  vtkPointData* rpd = received->GetPointData();
  auto* rgid = vtkIdTypeArray::SafeDownCast(rpd->GetAbstractArray(GidName));
  auto* rowner = vtkIntArray::SafeDownCast(rpd->GetAbstractArray(OwnerName));
  auto* rrow = vtkIdTypeArray::SafeDownCast(rpd->GetAbstractArray(RowName));
  auto* rxyz = vtkDoubleArray::SafeDownCast(rpd->GetAbstractArray(CoordinatesName));
  // (global id, index): owned points as -1 - i, ghosts as their index in `received`.
  std::vector<std::pair<vtkIdType, vtkIdType>> entries;
  entries.reserve(piece.Owned + received->GetNumberOfPoints());
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    entries.emplace_back(piece.Gid[i], -1 - i);
  }
  if (rgid && rowner && rrow && rxyz)
  {
    for (vtkIdType j = 0; j < received->GetNumberOfPoints(); ++j)
    {
      if (rowner->GetValue(j) != piece.Rank)
      {
        entries.emplace_back(rgid->GetValue(j), j);
      }
    }
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end(),
                  [](const auto& a, const auto& b) { return a.first == b.first; }),
    entries.end());
  const vtkIdType m = static_cast<vtkIdType>(entries.size());
  piece.Extended = vtkSmartPointer<vtkPolyData>::New();
  piece.ExtendedGid.resize(m);
  piece.ExtendedOwner.resize(m);
  piece.ExtendedRow.resize(m);
  piece.OwnedAt.assign(piece.Owned, -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(m);
  vtkPointData* spd = source->GetPointData();
  auto* srow = vtkIdTypeArray::SafeDownCast(spd->GetAbstractArray(RowName));
  for (vtkIdType e = 0; e < m; ++e)
  {
    const vtkIdType at = entries[e].second;
    double x[3];
    piece.ExtendedGid[e] = entries[e].first;
    if (at < 0)
    {
      const vtkIdType i = -1 - at;
      OwnedPoint(piece, i, x);
      piece.ExtendedOwner[e] = piece.Rank;
      piece.ExtendedRow[e] = srow->GetValue(i);
      piece.OwnedAt[i] = e;
    }
    else
    {
      rxyz->GetTuple(at, x);
      piece.ExtendedOwner[e] = rowner->GetValue(at);
      piece.ExtendedRow[e] = rrow->GetValue(at);
    }
    points->SetPoint(e, x);
  }
  piece.Extended->SetPoints(points);
  vtkPointData* epd = piece.Extended->GetPointData();
  for (int a = 0; a < spd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* from = spd->GetAbstractArray(a);
    const char* name = from->GetName();
    vtkAbstractArray* ghosts = rpd->GetAbstractArray(name);
    if (!name || IsHelper(name) || (m > piece.Owned && !ghosts))
    {
      continue;
    }
    vtkSmartPointer<vtkAbstractArray> to = vtk::TakeSmartPointer(from->NewInstance());
    to->SetName(name);
    to->SetNumberOfComponents(from->GetNumberOfComponents());
    to->SetNumberOfTuples(m);
    for (vtkIdType e = 0; e < m; ++e)
    {
      const vtkIdType at = entries[e].second;
      to->SetTuple(e, at < 0 ? -1 - at : at, at < 0 ? from : ghosts);
    }
    epd->AddArray(to);
  }
  for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
  {
    vtkAbstractArray* active = spd->GetAbstractAttribute(t);
    if (active && active->GetName() && epd->GetAbstractArray(active->GetName()))
    {
      epd->SetActiveAttribute(active->GetName(), t);
    }
  }
  if (piece.Input)
  {
    piece.Extended->GetFieldData()->ShallowCopy(piece.Input->GetFieldData());
  }
}

// The output on the owned points: the input passed through, plus the arrays the piece's run
// computed (or that were `injected` into the piece), restricted to the owned points.
void Restrict(const Piece& piece, vtkPointSet* extendedOutput,
  const std::set<std::string>& injected, vtkPointSet* output)
{
  internals::PassInput(piece.Input, output);
  vtkPointData* opd = output->GetPointData();
  vtkPointData* ipd = piece.Input->GetPointData();
  vtkPointData* xpd = piece.Extended->GetPointData();
  vtkPointData* epd = extendedOutput->GetPointData();
  for (int a = 0; a < epd->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = epd->GetAbstractArray(a);
    const char* name = array->GetName();
    if (!name || (xpd->GetAbstractArray(name) == array && ipd->GetAbstractArray(name) &&
                   !injected.count(name)))
    {
      continue; // passed through: the input's own array is in the output already
    }
    vtkSmartPointer<vtkAbstractArray> owned = vtk::TakeSmartPointer(array->NewInstance());
    owned->SetName(name);
    owned->SetNumberOfComponents(array->GetNumberOfComponents());
    owned->SetNumberOfTuples(piece.Owned);
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      owned->SetTuple(i, piece.OwnedAt[i], array);
    }
    opd->AddArray(owned);
  }
  std::vector<std::string> dropped;
  for (int a = 0; a < opd->GetNumberOfArrays(); ++a)
  {
    const char* name = opd->GetArrayName(a);
    if (name && xpd->GetAbstractArray(name) && !epd->GetAbstractArray(name))
    {
      dropped.emplace_back(name); // the filter removed it (a family it replaces)
    }
  }
  for (const std::string& name : dropped)
  {
    opd->RemoveArray(name.c_str());
  }
  for (int t = 0; t < vtkDataSetAttributes::NUM_ATTRIBUTES; ++t)
  {
    vtkAbstractArray* active = epd->GetAbstractAttribute(t);
    if (active && active->GetName() && opd->GetAbstractArray(active->GetName()))
    {
      opd->SetActiveAttribute(active->GetName(), t);
    }
  }
  vtkNew<vtkFieldData> fd;
  fd->ShallowCopy(extendedOutput->GetFieldData());
  output->SetFieldData(fd);
}

// Runs `serial` on piece.Extended; the piece's output on port 0 (a vtkPolyData) in `result`,
// the other ports in new objects of their types.
int RunOnPiece(Piece& piece, const SerialRequest& serial, vtkInformationVector* outputVector,
  double medianSpacing, vtkSmartPointer<vtkPolyData>& result)
{
  vtkNew<vtkInformationVector> in;
  vtkNew<vtkInformation> inInfo;
  inInfo->Set(vtkDataObject::DATA_OBJECT(), piece.Extended);
  in->Append(inInfo);
  vtkInformationVector* ports[1] = { in };
  vtkNew<vtkInformationVector> out;
  result = vtkSmartPointer<vtkPolyData>::New();
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    vtkNew<vtkInformation> info;
    vtkDataObject* original =
      outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT());
    vtkSmartPointer<vtkDataObject> object =
      port == 0 ? vtkSmartPointer<vtkDataObject>(result)
                : vtk::TakeSmartPointer(original ? original->NewInstance() : vtkPolyData::New());
    info->Set(vtkDataObject::DATA_OBJECT(), object);
    out->Append(info);
  }
  const Scope scope(medianSpacing, piece.Center);
  const internals::PreparedCloud prepared(piece.Extended, piece.K, piece.Cloud);
  return serial(ports, out);
}

// The neighbourhood and cell settings of the filter, for the ghost widths.
struct Settings
{
  int K = 20;
  double Radius = 0.0;
  double RadiusFactor = 0.0;

  explicit Settings(vtkAlgorithm* self)
  {
    if (auto* f = vtkLaplaceBeltramiFilter::SafeDownCast(self))
    {
      this->K = f->GetNumberOfNeighbors();
    }
    if (auto* a = vtkLaplaceBeltramiAlgorithm::SafeDownCast(self))
    {
      this->Radius = a->GetRadius();
      this->RadiusFactor = a->GetRadiusFactor();
    }
  }
};

// What this build cannot do distributed, or empty.
std::string Unsupported(vtkAlgorithm* self)
{
  auto* o = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self);
  if (o && o->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel)
  {
    return "the heat-kernel operator is not available on a distributed cloud (its default width "
           "is a median over the whole cloud and its adaptive widths spread over many neighbour "
           "rings); use OperatorType FiniteVolume, or run on one process";
  }
  return {};
}

// One error on every rank: this rank's own message, or that another rank failed.
int Failed(vtkAlgorithm* self, const char* what, int mine)
{
  if (mine)
  {
    vtkErrorWithObjectMacro(self, << what
                                  << ": another process of the distributed run failed "
                                     "(see its message).");
  }
  return 0;
}


// The stage of a distributed run, shown beside ParaView's progress bar (before the piece's own
// stages, which start at 0.05).
void Stage(vtkAlgorithm* self, const char* text, double progress)
{
  self->SetProgressText(text);
  self->UpdateProgress(progress);
}

// The centroid of the whole cloud's distinct points (the serial Centroid orientation's centre:
// the mean of the points the normals are computed on) in the frame of the piece's geometry `g`:
// each rank adds its owned distinct points, and the ranks' sums are added in rank order, so
// every rank has the same centre. Collective.
Eigen::Vector3d GlobalCentroid(const Piece& piece, const internals::Geometry& g)
{
  Eigen::MatrixXd mine = Eigen::MatrixXd::Zero(4, 1); // the coordinates' sums, the count
  if (piece.Owned > 0)
  {
    const lbo::Points& points = g.Cloud->GetPoints();
    for (lbo::Index d = 0; d < g.Size(); ++d)
    {
      if (piece.ExtendedOwner[g.Map().Source[d]] == piece.Rank)
      {
        mine.topRows(3) += points.col(d) + g.Center;
        mine(3, 0) += 1.0;
      }
    }
  }
  const Eigen::MatrixXd sum = SumOverRanks(mine);
  const Eigen::Vector3d center = sum.topRows(3) / std::max(1.0, sum(3, 0));
  return piece.Owned > 0 ? Eigen::Vector3d(center - g.Center) : center;
}

// The rank holding global row `row` of a numbering in which rank r holds rows first[r] to
// first[r + 1] - 1: -1 or the number of ranks when none does.
int Holder(const std::vector<vtkIdType>& first, vtkIdType row)
{
  return static_cast<int>(std::upper_bound(first.begin(), first.end(), row) - first.begin()) - 1;
}

// One exchange of global row numbers between every pair of ranks (`rows[r]` sent to rank r; what
// the others sent arrives in Received, in rank order), then of `columns` doubles per row along
// it: Forward sends a block per sent row and returns a block per received row, Back the
// reverse. Collective, and so is each of Forward and Back.
class RowExchange
{
public:
  RowExchange(const Piece& piece, const std::vector<std::vector<long long>>& rows)
    : Comm(*static_cast<vtkMPICommunicator*>(piece.Controller->GetCommunicator())
               ->GetMPIComm()
               ->GetHandle())
    , SendCounts(piece.Size)
    , SendOffsets(piece.Size)
    , ReceiveCounts(piece.Size)
    , ReceiveOffsets(piece.Size)
  {
    std::vector<long long> send;
    for (int r = 0; r < piece.Size; ++r)
    {
      this->SendCounts[r] = static_cast<int>(rows[r].size());
      this->SendOffsets[r] = static_cast<int>(send.size());
      send.insert(send.end(), rows[r].begin(), rows[r].end());
    }
    MPI_Alltoall(
      this->SendCounts.data(), 1, MPI_INT, this->ReceiveCounts.data(), 1, MPI_INT, this->Comm);
    int total = 0;
    for (int r = 0; r < piece.Size; ++r)
    {
      this->ReceiveOffsets[r] = total;
      total += this->ReceiveCounts[r];
    }
    this->Received.resize(total);
    MPI_Alltoallv(send.data(), this->SendCounts.data(), this->SendOffsets.data(), MPI_LONG_LONG,
      this->Received.data(), this->ReceiveCounts.data(), this->ReceiveOffsets.data(),
      MPI_LONG_LONG, this->Comm);
  }

  std::vector<long long> Received;

  std::vector<double> Forward(const std::vector<double>& out, Eigen::Index columns) const
  {
    return this->Move(out, columns, this->SendCounts, this->SendOffsets, this->ReceiveCounts,
      this->ReceiveOffsets);
  }
  std::vector<double> Back(const std::vector<double>& out, Eigen::Index columns) const
  {
    return this->Move(out, columns, this->ReceiveCounts, this->ReceiveOffsets, this->SendCounts,
      this->SendOffsets);
  }

private:
  std::vector<double> Move(const std::vector<double>& out, Eigen::Index columns,
    const std::vector<int>& outCounts, const std::vector<int>& outOffsets,
    const std::vector<int>& inCounts, const std::vector<int>& inOffsets) const
  {
    const int size = static_cast<int>(outCounts.size());
    const int c = static_cast<int>(columns);
    std::vector<int> sendCounts(size), sendOffsets(size), receiveCounts(size),
      receiveOffsets(size);
    std::size_t total = 0;
    for (int r = 0; r < size; ++r)
    {
      sendCounts[r] = outCounts[r] * c;
      sendOffsets[r] = outOffsets[r] * c;
      receiveCounts[r] = inCounts[r] * c;
      receiveOffsets[r] = inOffsets[r] * c;
      total += static_cast<std::size_t>(receiveCounts[r]);
    }
    std::vector<double> in(total);
    MPI_Alltoallv(out.data(), sendCounts.data(), sendOffsets.data(), MPI_DOUBLE, in.data(),
      receiveCounts.data(), receiveOffsets.data(), MPI_DOUBLE, this->Comm);
    return in;
  }

  MPI_Comm Comm;
  std::vector<int> SendCounts, SendOffsets, ReceiveCounts, ReceiveOffsets;
};

// Rows of a matrix distributed by rows over the ranks, rank r holding rows first[r] to
// first[r + 1] - 1 of it in `mine`: row rows[j] (a global row) in row j of the result. Each
// rank sends the rows it holds that another asks for (one request and one reply per pair of
// ranks); every rank passes as many columns. Collective.
Eigen::MatrixXd FetchRows(const Piece& piece, const std::vector<vtkIdType>& first,
  const std::vector<vtkIdType>& rows, const Eigen::MatrixXd& mine)
{
  const Eigen::Index columns = mine.cols();
  Eigen::MatrixXd values = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), columns);
  // Requests: the rows held by other ranks, grouped by holder; this rank's own are copied.
  std::vector<std::vector<long long>> wanted(piece.Size);
  std::vector<std::vector<Eigen::Index>> at(piece.Size);
  for (std::size_t j = 0; j < rows.size(); ++j)
  {
    const int holder = Holder(first, rows[j]);
    if (holder == piece.Rank)
    {
      values.row(static_cast<Eigen::Index>(j)) = mine.row(rows[j] - first[piece.Rank]);
    }
    else if (holder >= 0 && holder < piece.Size)
    {
      wanted[holder].push_back(static_cast<long long>(rows[j]));
      at[holder].push_back(static_cast<Eigen::Index>(j));
    }
  }
  const RowExchange exchange(piece, wanted);
  // Replies: the asked rows' values, `columns` per row.
  const vtkIdType held = mine.rows();
  std::vector<double> reply(exchange.Received.size() * columns);
  for (std::size_t k = 0; k < exchange.Received.size(); ++k)
  {
    const vtkIdType i = static_cast<vtkIdType>(exchange.Received[k]) - first[piece.Rank];
    for (Eigen::Index c = 0; c < columns; ++c)
    {
      reply[k * columns + c] = i >= 0 && i < held ? mine(i, c) : 0.0;
    }
  }
  const std::vector<double> answer = exchange.Back(reply, columns);
  std::size_t k = 0; // the answers come in the order of the requests
  for (int r = 0; r < piece.Size; ++r)
  {
    for (const Eigen::Index j : at[r])
    {
      for (Eigen::Index c = 0; c < columns; ++c)
      {
        values(j, c) = answer[k * columns + c];
      }
      ++k;
    }
  }
  return values;
}

// The transpose of FetchRows: the rows `values` (one per entry of `rows`, global rows) added
// into the rows this rank holds (first[rank] to first[rank + 1] - 1), each row's contributions
// summed in the order of their rank, then of their place in `rows` (this rank's own sent through
// the exchange too, so that the order holds). Collective.
Eigen::MatrixXd AddToRows(const Piece& piece, const std::vector<vtkIdType>& first,
  const std::vector<vtkIdType>& rows, const Eigen::MatrixXd& values)
{
  const Eigen::Index columns = values.cols();
  std::vector<std::vector<long long>> to(piece.Size);
  std::vector<std::vector<double>> parts(piece.Size);
  for (std::size_t j = 0; j < rows.size(); ++j)
  {
    const int holder = Holder(first, rows[j]);
    if (holder >= 0 && holder < piece.Size)
    {
      to[holder].push_back(static_cast<long long>(rows[j]));
      for (Eigen::Index c = 0; c < columns; ++c)
      {
        parts[holder].push_back(values(static_cast<Eigen::Index>(j), c));
      }
    }
  }
  const RowExchange exchange(piece, to);
  std::vector<double> out;
  for (const std::vector<double>& part : parts)
  {
    out.insert(out.end(), part.begin(), part.end());
  }
  const std::vector<double> in = exchange.Forward(out, columns);
  const vtkIdType held = first[piece.Rank + 1] - first[piece.Rank];
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(held, columns);
  for (std::size_t k = 0; k < exchange.Received.size(); ++k) // in rank order
  {
    const vtkIdType i = static_cast<vtkIdType>(exchange.Received[k]) - first[piece.Rank];
    for (Eigen::Index c = 0; c < columns && i >= 0 && i < held; ++c)
    {
      sum(i, c) += in[k * columns + c];
    }
  }
  return sum;
}

// The values of the piece's points (Extended x columns) from the owned points' values (Owned x
// columns, every rank the same columns): the owned rows copied, each ghost's row sent by its
// owner. Collective.
Eigen::MatrixXd GhostValues(const Piece& piece, const Eigen::MatrixXd& owned)
{
  return FetchRows(piece, piece.RowFirst, piece.ExtendedRow, owned);
}

// The normals of the piece's points (3 x Extended) on the piece's cloud, made to agree across the
// pieces: the owned points' columns are the serial run's normals; with `ghosts` each ghost's
// column is its owner's, else the piece's own. Collective.
void AgreedNormals(vtkAlgorithm* self, const Piece& piece, double rk, bool ghosts,
  lbo::Normals& normals)
{
  auto* normalsFilter = vtkLaplaceBeltramiNormals::SafeDownCast(self);
  const int orientation =
    normalsFilter ? normalsFilter->GetOrientation() : vtkLaplaceBeltramiNormals::Consistent;
  lbo::NormalOptions options;
  if (normalsFilter)
  {
    options.RobustIterations = normalsFilter->GetRobustIterations();
    options.RobustScale = normalsFilter->GetRobustScale();
    options.Orientation = orientation == vtkLaplaceBeltramiNormals::NoOrientation
      ? lbo::NormalOrientation::None
      : orientation == vtkLaplaceBeltramiNormals::Centroid ? lbo::NormalOrientation::Centroid
                                                           : lbo::NormalOrientation::Consistent;
  }
  if (options.Orientation == lbo::NormalOrientation::Centroid)
  {
    options.Center = GlobalCentroid(piece, piece.Cloud);
  }
  const vtkIdType m = static_cast<vtkIdType>(piece.ExtendedGid.size());
  normals = lbo::Normals::Zero(3, m);
  if (piece.Owned > 0)
  {
    const Scope scope(0.0, piece.Center);
    normals = lbo::ExpandColumns(piece.Cloud.Cloud->ComputeNormals(options), piece.Cloud.Map());
  }
  const bool agree = orientation == vtkLaplaceBeltramiNormals::Consistent;
  if (!agree && !ghosts)
  {
    return; // each normal's sign is its own (None) or set by the global centroid
  }
  lbo::Normals owned(3, piece.Owned);
  for (vtkIdType i = 0; i < piece.Owned; ++i)
  {
    owned.col(i) = normals.col(piece.OwnedAt[i]);
  }
  // The owners' normals at the piece's points.
  const Eigen::MatrixXd theirs = GhostValues(piece, owned.transpose());
  std::vector<int> flip(piece.Size, 1);
  if (agree)
  {
    // Agreement: this piece's normals at its ghosts within 3 r_k of its points' box against
    // their owners' normals.
    Stage(self, "orientation of the pieces", 0.03);
    std::vector<double> agreement(piece.Size, 0.0), all(piece.Size * piece.Size, 0.0);
    for (vtkIdType e = 0; e < m; ++e)
    {
      const int owner = piece.ExtendedOwner[e];
      double x[3];
      piece.Extended->GetPoint(e, x);
      bool near = owner != piece.Rank;
      for (int d = 0; near && d < 3; ++d)
      {
        near = x[d] >= piece.Bounds[2 * d] - 3.0 * rk && x[d] <= piece.Bounds[2 * d + 1] + 3.0 * rk;
      }
      if (near)
      {
        agreement[owner] += normals.col(e).dot(theirs.row(e).transpose());
      }
    }
    piece.Controller->AllGather(agreement.data(), all.data(), piece.Size);
    // The seed: the highest owned point of all (ties: the lowest global id), as in serial.
    double top[3] = { -VTK_DOUBLE_MAX, 0.0, 0.0 };
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      double x[3];
      OwnedPoint(piece, i, x);
      if (x[2] > top[0] || (x[2] == top[0] && static_cast<double>(piece.Gid[i]) < top[1]))
      {
        top[0] = x[2];
        top[1] = static_cast<double>(piece.Gid[i]);
      }
    }
    top[2] = piece.Rank;
    std::vector<double> tops(3 * piece.Size);
    piece.Controller->AllGather(top, tops.data(), 3);
    int root = 0;
    for (int r = 1; r < piece.Size; ++r)
    {
      if (tops[3 * r] > tops[3 * root] ||
        (tops[3 * r] == tops[3 * root] && tops[3 * r + 1] < tops[3 * root + 1]))
      {
        root = r;
      }
    }
    // Flips along a breadth-first spanning tree of the pieces that share points.
    std::fill(flip.begin(), flip.end(), 0);
    std::deque<int> queue{ root };
    flip[root] = 1;
    while (!queue.empty())
    {
      const int r = queue.front();
      queue.pop_front();
      for (int s = 0; s < piece.Size; ++s)
      {
        const double w = all[r * piece.Size + s] + all[s * piece.Size + r];
        if (!flip[s] && w != 0.0)
        {
          flip[s] = w > 0.0 ? flip[r] : -flip[r];
          queue.push_back(s);
        }
      }
    }
    for (int& f : flip)
    {
      f = f == 0 ? 1 : f; // a piece sharing no point with the others keeps its orientation
    }
  }
  for (vtkIdType e = 0; e < m; ++e)
  {
    const int owner = piece.ExtendedOwner[e];
    if (owner == piece.Rank || ghosts)
    {
      normals.col(e) = flip[owner] * theirs.row(e).transpose();
    }
  }
}

// The ghost width of the filter's reach (see the header).
double GhostWidth(vtkAlgorithm* self, Reach reach, double rk, double median)
{
  const Settings settings(self);
  // The largest local spacing h = r_k sqrt(pi / (k + 1/2)), and the largest cell radius.
  const double h = rk * std::sqrt(3.14159265358979323846 / (settings.K + 0.5));
  const double delta = settings.Radius > 0.0 ? settings.Radius : settings.RadiusFactor * h;
  double width = 3.0 * rk + (reach == Reach::Operator ? 4.0 : 2.0) * delta;
  auto* op = vtkLaplaceBeltramiOperator::SafeDownCast(self);
  if (reach == Reach::Operator && op && op->GetSmoothing())
  {
    width += 6.0 * std::sqrt(op->GetSmoothingWidthFactor()) * median;
  }
  return width;
}

// Whether the filter's settings are valid and available distributed; else one error.
bool Supported(vtkAlgorithm* self, const char* what)
{
  std::string why = internals::CheckSettings(self);
  if (why.empty())
  {
    why = Unsupported(self);
  }
  if (!why.empty())
  {
    vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
    return false;
  }
  return true;
}

// piece.Extended: the owned points and every other rank's points within `width` of their box,
// with the input's arrays when `inputArrays`; and its cloud in piece.Cloud (PrepareCloud with
// piece.K neighbours). Returns 0 on failure (reported on every rank).
int GrowPiece(vtkAlgorithm* self, const char* what, Piece& piece, double width, bool inputArrays)
{
  Stage(self, "ghost points", 0.02);
  vtkSmartPointer<vtkPolyData> source = Source(piece, nullptr, inputArrays);
  Extend(piece, source, Exchange(piece, source, width));
  int status = 1;
  int ok = piece.Owned == 0 ? 1 : 0;
  if (piece.Owned > 0)
  {
    const Scope scope(0.0, piece.Center);
    ok = internals::StartRequest(self, piece.Extended, piece.K, what, piece.Cloud, status) ? 1 : 0;
  }
  return piece.AllMin(ok) ? 1 : Failed(self, what, ok);
}

// ExportOperator on a distributed cloud, after Restrict: the piece's exported S (the rows of
// its distinct points, in its own numbering) made this rank's rows of the whole cloud's S, the
// rows of the groups whose representative it owns (the distributed solves' numbering), their
// columns in that global numbering, `StiffnessPointIds` the global ids of the rows' points and
// `StiffnessMass` their masses, with `StiffnessFirstRow` (this rank's first global row) and
// `StiffnessGlobalRows`. Returns 0 after one error on every rank. Collective.
int ExportRows(vtkAlgorithm* self, const char* what, const Piece& piece, vtkPointSet* output)
{
  auto* op = vtkLaplaceBeltramiOperator::SafeDownCast(self);
  if (!op || !op->GetExportOperator())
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
  if (!piece.AllMin(ok))
  {
    return Failed(self, what, ok);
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
  if (!ok)
  {
    vtkErrorWithObjectMacro(self, << what << ": the pieces disagree on which points coincide; "
                                  << "run on one process, or report this cloud.");
  }
  if (!piece.AllMin(ok))
  {
    return Failed(self, what, ok);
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

// The agreed normals of the piece's points (3 x Extended) as the normals of its cloud, for the
// filter's run on the piece: computed, as in the serial run, and used as they are.
void TakeNormals(Piece& piece, const lbo::Normals& normals)
{
  piece.Cloud.Normals = lbo::GatherColumns(normals, piece.Cloud.Map());
  piece.Cloud.NormalsComputed = true;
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

// The whole cloud's median spacing: the spacings of the owned distinct points of piece.Cloud
// gathered, then the serial Median. Collective.
double WholeMedianSpacing(const Piece& piece)
{
  std::vector<double> mine;
  if (piece.Owned > 0)
  {
    const std::vector<double>& spacing = piece.Cloud.Cloud->GetSpacing();
    for (std::size_t d = 0; d < spacing.size(); ++d)
    {
      if (piece.ExtendedOwner[piece.Cloud.Map().Source[d]] == piece.Rank)
      {
        mine.push_back(spacing[d]);
      }
    }
  }
  return GlobalMedian(piece.Controller, mine);
}

// A warning (rank 0) when the pieces' ghosts outnumber their owned points and the ghost width
// comes from a few far points: the largest k-th neighbour distance r_k, which sets the width,
// gives a spacing more than twice the outlier threshold (lboMerge.h OutlierFactor) times the
// median spacing. Such points (isolated outliers, detached anyway) make every piece hold much
// of the others, so the memory is not spread over the ranks. Collective.
void WarnWideBand(vtkAlgorithm* self, const Piece& piece, double rk)
{
  vtkIdType mine[2] = { static_cast<vtkIdType>(piece.ExtendedGid.size()) - piece.Owned,
    piece.Owned };
  vtkIdType sums[2] = { 0, 0 };
  piece.Controller->AllReduce(mine, sums, 2, vtkCommunicator::SUM_OP);
  if (sums[0] <= sums[1] || sums[1] == 0)
  {
    return;
  }
  const double median = WholeMedianSpacing(piece);
  const double widest = rk * std::sqrt(3.14159265358979323846 / (piece.K + 0.5));
  if (piece.Rank == 0 && median > 0.0 && widest > 2.0 * lbo::OutlierFactor(piece.K) * median)
  {
    vtkWarningWithObjectMacro(self, "The pieces hold "
        << static_cast<double>(sums[0]) / static_cast<double>(sums[1])
        << " ghost points per owned point: the ghost width follows the largest k-th neighbour "
           "distance of any point, "
        << rk << ", a spacing " << widest / median
        << " times the median, which a few far points (isolated outliers) set. Each process then "
           "holds much of the whole cloud, and the memory is not spread over the processes; "
           "remove such points first.");
  }
}

// Both distributed runs up to the piece with its ghosts, its cloud (piece.Cloud, for the
// filter's run on the piece) and agreed normals (and the global median spacing when the
// operator's smoothing needs it or `wantMedian`). Returns 0 on failure (reported on every rank).
int Prepare(vtkAlgorithm* self, const char* what, Reach reach, vtkMPIController* controller,
  vtkPointSet* input, Piece& piece, std::set<std::string>& injected, bool& done,
  vtkPointSet* output, double& median, bool wantMedian = false)
{
  done = false;
  median = 0.0;
  if (!Supported(self, what))
  {
    return 0;
  }
  Stage(self, "reach", 0.01);
  Begin(piece, controller, input);
  piece.K = Settings(self).K;
  const double rk = LargestReach(self, piece, piece.K);
  auto* op = vtkLaplaceBeltramiOperator::SafeDownCast(self);
  // The operator's smoothing reaches further, by a width from the median spacing of the cloud.
  const bool smoothing = reach == Reach::Operator && op && op->GetSmoothing();
  const bool needMedian = wantMedian || smoothing;
  auto* normalsFilter = vtkLaplaceBeltramiNormals::SafeDownCast(self);
  lbo::Normals given;
  std::string why;
  int useInput = piece.Owned == 0 || ((!normalsFilter || normalsFilter->GetKeepInputNormals()) &&
                                       internals::GetNormals(piece.Input, given, why));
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
  if (!GrowPiece(self, what, piece, onePiece ? GhostWidth(self, reach, rk, 0.0) : 3.0 * rk,
        onePiece))
  {
    return 0;
  }
  WarnMerged(self, piece);
  WarnWideBand(self, piece, rk);
  lbo::Normals normals;
  if (!useInput)
  {
    AgreedNormals(self, piece, rk, onePiece, normals);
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
    Extend(piece, source, Exchange(piece, source, GhostWidth(self, reach, rk, median)));
    piece.Cloud = internals::Geometry();
    if (!useInput)
    {
      // The filter's run takes the piece's cloud, prepared here, with the owners' normals as
      // they are (read from the array, the run would normalise them again: round-off).
      int ok = 1, status = 1;
      if (piece.Owned > 0)
      {
        const Scope scope(median, piece.Center);
        ok = internals::StartRequest(self, piece.Extended, piece.K, what, piece.Cloud, status);
      }
      if (!piece.AllMin(ok))
      {
        return Failed(self, what, ok);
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
}

namespace
{
// The MPI controller when the input is distributed (more than one rank holds points), else null.
vtkMPIController* Distributed(
  vtkInformationVector** inputVector, vtkSmartPointer<vtkPointSet>& input)
{
  vtkMPIController* controller = Controller();
  if (!controller)
  {
    return nullptr;
  }
  input = internals::PointSetInput(inputVector);
  int mine = input && input->GetNumberOfPoints() > 0 ? 1 : 0, holding = 0;
  controller->AllReduce(&mine, &holding, 1, vtkCommunicator::SUM_OP);
  return holding > 1 ? controller : nullptr;
}
}

namespace
{
// The MPI controller of a distributed run (Distributed) with settings that run distributed
// (Supported); null otherwise, with `status` 0 after the error, or left as it is when the input is
// not distributed.
vtkMPIController* SupportedRun(vtkAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkSmartPointer<vtkPointSet>& input, int& status)
{
  vtkMPIController* controller = Distributed(inputVector, input);
  if (controller && !Supported(self, what))
  {
    status = 0;
    return nullptr;
  }
  return controller;
}
}

bool Refuse(vtkAlgorithm* self, const char* what, vtkInformationVector** inputVector, int& status,
  const char* why)
{
  vtkSmartPointer<vtkPointSet> input;
  vtkMPIController* controller = Distributed(inputVector, input);
  if (!controller)
  {
    return false;
  }
  vtkErrorWithObjectMacro(self, << what << ": the cloud is distributed over "
                                << controller->GetNumberOfProcesses() << " processes, and "
                                << (why ? why : "this filter's sums over the whole cloud do not "
                                                "run distributed yet")
                                << "; gather the cloud onto one rank first, or run on one "
                                   "process.");
  status = 0;
  return true;
}

bool Run(vtkAlgorithm* self, const char* what, Reach reach, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const SerialRequest& serial, int& status)
{
  vtkSmartPointer<vtkPointSet> input;
  vtkMPIController* controller = Distributed(inputVector, input);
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
      const int ok = piece.Owned > 0 ? RunOnPiece(piece, serial, outputVector, median, result) : 1;
      if (!piece.AllMin(ok))
      {
        return Failed(self, what, ok);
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

namespace
{
// A distributed eigensolve or linear solve (`solver`) in a build without PETSc/SLEPc: the
// error saying so.
int NoSolver(vtkAlgorithm* self, const char* what, vtkMPIController* controller,
  const char* solver = "eigensolver")
{
  vtkErrorWithObjectMacro(self, << what << ": the cloud is distributed over "
                                << controller->GetNumberOfProcesses()
                                << " processes and this build has no distributed " << solver
                                << " (PETSc/SLEPc were not found when it was built: install "
                                   "libslepc-real-dev and rebuild), or run on one process.");
  return 0;
}

// g.InputPoints: the owned points, centred on the per-axis median of all points (g.Center,
// the same on every rank), as in serial (GetPoints). Returns false after one error on every
// rank. Collective.
bool CentredPoints(vtkAlgorithm* self, const char* what, vtkMPIController* controller,
  vtkPointSet* input, internals::Geometry& g)
{
  const vtkIdType owned = input ? input->GetNumberOfPoints() : 0;
  int ok = 1;
  if (owned > 0)
  {
    const std::string why = internals::GetPoints(input, g.InputPoints, g.Center);
    ok = why.empty() ? 1 : 0;
    if (!ok)
    {
      vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
    }
  }
  if (!Agree(self, what, ok))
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

#if defined(LAPLACEBELTRAMI_HAVE_SLEPC)
// The whole cloud's operator for a distributed solve: the piece with its ghosts (Prepare), the
// operator on it, and in `problem` (its Pairs left 0) the rows of the distinct points this rank
// represents (Piece::DistinctFirst: as in serial, the operator is built on the distinct points,
// a group of coincident points being one row of their lowest global id), in the global distinct
// numbering, with their A in problem.Mass; piece.DistinctOf and OwnedArea say where each owned
// point's values come from and what its share of the area is. With `medianSpacing` also the
// global median spacing; with `pieceStiffness` the piece's operator, and `pieceRows` the global
// row of each of the piece's distinct points. Returns 0 after one error on every rank.
// Collective.
int OperatorOnPiece(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkMPIController* controller, vtkPointSet* input, vtkPointSet* output, Piece& piece,
  std::set<std::string>& injected, internals::Geometry& g,
  lbo::slepc::Problem& problem, double* medianSpacing,
  lbo::SparseMatrix* pieceStiffness = nullptr, std::vector<vtkIdType>* pieceRows = nullptr)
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
  int ok = 1;
  std::string why;
  if (piece.Owned > 0)
  {
    const Scope scope(median, piece.Center);
    const internals::PreparedCloud prepared(piece.Extended, piece.K, piece.Cloud);
    int st = 1;
    ok =
      internals::StartRequest(self, piece.Extended, self->GetNumberOfNeighbors(), what, g, st) ? 1
                                                                                               : 0;
    if (ok)
    {
      why = internals::BuildOperatorWithinMemory(self, piece.Extended, g, stiffness);
      ok = why.empty() ? 1 : 0;
    }
    if (!ok && !why.empty())
    {
      vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
    }
  }
  if (!piece.AllMin(ok))
  {
    return Failed(self, what, ok);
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
  if (unmatched >= 0)
  {
    // The merge of a point's neighbours differs between its piece and theirs: it cannot, with
    // the derived ghost widths; said rather than solved wrongly.
    vtkErrorWithObjectMacro(self, << what << ": the pieces disagree on which points coincide "
                                  << "near point " << unmatched
                                  << "; run on one process, or report this cloud.");
  }
  ok = unmatched < 0 ? 1 : 0;
  if (!piece.AllMin(ok))
  {
    return Failed(self, what, ok);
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

// After OperatorOnPiece, on a rank with points: `output` gets the owned points with the input
// passed through, the arrays the piece computed (Normals, AreaElement, BoundaryPoints) and the
// recorded settings, as the serial filter's output holds them.
void OwnedOutput(vtkLaplaceBeltramiOperatorAlgorithm* self, const Piece& piece,
  const internals::Geometry& g, const std::set<std::string>& injected, vtkPointSet* output)
{
  vtkNew<vtkPolyData> result;
  internals::PassInput(piece.Extended, result);
  internals::AddComputedArrays(g, result->GetPointData());
  internals::RecordSettings(self, g, piece.Extended, result);
  Restrict(piece, result, injected, output);
}

// The distributed eigensolve of the filter's operator (OperatorOnPiece) on PETSc
// (lboSlepc.h) for the `pairs` smallest pairs (at most the points of all ranks;
// a warning naming `countName` when fewer). On a rank with points, `output` as OwnedOutput
// gives it, and `area` the owned points' A; with `medianSpacing` also the global median
// spacing. Returns 0 after one error on every rank.
int SolveOnPiece(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkMPIController* controller, vtkPointSet* input, int pairs, const char* countName,
  vtkPointSet* output, Piece& piece, lbo::slepc::Result& spectrum,
  std::vector<double>& area, double* medianSpacing = nullptr)
{
  std::set<std::string> injected;
  internals::Geometry g;
  lbo::slepc::Problem problem;
  if (!OperatorOnPiece(
        self, what, controller, input, output, piece, injected, g, problem, medianSpacing))
  {
    return 0;
  }
  const vtkIdType distinct = piece.DistinctFirst.back();
  problem.Pairs = static_cast<int>(std::min<vtkIdType>(pairs, distinct));
  if (problem.Pairs < pairs && piece.Rank == 0)
  {
    vtkWarningWithObjectMacro(self, "Asked for "
        << pairs << " " << countName << " of " << distinct
        << (distinct < piece.GlobalSize ? " distinct" : "") << " points; computing "
        << problem.Pairs << ".");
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
  problem.Progress = [self](double converged) { self->UpdateProgress(0.6 + 0.3 * converged); };
  const std::string why = lbo::slepc::Solve(problem, spectrum);
  if (!why.empty())
  {
    const std::string advice =
      spectrum.Unconverged ? std::string("; ask for fewer ") + countName : "";
    vtkErrorWithObjectMacro(self, << what << ": " << why << advice << ".");
    return 0;
  }
  if (distinct < piece.GlobalSize)
  {
    // Every owned point takes its distinct point's rows (from the rank representing it).
    spectrum.Vectors = FetchRows(piece, piece.DistinctFirst, piece.DistinctOf, spectrum.Vectors);
  }
  area = std::move(piece.OwnedArea);
  return 1;
}
#endif
}

bool RunEigenvectors(vtkLaplaceBeltramiSpectralAlgorithm* self, int pairs,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status)
{
  vtkSmartPointer<vtkPointSet> input;
  vtkMPIController* controller = Distributed(inputVector, input);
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
      lbo::slepc::Result spectrum;
      std::vector<double> area;
      if (!SolveOnPiece(self, what, controller, input, pairs,
            "eigenpairs", output, piece, spectrum, area))
      {
        return 0;
      }
      self->UpdateProgress(0.9);
      const int count = static_cast<int>(spectrum.Values.size());
      if (piece.Owned > 0)
      {
        vtkPointData* pd = output->GetPointData();
        // The whole family is replaced, as in serial.
        internals::RemoveFamily(pd, "Eigenvector_");
        for (int j = 0; j < count; ++j)
        {
          char name[32];
          std::snprintf(name, sizeof(name), "Eigenvector_%03d", j);
          pd->AddArray(
            internals::MakeScalarArray(name, spectrum.Vectors.col(j).data(), piece.Owned));
        }
        if (count > 0)
        {
          pd->SetActiveScalars(count > 1 ? "Eigenvector_001" : "Eigenvector_000");
        }
        output->GetFieldData()->AddArray(
          internals::MakeScalarArray("Eigenvalues", spectrum.Values.data(), count));
      }
      vtkNew<vtkIntArray> index;
      index->SetName("Index");
      index->SetNumberOfTuples(count);
      for (int j = 0; j < count; ++j)
      {
        index->SetValue(j, j);
      }
      table->AddColumn(index);
      table->AddColumn(internals::MakeScalarArray("Eigenvalue", spectrum.Values.data(), count));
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
      piece.K = Settings(self).K;
      if (!GrowPiece(self, what, piece, 3.0 * LargestReach(self, piece, piece.K), false))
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
  lbo::slepc::Result spectrum;
  area.clear();
  if (!SolveOnPiece(self, what, controller, input, count, countName, output, piece, spectrum, area,
        medianSpacing))
  {
    return 0;
  }
  basis = std::move(spectrum.Vectors);
  if (values)
  {
    *values = Eigen::Map<const Eigen::VectorXd>(
      spectrum.Values.data(), static_cast<Eigen::Index>(spectrum.Values.size()));
  }
  return 1;
#endif
}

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
  if (!why.empty())
  {
    vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
  }
  if (!Agree(self, what, why.empty()))
  {
    return 0;
  }
  vtkIdType columns = f.cols(), widest = 0;
  controller->AllReduce(&columns, &widest, 1, vtkCommunicator::MAX_OP);
  if (f.rows() == 0)
  {
    f.resize(0, widest);
  }
  if (steps < 1)
  {
    vtkErrorWithObjectMacro(self, << what << ": the heat flow needs at least one step.");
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
    const Eigen::Map<const Eigen::VectorXd> a(
      problem.Mass.data(), static_cast<Eigen::Index>(problem.Mass.size()));
    self->SetProgressText("distributed solves");
    for (int s = 0; why.empty() && s < steps; ++s)
    {
      const Eigen::MatrixXd rhs = a.asDiagonal() * r;
      why = solver.Solve(rhs, r);
      self->UpdateProgress(0.6 + 0.3 * (s + 1) / steps);
    }
    if (!why.empty())
    {
      vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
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
  if (!why.empty())
  {
    vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
  }
  if (!Agree(self, what, why.empty()))
  {
    return 0;
  }
  vtkIdType mine = static_cast<vtkIdType>(chosen.size()), all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::SUM_OP);
  if (all == 0)
  {
    vtkErrorWithObjectMacro(self, << what << ": the source array is zero at every point of every "
                                     "process; set it nonzero at the source points.");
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
  auto fail = [&](const std::string& message)
  {
    vtkErrorWithObjectMacro(self, << what << ": " << message << ".");
    return 0;
  };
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
    std::vector<vtkIdType> at;
    for (const vtkIdType i : chosen)
    {
      at.push_back(piece.DistinctOf[i]);
    }
    const Eigen::MatrixXd hits = AddToRows(
      piece, first, at, Eigen::MatrixXd::Ones(static_cast<Eigen::Index>(at.size()), 1));
    const Eigen::MatrixXd delta = (hits.array() != 0.0).cast<double>().matrix();
    if (failure.empty())
    {
      failure = heat.Solve(delta, u);
    }
  }
  if (!failure.empty())
  {
    return fail(failure);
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
  // distinct points (the ranks' sums added in rank order), phi shifted to a smallest value of 0.
  self->SetProgressText("distributed Poisson solve");
  self->UpdateProgress(0.8);
  Eigen::MatrixXd sum = SumOverRanks(Eigen::MatrixXd::Constant(1, 1, localScale));
  const double scale = sum(0, 0) / static_cast<double>(first.back());
  lbo::slepc::LinearSolver poisson;
  failure = poisson.Factor(problem, 1e-10 * scale, 1.0);
  Eigen::MatrixXd phi;
  if (failure.empty())
  {
    failure = poisson.Solve(b, phi);
  }
  if (!failure.empty())
  {
    return fail(failure);
  }
  int finite = phi.allFinite() ? 1 : 0;
  if (!piece.AllMin(finite))
  {
    return fail("the Poisson solve gave non-finite values");
  }
  double lowest = phi.size() > 0 ? phi.minCoeff() : VTK_DOUBLE_MAX, least = 0.0;
  controller->AllReduce(&lowest, &least, 1, vtkCommunicator::MIN_OP);
  if (first.back() < piece.GlobalSize)
  {
    phi = FetchRows(piece, first, piece.DistinctOf, phi); // every owned point: its distinct one's
  }
  distance = phi.col(0).array() - least;
  if (piece.Owned > 0)
  {
    OwnedOutput(self, piece, onPiece, injected, output);
  }
  return 1;
#endif
}

bool Agree(vtkAlgorithm* self, const char* what, bool ok)
{
  vtkMPIController* controller = Controller();
  if (!controller)
  {
    return ok;
  }
  int mine = ok ? 1 : 0, all = 0;
  controller->AllReduce(&mine, &all, 1, vtkCommunicator::MIN_OP);
  if (!all)
  {
    Failed(self, what, mine);
  }
  return all != 0;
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


