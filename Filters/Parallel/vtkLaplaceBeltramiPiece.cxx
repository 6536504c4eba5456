// SPDX-License-Identifier: BSD-3-Clause
// Piece and ghosts: a rank's Piece of a distributed cloud (its owned points, their global ids and
// rows, the whole cloud's centre), the exchange that extends it by the other ranks' points within
// a ghost width (Source, Exchange, Extend), the filter's serial run on it (RunOnPiece, GrowPiece)
// and the restriction of that run's output to the owned points (Restrict); and the ghost-width
// policy: the width each filter's reach needs for a region's largest r_k (Settings, GhostWidth;
// the regions in vtkLaplaceBeltramiGhostReach.cxx) and the warning when a few far points make it
// wide (WarnWideBand). vtkLaplaceBeltramiMPI.h explains the widths.
#include "vtkLaplaceBeltramiPiece.h"

#include "vtkLaplaceBeltramiRequest.h"

#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "lboNeighbors.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace vtkLaplaceBeltramiMPI
{
namespace detail
{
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
}

vtkMPIController* Controller()
{
  if (internals::InPiece.Depth > 0)
  {
    return nullptr;
  }
  auto* c = vtkMPIController::SafeDownCast(vtkMultiProcessController::GetGlobalController());
  return c && c->GetNumberOfProcesses() > 1 ? c : nullptr;
}

void OwnedPoint(const Piece& piece, vtkIdType i, double x[3])
{
  piece.Input->GetPoints()->GetData()->GetTuple(i, x);
}

std::vector<double> GatherAll(vtkMPIController* controller, const std::vector<double>& mine)
{
  const int size = controller->GetNumberOfProcesses();
  vtkIdType length = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> lengths(size), offsets(size, 0);
  controller->AllGather(&length, lengths.data(), 1);
  for (int r = 1; r < size; ++r)
  {
    offsets[r] = offsets[r - 1] + lengths[r - 1];
  }
  std::vector<double> all(offsets[size - 1] + lengths[size - 1]);
  controller->AllGatherV(mine.data(), all.data(), length, lengths.data(), offsets.data());
  return all;
}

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

vtkIdType& LastGhostCount()
{
  static vtkIdType count = 0;
  return count;
}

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
  LastGhostCount() = m - piece.Owned;
}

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

vtkLaplaceBeltramiPieceSettings Settings(vtkAlgorithm* self)
{
  auto* filter = vtkLaplaceBeltramiFilter::SafeDownCast(self);
  return filter ? vtkLaplaceBeltramiAccess::DescribePiece(filter) : vtkLaplaceBeltramiPieceSettings();
}

void Stage(vtkAlgorithm* self, const char* text, double progress)
{
  self->SetProgressText(text);
  self->UpdateProgress(progress);
}

double GhostWidth(vtkAlgorithm* self, Reach reach, double rk, double median)
{
  const vtkLaplaceBeltramiPieceSettings settings = Settings(self);
  // The largest local spacing h = r_k sqrt(pi / (k + 1/2)), and the largest cell radius.
  const double h = rk * std::sqrt(3.14159265358979323846 / (settings.NumberOfNeighbors + 0.5));
  const double delta = settings.Radius > 0.0 ? settings.Radius : settings.RadiusFactor * h;
  double width = 3.0 * rk + (reach == Reach::Operator ? 4.0 : 2.0) * delta;
  if (reach == Reach::Operator && settings.Smoothing)
  {
    width += 6.0 * std::sqrt(settings.SmoothingWidthFactor) * median;
  }
  return width;
}

int GrowPiece(
  vtkAlgorithm* self, const char* what, Piece& piece, const Width& width, bool inputArrays)
{
  Stage(self, "ghost points", 0.02);
  if (!piece.Regions.Mapped)
  {
    MapReach(self, piece);
  }
  vtkSmartPointer<vtkPolyData> source = Source(piece, nullptr, inputArrays);
  for (;;)
  {
    Extend(piece, source, Exchange(piece, source, width));
    int status = 1;
    auto cloud = [&]() -> int
    {
      const Scope scope(0.0, piece.Center);
      return internals::StartRequest(self, piece.Extended, piece.K, what, piece.Cloud, status);
    };
    const int ok = piece.Owned == 0 || Local(self, what, cloud);
    if (!Proceed(self, what, "piece", ok))
    {
      return 0;
    }
    // A far point whose piece did not hold what its own reach assumed takes its cell's width.
    const std::vector<double> failed = FarPointsHeld(piece);
    if (failed.empty())
    {
      return 1;
    }
    for (vtkIdType i = 0; i < piece.Owned; ++i)
    {
      const double gid = static_cast<double>(piece.Gid[i]);
      piece.Regions.Far[i] =
        std::find(failed.begin(), failed.end(), gid) != failed.end() ? 0 : piece.Regions.Far[i];
    }
    MapCells(piece);
  }
}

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

void WarnWideBand(vtkAlgorithm* self, const Piece& piece)
{
  vtkIdType mine[2] = { static_cast<vtkIdType>(piece.ExtendedGid.size()) - piece.Owned,
    piece.Owned };
  vtkIdType sums[2] = { 0, 0 };
  piece.Controller->AllReduce(mine, sums, 2, vtkCommunicator::SUM_OP);
  if (sums[0] <= sums[1] || sums[1] == 0)
  {
    return;
  }
  const double rk = piece.AllMax(piece.Regions.Widest);
  const double median = WholeMedianSpacing(piece);
  const double widest = rk * std::sqrt(3.14159265358979323846 / (piece.K + 0.5));
  if (piece.Rank == 0 && median > 0.0 && widest > 2.0 * lbo::OutlierFactor(piece.K) * median)
  {
    vtkWarningWithObjectMacro(self, "The pieces hold "
        << static_cast<double>(sums[0]) / static_cast<double>(sums[1])
        << " ghost points per owned point: the ghost width about some points follows their "
           "k-th neighbour distance, up to "
        << rk << ", a spacing " << widest / median
        << " times the median, which points far from the rest set (a cluster of outliers, or "
           "outliers among the surface's points). Each process then holds much of the whole "
           "cloud, and the memory is not spread over the processes; remove such points first.");
  }
}
}
}
