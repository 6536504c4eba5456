// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiInternals.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "lboDimension.h"
#include "lboMemory.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkGeometryFilter.h"
#include "vtkIdList.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
#include "vtkLaplaceBeltramiRequest.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <sstream>

namespace vtkLaplaceBeltramiInternals
{
namespace
{
std::string Number(double value)
{
  std::ostringstream text;
  text.precision(3);
  text << value;
  return text.str();
}

// The memory a filter may plan for: LAPLACEBELTRAMI_MEMORY_LIMIT, else the physical memory.
double MemoryLimit(std::string& what)
{
  if (const char* limit = std::getenv(MemoryLimitVariable))
  {
    const double bytes = std::strtod(limit, nullptr);
    if (bytes > 0.0)
    {
      what = "the limit of " + lbo::FormatBytes(bytes) + " set by " + MemoryLimitVariable;
      return bytes;
    }
  }
  const double bytes = lbo::PhysicalMemory();
  what = "the " + lbo::FormatBytes(bytes) + " of memory this machine has";
  return bytes;
}

// Empty when `value` is a finite number in [lo, hi], else the error naming the setting.
std::string CheckRange(const char* name, double value, double lo, double hi)
{
  if (std::isfinite(value) && value >= lo && value <= hi)
  {
    return {};
  }
  std::ostringstream msg;
  msg << "the setting " << name << " is " << value << (std::isfinite(value) ? ", outside" : ", not a finite number in")
      << " its range " << lo << " to " << hi << "; set it to a number in that range";
  return msg.str();
}

// The per-axis median of the points: the centre that one stray far point cannot move.
Eigen::Vector3d MedianPoint(const lbo::Points& points)
{
  Eigen::Vector3d centre;
  std::vector<double> row(static_cast<std::size_t>(points.cols()));
  for (int d = 0; d < 3; ++d)
  {
    for (lbo::Index i = 0; i < points.cols(); ++i)
    {
      row[i] = points(d, i);
    }
    centre[d] = lbo::Median(row);
  }
  return centre;
}

// Copies the first n tuples of a 3-component array into `out` (3 x n, column-major), straight
// from the values when they are doubles or floats.
void CopyTuples3(vtkDataArray* array, vtkIdType n, double* out)
{
  if (auto* d = vtkDoubleArray::FastDownCast(array))
  {
    std::copy(d->GetPointer(0), d->GetPointer(0) + 3 * n, out);
  }
  else if (auto* f = vtkFloatArray::FastDownCast(array))
  {
    std::copy(f->GetPointer(0), f->GetPointer(0) + 3 * n, out);
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      array->GetTuple(i, out + 3 * i);
    }
  }
}

// The coordinates the core can work with: squared distances (and the products of four lengths
// the operator forms) must neither overflow nor underflow double. Checked before any neighbour
// search, so that such clouds are not refused for a consequence ("one straight line", "one
// distinct position").
std::string CheckScale(const lbo::Points& centred, const Eigen::Vector3d& center)
{
  constexpr double smallest = 1e-60, largest = 1e60;
  // A robust size: the median distance (max norm) from the median point.
  std::vector<double> size(static_cast<std::size_t>(centred.cols()));
  for (lbo::Index i = 0; i < centred.cols(); ++i)
  {
    size[i] = centred.col(i).cwiseAbs().maxCoeff();
  }
  const double typical = lbo::Median(size);
  if (typical > 0.0 && (typical < smallest || typical > largest))
  {
    return "the cloud's size is " + Number(typical) +
      " (median distance from its middle), outside the range " + Number(smallest) + " to " +
      Number(largest) +
      " in which the operator's products of lengths (up to the fourth power) stay within double "
      "precision; rescale the coordinates (results scale with them: areas by s^2, eigenvalues by "
      "1/s^2)";
  }
  const double far = centred.cwiseAbs().maxCoeff();
  if (far > 1e150)
  {
    lbo::Index i = 0;
    centred.cwiseAbs().colwise().maxCoeff().maxCoeff(&i);
    return "point " + std::to_string(i) + " lies " + Number(far) +
      " from the middle of the cloud (" + Number(center.cwiseAbs().maxCoeff()) +
      " from the origin), so its squared distances overflow double; remove it or rescale the "
      "coordinates";
  }
  return {};
}

// Warns when a tenth or more of the distinct points do not look like parts of a surface.
void WarnShapes(vtkAlgorithm* self, const Geometry& g)
{
  const lbo::ShapeCount count = lbo::CountShapes(g.Merged->GetNeighborhoods());
  const lbo::Index m = g.Size();
  const lbo::Index odd = count.Curve + count.Strip + count.Volume;
  if (m == 0 || static_cast<double>(odd) < lbo::NonSurfaceShare * static_cast<double>(m))
  {
    return;
  }
  std::ostringstream msg;
  msg << Number(100.0 * static_cast<double>(odd) / static_cast<double>(m)) << " % of the " << m
      << " distinct points do not look like parts of a surface:";
  if (count.Curve > 0)
  {
    msg << " " << count.Curve
        << " look like a curve (the spread of their neighbours across is below a tenth of that "
           "along; the first is point "
        << g.Map().Source[count.FirstCurve] << ")";
  }
  if (count.Strip > 0)
  {
    msg << (count.Curve > 0 ? "," : "") << " " << count.Strip
        << " look like a strip only a few points wide (the spread of their neighbours across is "
           "below a third of that along; the cells there overestimate the area; the first is "
           "point "
        << g.Map().Source[count.FirstStrip] << ")";
  }
  if (count.Volume > 0)
  {
    msg << (count.Curve + count.Strip > 0 ? "," : "") << " " << count.Volume
        << " look like a volume (their neighbours spread in three directions, as in a filled "
           "solid, or on a surface sampled too coarsely for its curvature; the first is point "
        << g.Map().Source[count.FirstVolume] << ")";
  }
  msg << ". The normals, area elements and operator assume a surface sampled by the points; "
         "there they are not meaningful.";
  vtkWarningWithObjectMacro(self, << msg.str());
}
}

std::string CheckSettings(vtkAlgorithm* self)
{
  auto* filter = vtkLaplaceBeltramiFilter::SafeDownCast(self);
  return filter ? vtkLaplaceBeltramiAccess::CheckSettings(filter) : std::string();
}

std::string FirstOutOfRange(std::initializer_list<Setting> settings)
{
  for (const Setting& s : settings)
  {
    std::string why = CheckRange(s.Name, s.Value, s.Min, s.Max);
    if (!why.empty())
    {
      return why;
    }
  }
  return {};
}

std::string CheckScaledSettings(vtkAlgorithm* self, const Geometry& g)
{
  const double h = lbo::Median(g.Cloud->GetSpacing());
  const lbo::Points& points = g.Merged->GetPoints();
  const double size = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
  std::ostringstream msg;
  auto* a = vtkLaplaceBeltramiAlgorithm::SafeDownCast(self);
  const double radius = a ? a->GetRadius() : 0.0;
  if (radius > 0.0 && (radius < 1e-3 * h || radius > size))
  {
    msg << "the setting Radius is " << radius << ", "
        << (radius < 1e-3 * h ? "below a thousandth of the median point spacing "
                              : "larger than the whole cloud (the diagonal of its bounding box, ")
        << (radius < 1e-3 * h ? h : size)
        << (radius < 1e-3 * h ? ", so every cell would be a speck" : ")")
        << "; set Radius to a few spacings, or to 0 for RadiusFactor times the local spacing";
    return msg.str();
  }
  auto* o = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self);
  const double t = o && o->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel
    ? o->GetKernelWidth()
    : 0.0;
  if (t > 0.0 && (t < 0.01 * h * h || t > 100.0 * size * size))
  {
    msg << "the setting KernelWidth is " << t << ", "
        << (t < 0.01 * h * h ? "below a hundredth of the squared median point spacing "
                             : "more than 100 times the squared size of the cloud (its "
                               "bounding-box diagonal squared, ")
        << (t < 0.01 * h * h ? h * h : size * size)
        << (t < 0.01 * h * h ? ", so the kernel gives no neighbour a weight above exp(-25)"
                             : "), so the kernel weighs every pair of points nearly alike")
        << "; set KernelWidth to about the squared spacing, or to 0 for KernelWidthFactor times "
           "it";
    return msg.str();
  }
  return {};
}

int Guard(vtkAlgorithm* self, const char* what, vtkInformationVector* outputVector,
  const std::function<int()>& body)
{
  std::string why;
  try
  {
    return body();
  }
  catch (const std::bad_alloc&)
  {
    why = "the machine ran out of memory; subsample the cloud or ask for less";
  }
  catch (const std::exception& e)
  {
    why = std::string("a numerical step failed (") + e.what() +
      "); check the settings and the cloud (a surface sampled at a scale near 1)";
  }
  catch (...)
  {
    why = "a numerical step failed with an unknown exception";
  }
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    if (vtkDataObject* output =
          outputVector->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
    {
      output->Initialize();
    }
  }
  vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
  return 0;
}

std::string SelectedArray(vtkAlgorithm* self, vtkPointSet* input, vtkDataArray*& selected)
{
  selected = nullptr;
  vtkInformation* info = self->GetInputArrayInformation(0);
  const int association = info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkPointData* pd = input->GetPointData();
  if (info->Has(vtkDataObject::FIELD_NAME()))
  {
    const std::string name = info->Get(vtkDataObject::FIELD_NAME());
    // "None" is the proxies' none_string: ParaView passes it when no array is chosen.
    if (name.empty() || (name == "None" && !pd->GetAbstractArray("None")))
    {
      return {};
    }
    vtkAbstractArray* array =
      association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? nullptr : pd->GetAbstractArray(name.c_str());
    if (!array)
    {
      if (input->GetCellData()->GetAbstractArray(name.c_str()))
      {
        return "the selected array '" + name +
          "' is cell data, and the operator works on point data; convert it first (Cell Data to "
          "Point Data) or select a point array";
      }
      std::string names;
      for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
      {
        const char* n = pd->GetArrayName(a);
        names += std::string(a ? ", '" : "'") + (n ? n : "") + "'";
      }
      return "the input has no point array named '" + name + "' (its point arrays: " +
        (names.empty() ? std::string("none") : names) + "); select one of them";
    }
    selected = vtkDataArray::SafeDownCast(array);
    if (!selected)
    {
      return "the selected array '" + name + "' is a " + array->GetClassName() +
        ", not numbers; select a numeric point array";
    }
  }
  else if (info->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()))
  {
    if (association == vtkDataObject::FIELD_ASSOCIATION_CELLS)
    {
      return "the selection asks for cell data, and the operator works on point data; select a "
             "point array";
    }
    selected = pd->GetAttribute(info->Get(vtkDataObject::FIELD_ATTRIBUTE_TYPE()));
  }
  if (selected && selected->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    const std::string name = selected->GetName() ? selected->GetName() : "";
    const vtkIdType tuples = selected->GetNumberOfTuples();
    selected = nullptr;
    return "the selected array '" + name + "' has " + std::to_string(tuples) + " values for " +
      std::to_string(input->GetNumberOfPoints()) + " points; select an array with one per point";
  }
  return {};
}

std::string RecordedMismatch(vtkAlgorithm* self, vtkPointSet* input, bool withOperator)
{
  vtkFieldData* fd = input->GetFieldData();
  std::string why;
  const auto compare = [&](const char* name, const char* mine)
  {
    auto* recorded = vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray(name) : nullptr);
    if (why.empty() && recorded && recorded->GetNumberOfValues() > 0 && recorded->GetValue(0) != mine)
    {
      why = std::string("they were made with ") + name + " " + recorded->GetValue(0) +
        " (the input's field data) and this filter's " + name + " is " + mine;
    }
  };
  if (auto* a = vtkLaplaceBeltramiAlgorithm::SafeDownCast(self))
  {
    compare("AreaMethod", a->GetAreaMethodAsString());
  }
  auto* o = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self);
  if (o && withOperator)
  {
    compare("OperatorType", o->GetOperatorTypeAsString());
  }
  return why;
}

void RemoveFamily(vtkPointData* pd, const char* prefix)
{
  const std::string start = prefix;
  for (int a = pd->GetNumberOfArrays() - 1; a >= 0; --a)
  {
    const char* name = pd->GetArrayName(a);
    const std::string text = name ? name : "";
    if (text.size() == start.size() + 3 && text.compare(0, start.size(), start) == 0 &&
      std::all_of(text.begin() + static_cast<std::ptrdiff_t>(start.size()), text.end(),
        [](char c) { return c >= '0' && c <= '9'; }))
    {
      pd->RemoveArray(a);
    }
  }
}

std::string GetPoints(vtkPointSet* input, lbo::Points& points, Eigen::Vector3d& center)
{
  const vtkIdType n = input->GetNumberOfPoints();
  points.resize(3, n);
  CopyTuples3(input->GetPoints()->GetData(), n, points.data());
  vtkIdType bad = 0, first = -1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!points.col(i).allFinite())
    {
      first = bad++ == 0 ? i : first;
    }
  }
  if (bad > 0)
  {
    return std::to_string(bad) + " of the " + std::to_string(n) +
      (bad == 1 ? " points has" : " points have") +
      " a non-finite coordinate (NaN or infinite; the first is point " + std::to_string(first) +
      "), and such a point has no neighbours";
  }
  // The per-axis median: the core then works on coordinates of the size of the cloud, so that a
  // large offset does not cost digits in sums (the differences of nearby points are exact either
  // way); unlike the middle of the bounding box, one stray far point does not move it.
  center = InPiece.Depth > 0 ? InPiece.Center : MedianPoint(points);
  points.colwise() -= center;
  return {};
}

bool GetNormals(vtkPointSet* input, lbo::Normals& normals, std::string& why)
{
  vtkDataArray* array = input->GetPointData()->GetArray(NormalsName);
  if (!array)
  {
    return false;
  }
  if (array->GetNumberOfComponents() != 3)
  {
    why = "the input array 'Normals' has " + std::to_string(array->GetNumberOfComponents()) +
      " components instead of 3";
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  if (array->GetNumberOfTuples() != n)
  {
    why = "the input array 'Normals' has " + std::to_string(array->GetNumberOfTuples()) +
      " tuples for " + std::to_string(n) + " points";
    return false;
  }
  normals.resize(3, n);
  CopyTuples3(array, n, normals.data());
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double length = normals.col(i).norm();
    if (!std::isfinite(length) || length < 1e-12)
    {
      why = "the input array 'Normals' has a zero or non-finite vector at point " + std::to_string(i);
      return false;
    }
    normals.col(i) /= length;
  }
  return true;
}

bool GetAreaElement(vtkPointSet* input, std::vector<double>& area, std::string& why)
{
  vtkDataArray* array = input->GetPointData()->GetArray(AreaElementName);
  if (!array)
  {
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    why = "the input array 'AreaElement' has " + std::to_string(array->GetNumberOfComponents()) +
      " components instead of 1";
    return false;
  }
  const vtkIdType n = input->GetNumberOfPoints();
  if (array->GetNumberOfTuples() != n)
  {
    why = "the input array 'AreaElement' has " + std::to_string(array->GetNumberOfTuples()) +
      " values for " + std::to_string(n) + " points";
    return false;
  }
  area.resize(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    area[i] = array->GetComponent(i, 0);
    if (!std::isfinite(area[i]) || area[i] < 0.0)
    {
      why = "the input array 'AreaElement' has a negative or non-finite value at point " +
        std::to_string(i);
      return false;
    }
  }
  return true;
}

namespace
{
// The geometry a PreparedCloud offers, and for which input and neighbour count.
struct Offer
{
  vtkPointSet* Input = nullptr;
  int Neighbors = 0;
  Geometry* Prepared = nullptr;
};
thread_local Offer Offered;
}

PreparedCloud::PreparedCloud(vtkPointSet* input, int numberOfNeighbors, Geometry& prepared)
{
  Offered = Offer{ input, numberOfNeighbors, &prepared };
}

PreparedCloud::~PreparedCloud()
{
  Offered = Offer{};
}

bool StartRequest(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, const char* what,
  Geometry& g, int& status)
{
  status = 1;
  if (self->CheckAbort())
  {
    return false; // cancelled before it started
  }
  std::string why;
  if (Offered.Prepared && Offered.Input == input &&
    Offered.Neighbors == numberOfNeighbors && Offered.Prepared->Cloud)
  {
    g = std::move(*Offered.Prepared);
    Offered = Offer{};
  }
  else
  {
    why = PrepareCloud(self, input, numberOfNeighbors, g);
  }
  if (why.empty() && g.Cloud && !self->GetAbortExecute())
  {
    why = CheckScaledSettings(self, g);
  }
  if (self->CheckAbort())
  {
    return false;
  }
  if (!why.empty())
  {
    vtkErrorWithObjectMacro(self, << what << ": " << why << ".");
    status = 0;
    return false;
  }
  return true;
}

thread_local PieceRun InPiece;

void WarnCoincident(vtkAlgorithm* self, long long count, long long n, long long first)
{
  vtkWarningWithObjectMacro(self, << count << " of the " << n
                                  << " points coincide with another point (closer than "
                                  << lbo::DuplicateTolerance
                                  << " times their spacing; the first is point " << first
                                  << "). Each group of coincident points is treated as one point "
                                     "whose area element is shared equally among them and whose "
                                     "values they all take.");
}

void WarnDetached(
  vtkAlgorithm* self, long long count, long long n, const std::string& why, long long first)
{
  vtkWarningWithObjectMacro(self, << count << " of the " << n << " points " << why
                                  << "; the first is point " << first
                                  << ". They are left out of the operator: each gets area "
                                     "element 0 and the values of the nearest other point. "
                                     "Remove them first to silence this warning.");
}

std::string PrepareCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g)
{
  const vtkIdType n = input->GetNumberOfPoints();
  if (n < 4)
  {
    return "the input has " + std::to_string(n) +
      " points, and a tangent plane needs at least 4; give a larger cloud";
  }
  self->SetProgressText("neighbours"); // the stage, shown beside ParaView's progress bar
  self->UpdateProgress(0.05);
  // The copied points and neighbour structures are the first large allocations: refuse before it.
  const lbo::MemoryEstimate need = lbo::EstimateCloudMemory(n, numberOfNeighbors);
  std::string limitText;
  const double limit = MemoryLimit(limitText);
  if (limit > 0.0 && need.Total() > limit)
  {
    return "the neighbour structures of " + std::to_string(n) + " points with " +
      std::to_string(numberOfNeighbors) + " neighbours each need about " +
      lbo::FormatBytes(need.Total()) + " of memory, more than " + limitText +
      "; subsample the cloud or lower NumberOfNeighbors";
  }
  const std::string bad = GetPoints(input, g.InputPoints, g.Center);
  if (!bad.empty())
  {
    return bad + "; remove or repair such points first";
  }
  const std::string scale = CheckScale(g.InputPoints, g.Center);
  if (!scale.empty())
  {
    return scale;
  }
  g.Merged =
    std::make_unique<lbo::MergedCloud>(g.InputPoints, numberOfNeighbors, MakeSchedule(self));
  g.Cloud = &g.Merged->GetCloud();
  if (self->GetAbortExecute())
  {
    return {};
  }
  const lbo::Index m = g.Size();
  if (m < 4)
  {
    return "the input's " + std::to_string(n) + " points lie at only " + std::to_string(m) +
      (m == 1 ? " distinct position" : " distinct positions") + " (points closer than " +
      Number(lbo::DuplicateTolerance) +
      " times their spacing count as one), and a tangent plane needs at least 4; give a cloud "
      "that samples a surface";
  }
  // A line: no spread across it beyond a millionth of the spacing (the duplicate tolerance) or
  // the coordinates' own round-off (16 units of their type's last place).
  const Eigen::Vector3d extents = lbo::PrincipalExtents(g.Merged->GetPoints());
  const double h = lbo::Median(g.Cloud->GetSpacing());
  const double epsilon = input->GetPoints()->GetDataType() == VTK_FLOAT ? FLT_EPSILON : DBL_EPSILON;
  // The magnitude of the coordinates of the points that remain (outliers are detached already, so
  // that one stray far point does not set the round-off threshold).
  const double magnitude = (g.Merged->GetPoints().colwise() + g.Center).cwiseAbs().maxCoeff();
  if (extents[1] <= std::max(lbo::DuplicateTolerance * h, 16.0 * epsilon * magnitude))
  {
    return "all " + std::to_string(n) + " points lie on one straight line (spread " +
      Number(extents[1]) + " across it, " + Number(extents[0]) +
      " along it), and the operator needs points that sample a surface; give such a cloud";
  }
  const lbo::MergeSummary& merged = g.Merged->GetSummary();
  if (merged.Coincident > 0 && InPiece.Depth == 0)
  {
    WarnCoincident(self, merged.Coincident, n, merged.FirstCoincident);
  }
  if (merged.Outliers > 0 && InPiece.Depth == 0)
  {
    std::ostringstream why;
    why << "are isolated outliers (their neighbourhood is more than "
        << lbo::OutlierFactor(g.Cloud->GetGraph().K) << " times wider than their neighbours')";
    WarnDetached(self, merged.Outliers, n, why.str(), merged.FirstOutlier);
  }
  if (merged.Background > 0 && InPiece.Depth == 0)
  {
    WarnDetached(self, merged.Background, n,
      "lie off the surface their neighbours sample (sparse background such as scanner noise: farther "
      "from their neighbours' plane than 0.6 times the neighbours' reach, or in a sparse "
      "three-dimensional scatter)",
      merged.FirstBackground);
  }
  WarnShapes(self, g);
  if (numberOfNeighbors > m - 1)
  {
    vtkWarningWithObjectMacro(self, << "NumberOfNeighbors is " << numberOfNeighbors
                                    << " but each point has only " << m - 1
                                    << " other distinct points; using " << m - 1 << ".");
  }
  return {};
}

void EnsureNormals(vtkAlgorithm* self, vtkPointSet* input, Geometry& g)
{
  if (g.Normals.cols() == g.Size())
  {
    return; // already taken or computed
  }
  std::string why;
  lbo::Normals given;
  if (GetNormals(input, given, why))
  {
    g.Normals = g.Map().IsIdentity() ? std::move(given) : lbo::GatherColumns(given, g.Map());
    g.NormalsComputed = false;
    return;
  }
  if (!why.empty() && !g.NormalsComputed)
  {
    vtkWarningWithObjectMacro(self, "Estimating normals instead of using the input's: " << why << ".");
  }
  self->SetProgressText("normals");
  self->UpdateProgress(0.2);
  g.Normals = g.Cloud->ComputeNormals();
  g.NormalsComputed = true;
}

lbo::HeatKernelOptions HeatKernelOptionsOf(vtkLaplaceBeltramiOperatorAlgorithm* self)
{
  lbo::HeatKernelOptions options;
  options.KernelWidth = self->GetKernelWidth();
  options.KernelWidthFactor = self->GetKernelWidthFactor();
  options.KernelSupport = self->GetKernelSupport();
  options.AdaptiveWidth = self->GetAdaptiveKernelWidth() != 0;
  options.NormalizeKernel = self->GetNormalizeKernel() != 0;
  options.CreaseAwareDistance = self->GetCreaseAwareDistance() != 0;
  return options;
}

lbo::CellOptions CellOptionsOf(vtkLaplaceBeltramiAlgorithm* self)
{
  lbo::CellOptions options;
  const int method = self->GetAreaMethod();
  options.Method = method == vtkLaplaceBeltramiAlgorithm::PBMH ? lbo::AreaMethod::PBMH
    : method == vtkLaplaceBeltramiAlgorithm::BSW               ? lbo::AreaMethod::BSW
    : method == vtkLaplaceBeltramiAlgorithm::Geodesic          ? lbo::AreaMethod::Geodesic
                                                               : lbo::AreaMethod::AVD;
  options.Radius = self->GetRadius();
  options.RadiusFactor = self->GetRadiusFactor();
  return options;
}

std::string ComputeCells(vtkLaplaceBeltramiAlgorithm* self, vtkPointSet* input, Geometry& g,
  bool couplings, lbo::Cells& cells)
{
  lbo::CellOptions options = CellOptionsOf(self);
  options.Couplings = couplings;
  // Detaching points changes the neighbourhoods of the others; a few passes settle it.
  constexpr int passes = 4;
  for (int pass = 0;; ++pass)
  {
    EnsureNormals(self, input, g);
    self->SetProgressText("cells");
    self->UpdateProgress(0.3);
    cells = g.Cloud->ComputeCells(g.Normals, options);
    if (self->GetAbortExecute())
    {
      return {};
    }
    const std::vector<lbo::Index> degenerate =
      lbo::DegenerateCells(cells.Area, g.Cloud->GetSpacing(), g.Merged->GetTolerance());
    if (degenerate.empty())
    {
      break;
    }
    if (static_cast<lbo::Index>(degenerate.size()) == g.Size())
    {
      return "no point has a two-dimensional neighbourhood (the neighbours of each lie on a line "
             "through it), so the points sample curves, not a surface; give a cloud that samples "
             "a surface";
    }
    if (pass + 1 == passes || !g.Merged->DetachDegenerate(degenerate))
    {
      return std::to_string(degenerate.size()) +
        " points have no two-dimensional neighbourhood "
        "(the first is point " +
        std::to_string(g.Map().Source[degenerate[0]]) +
        ") and too few others remain; give a cloud that samples a surface";
    }
    g.Cloud = &g.Merged->GetCloud();
  }
  const lbo::MergeSummary& merged = g.Merged->GetSummary();
  if (merged.Degenerate > 0)
  {
    vtkWarningWithObjectMacro(self,
      << merged.Degenerate << " of the " << g.InputSize()
      << " points have no two-dimensional neighbourhood (their neighbours lie on a line through "
         "them, as on a filament or a scan line; the first is point "
      << merged.FirstDegenerate
      << "). They are left out of the operator: each gets area element 0 and the values of the "
         "nearest other point.");
  }
  g.Area = cells.Area;
  g.AreaComputed = true;
  g.Boundary = cells.Boundary;
  return {};
}

std::string BuildOperator(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input,
  Geometry& g, lbo::SparseMatrix& stiffness)
{
  std::string why;
  std::vector<double> given;
  bool haveArea = GetAreaElement(input, given, why);
  bool haveCells = false;
  lbo::Cells cells;
  if (self->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::FiniteVolume)
  {
    const std::string failure = ComputeCells(self, input, g, true, cells);
    if (!failure.empty() || self->GetAbortExecute())
    {
      return failure;
    }
    haveCells = true;
  }
  // The input's areas, summed over each distinct point's input points (the map is final now).
  if (haveArea)
  {
    const std::string mismatch = RecordedMismatch(self, input, false);
    if (!mismatch.empty())
    {
      why = "the input's 'AreaElement' values do not fit: " + mismatch;
      haveArea = false;
    }
  }
  if (haveArea)
  {
    given = lbo::SumArea(given, g.Map());
    const auto zero = std::find_if(given.begin(), given.end(), [](double a) { return !(a > 0.0); });
    if (zero != given.end())
    {
      why = "the input array 'AreaElement' gives point " +
        std::to_string(g.Map().Source[zero - given.begin()]) + " no area";
      haveArea = false;
    }
  }
  if (!why.empty())
  {
    vtkWarningWithObjectMacro(
      self, "Computing area elements instead of using the input's: " << why << ".");
  }
  if (!haveArea && !haveCells)
  {
    const std::string failure = ComputeCells(self, input, g, false, cells);
    if (!failure.empty() || self->GetAbortExecute())
    {
      return failure;
    }
  }
  if (haveArea)
  {
    g.Area = std::move(given);
    g.AreaComputed = false;
  }
  self->SetProgressText("operator");
  self->UpdateProgress(0.5);
  if (self->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::FiniteVolume)
  {
    stiffness = g.Cloud->FiniteVolumeStiffness(cells);
  }
  else
  {
    const lbo::HeatKernelOptions options = HeatKernelOptionsOf(self);
    if (options.CreaseAwareDistance)
    {
      EnsureNormals(self, input, g);
    }
    const std::vector<double> widths = g.Cloud->KernelWidths(options);
    g.KernelWidth = lbo::Median(widths);
    stiffness = g.Cloud->HeatKernelStiffness(g.Area, widths, options, &g.Normals);
  }
  return {};
}

std::string CheckMemory(vtkLaplaceBeltramiOperatorAlgorithm* self, const Geometry& g,
  lbo::Index numberOfEigenpairs, const char* countName, lbo::Index outputPoints,
  int pairsPerSlice)
{
  const lbo::Index m = g.Size();
  double entries = lbo::FiniteVolumeEntriesPerRow;
  if (self->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel)
  {
    const lbo::HeatKernelOptions options = HeatKernelOptionsOf(self);
    entries = lbo::HeatKernelEntriesPerRow(
      g.Cloud->KernelWidth(options), options.KernelSupport, lbo::Median(g.Cloud->GetSpacing()), m);
  }
  const lbo::MemoryEstimate need = numberOfEigenpairs > 0
    ? lbo::EstimateEigenMemory(m, numberOfEigenpairs, entries, outputPoints,
        lbo::EigensolverType::Block, pairsPerSlice)
    : lbo::EstimateOperatorMemory(m, entries);
  std::string what;
  const double limit = MemoryLimit(what);
  if (limit <= 0.0 || need.Total() <= limit)
  {
    return {};
  }
  std::ostringstream msg;
  if (numberOfEigenpairs > 0)
  {
    msg << numberOfEigenpairs << " " << countName << " of " << m << " points need about "
        << lbo::FormatBytes(need.Total()) << " of memory (eigenvectors "
        << lbo::FormatBytes(need.Vectors) << ", Krylov basis " << lbo::FormatBytes(need.Basis)
        << ", operator and factorization " << lbo::FormatBytes(need.Operator + need.Factorization)
        << "), more than " << what << "; ask for fewer " << countName << " or subsample the cloud";
  }
  else
  {
    msg << "the operator of " << m << " points with about " << Number(entries)
        << " entries per row needs about " << lbo::FormatBytes(need.Total())
        << " of memory, more than " << what
        << "; choose a smaller KernelWidth or KernelWidthFactor, or subsample the cloud";
  }
  return msg.str();
}

std::string ComputeSpectrum(vtkLaplaceBeltramiSpectralAlgorithm* self, vtkPointSet* input,
  Geometry& g, int numberOfEigenpairs, const char* countName, lbo::EigenResult& spectrum,
  lbo::EigensolverType solver, bool outputArrays)
{
  // The memory check comes first, with the distinct points before any degenerate one is detached
  // (an upper bound). Beside the solver's own, the eigenvectors are held once more per input
  // point: as output arrays, or as the basis expanded to the input points (Eigenbasis) when
  // they are not the distinct points.
  const lbo::Index outputPoints =
    outputArrays || !g.Map().IsIdentity() ? g.InputSize() : 0;
  const std::string memory = CheckMemory(self, g,
    std::min<lbo::Index>(numberOfEigenpairs, g.Size()), countName, outputPoints,
    self->GetPairsPerSlice());
  if (!memory.empty())
  {
    return memory;
  }
  lbo::SparseMatrix stiffness;
  const std::string failure = BuildOperator(self, input, g, stiffness);
  if (!failure.empty() || self->GetAbortExecute())
  {
    return failure;
  }
  const lbo::Index n = g.Size();
  lbo::EigenOptions options;
  options.NumberOfEigenpairs = numberOfEigenpairs;
  options.Eigensolver = solver;
  if (options.NumberOfEigenpairs > n)
  {
    vtkWarningWithObjectMacro(self,
      "Asked for " << numberOfEigenpairs << " " << countName << " of " << n
                   << (n < g.InputSize() ? " distinct" : "") << " points; computing " << n << ".");
    options.NumberOfEigenpairs = n;
  }
  self->SetProgressText("factorization");
  self->UpdateProgress(0.6);
  if (self->CheckAbort())
  {
    return "cancelled";
  }
  // Polled before every solve with the factorization. At the first solve and every 16 after it
  // also reports progress (0.7: the number of solves is not known in advance; a short eigensolve
  // may need fewer than 16), so that an observer, or ParaView's Cancel, can stop the longest
  // stage while it runs.
  int solves = 0;
  const std::string eigensolve =
    "eigensolve (" + std::to_string(options.NumberOfEigenpairs) + " pairs): solve ";
  options.Abort = [self, &solves, &eigensolve]()
  {
    if (solves++ % 16 == 0)
    {
      self->SetProgressText((eigensolve + std::to_string(solves)).c_str());
      self->UpdateProgress(0.7);
    }
    return self->GetAbortExecute() != 0;
  };
  options.Progress = [self](double fraction) { self->UpdateProgress(0.6 + 0.3 * fraction); };
  options.PairsPerSlice = self->GetPairsPerSlice();
  options.Schedule = MakeSchedule(self);
  // Spectrum slicing: the slice and the pairs found so far beside the progress bar.
  options.SliceStarted = [self, &options](lbo::Index slice, lbo::Index accepted)
  {
    const std::string text = "eigensolve (" + std::to_string(options.NumberOfEigenpairs) +
      " pairs): slice " + std::to_string(slice + 1) + ", " + std::to_string(accepted) + " found";
    self->SetProgressText(text.c_str());
  };
  spectrum = lbo::SmallestEigenpairs(stiffness, Eigen::Map<const Eigen::VectorXd>(g.Area.data(), n), options);
  if (!spectrum.Outcome.Ok)
  {
    return spectrum.Outcome.Message + "; ask for fewer " + countName;
  }
  return {};
}

void SetNormals(vtkPointData* pd, vtkDataArray* normals)
{
  // Not vtkPointData::SetNormals: that removes the array that was the active normals before,
  // which may be an input array of another name.
  pd->AddArray(normals);
  pd->SetActiveNormals(normals->GetName());
}

void AddComputedArrays(const Geometry& g, vtkPointData* pd)
{
  const lbo::PointMap& map = g.Map();
  if (g.NormalsComputed)
  {
    SetNormals(pd, MakeNormalsArray(lbo::ExpandColumns(g.Normals, map)));
  }
  if (g.AreaComputed)
  {
    const std::vector<double> area = lbo::ExpandArea(g.Area, map);
    pd->AddArray(
      MakeScalarArray(AreaElementName, area.data(), static_cast<lbo::Index>(area.size())));
  }
  if (!g.Boundary.empty())
  {
    const std::vector<unsigned char> flags = lbo::ExpandValues(g.Boundary, map);
    vtkNew<vtkUnsignedCharArray> boundary;
    boundary->SetName("BoundaryPoints");
    boundary->SetNumberOfTuples(static_cast<vtkIdType>(flags.size()));
    std::copy(flags.begin(), flags.end(), boundary->GetPointer(0));
    pd->AddArray(boundary);
  }
}

vtkFieldData* RecordSettings(vtkAlgorithm* self, const Geometry& g, vtkPointSet* input, vtkPointSet* output)
{
  vtkNew<vtkFieldData> fd;
  fd->PassData(input->GetFieldData());
  if (auto* filter = vtkLaplaceBeltramiFilter::SafeDownCast(self))
  {
    vtkLaplaceBeltramiAccess::RecordSettings(filter, fd, !g.Boundary.empty(), g.KernelWidth);
  }
  output->SetFieldData(fd);
  return fd;
}

bool GetEigenbasis(vtkPointSet* input, int m, Eigen::MatrixXd& basis, std::vector<double>& area,
  Eigen::VectorXd* values)
{
  std::string why;
  if (!GetAreaElement(input, area, why))
  {
    return false;
  }
  if (values)
  {
    vtkDataArray* given = input->GetFieldData()->GetArray("Eigenvalues");
    if (!given || given->GetNumberOfComponents() != 1 || given->GetNumberOfTuples() < m)
    {
      return false;
    }
    values->resize(m);
    for (int k = 0; k < m; ++k)
    {
      (*values)[k] = given->GetComponent(k, 0);
    }
    if (!values->allFinite())
    {
      return false;
    }
  }
  const vtkIdType n = input->GetNumberOfPoints();
  basis.resize(n, m);
  for (int k = 0; k < m; ++k)
  {
    char name[32];
    std::snprintf(name, sizeof(name), "Eigenvector_%03d", k);
    vtkDataArray* h = input->GetPointData()->GetArray(name);
    if (!h || h->GetNumberOfComponents() != 1 || h->GetNumberOfTuples() != n)
    {
      return false;
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      basis(i, k) = h->GetComponent(i, 0);
    }
  }
  return basis.allFinite();
}

namespace
{
// Eigenbasis's work: an empty string on success (or when aborted), else what went wrong.
std::string EigenbasisOrFailure(vtkLaplaceBeltramiSpectralAlgorithm* self, vtkPointSet* input,
  Geometry& g, int count, const char* countName, Eigen::MatrixXd& basis,
  std::vector<double>& area, Eigen::VectorXd* values)
{
  const int m = static_cast<int>(std::min<lbo::Index>(count, g.Size()));
  // Input eigenvectors made with other settings (recorded in its field data) are not this
  // filter's basis: they are computed again, with a warning.
  const bool given = input->GetPointData()->GetArray("Eigenvector_000") != nullptr;
  const std::string mismatch = given ? RecordedMismatch(self, input, true) : std::string();
  if (mismatch.empty() && GetEigenbasis(input, m, basis, area, values))
  {
    return {};
  }
  if (!mismatch.empty())
  {
    vtkWarningWithObjectMacro(
      self, "Computing the eigenvectors instead of using the input's: " << mismatch << ".");
  }
  lbo::EigenResult spectrum;
  const std::string failure = ComputeSpectrum(self, input, g, count, countName, spectrum);
  if (!failure.empty() || self->GetAbortExecute())
  {
    return failure;
  }
  basis = g.Map().IsIdentity() ? std::move(spectrum.Vectors)
                               : lbo::ExpandRows(spectrum.Vectors, g.Map());
  area = lbo::ExpandArea(g.Area, g.Map());
  if (values)
  {
    *values = std::move(spectrum.Values);
  }
  return {};
}
}

bool Eigenbasis(vtkLaplaceBeltramiSpectralAlgorithm* self, const char* what, vtkPointSet* input,
  Geometry& g, int count, const char* countName, Eigen::MatrixXd& basis,
  std::vector<double>& area, Eigen::VectorXd* values, int& status)
{
  const std::string failure =
    EigenbasisOrFailure(self, input, g, count, countName, basis, area, values);
  if (self->CheckAbort())
  {
    status = 1;
    return false;
  }
  if (!failure.empty())
  {
    vtkErrorWithObjectMacro(self, << what << ": " << failure << ".");
    status = 0;
    return false;
  }
  return true;
}

std::string BuildOperatorWithinMemory(vtkLaplaceBeltramiOperatorAlgorithm* self,
  vtkPointSet* input, Geometry& g, lbo::SparseMatrix& stiffness)
{
  const std::string memory = CheckMemory(self, g, 0, "", 0);
  return memory.empty() ? BuildOperator(self, input, g, stiffness) : memory;
}

vtkSmartPointer<vtkDoubleArray> MakeMatrixArray(const char* name, const Eigen::MatrixXd& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(static_cast<int>(values.cols()));
  array->SetNumberOfTuples(values.rows());
  // VTK stores tuples contiguously: the row-major order of the N x c matrix.
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
    array->GetPointer(0), values.rows(), values.cols()) = values;
  return array;
}

std::string PointFunctions(const Geometry& g, vtkDataArray* selected, Eigen::MatrixXd& f)
{
  const lbo::Index n = g.InputSize();
  const int components = selected ? selected->GetNumberOfComponents() : 0;
  f.resize(n, 3 + components);
  for (vtkIdType i = 0; i < n; ++i)
  {
    f.row(i).head<3>() = g.InputPoints.col(i).transpose();
    for (int c = 0; c < components; ++c)
    {
      f(i, 3 + c) = selected->GetComponent(i, c);
    }
  }
  if (!f.allFinite())
  {
    return std::string("the array '") + (selected->GetName() ? selected->GetName() : "") +
      "' holds non-finite values (NaN or infinite); repair them or select another array";
  }
  return {};
}

void SetPointFunctions(const Geometry& g, const Eigen::MatrixXd& f, vtkDataArray* selected,
  const char* suffix, vtkPointSet* output)
{
  const lbo::Index n = g.InputSize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, f(i, 0) + g.Center.x(), f(i, 1) + g.Center.y(), f(i, 2) + g.Center.z());
  }
  output->SetPoints(points);
  if (selected)
  {
    const int components = selected->GetNumberOfComponents();
    vtkNew<vtkDoubleArray> array;
    array->SetName(
      (std::string(selected->GetName() ? selected->GetName() : "Array") + suffix).c_str());
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int c = 0; c < components; ++c)
      {
        array->SetTypedComponent(i, c, f(i, 3 + c));
      }
    }
    output->GetPointData()->AddArray(array);
  }
}

vtkSmartPointer<vtkDoubleArray> MakeNormalsArray(const lbo::Normals& normals)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(NormalsName);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(normals.cols());
  std::copy(normals.data(), normals.data() + normals.size(), array->GetPointer(0));
  return array;
}

vtkSmartPointer<vtkDoubleArray> MakeScalarArray(const char* name,
  const double* values,
  lbo::Index n)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(n);
  std::copy(values, values + n, array->GetPointer(0));
  return array;
}

int FillInputPortInformation(vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

bool AcceptInput(vtkAlgorithm* self, vtkInformationVector** inputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  if (input && !vtkDataSet::SafeDownCast(input))
  {
    vtkErrorWithObjectMacro(self, "Cannot take a " << input->GetClassName()
                                  << " as input: the LaplaceBeltrami filters take point sets "
                                     "(vtkPolyData, vtkUnstructuredGrid, vtkStructuredGrid, ...), "
                                     "or image data and rectilinear grids, whose points they use; "
                                     "convert it first (Table To Points for a table).");
    return false;
  }
  return true;
}

namespace
{
// The surface cells of `input` (vtkGeometryFilter: 2-D cells, the boundary faces of 3-D cells,
// lines and vertices, with their cell data) on `output`'s points, which are the input's own in
// their order: vtkGeometryFilter leaves out unused points, so its cells are mapped back to the
// input's point ids.
void SurfaceCells(vtkPointSet* input, vtkPolyData* output)
{
  vtkSmartPointer<vtkPointSet> bare = vtk::TakeSmartPointer(input->NewInstance());
  bare->ShallowCopy(input);
  bare->GetPointData()->Initialize(); // the point data stay with the input's points
  bare->GetFieldData()->Initialize();
  vtkNew<vtkGeometryFilter> surface;
  surface->SetInputData(bare);
  surface->PassThroughPointIdsOn();
  surface->Update();
  vtkPolyData* made = surface->GetOutput();
  auto* ids = vtkIdTypeArray::SafeDownCast(
    made->GetPointData()->GetArray(surface->GetOriginalPointIdsName()));
  if (!ids)
  {
    return;
  }
  const auto mapped = [ids](vtkCellArray* cells)
  {
    vtkNew<vtkCellArray> result;
    result->DeepCopy(cells);
    vtkNew<vtkIdList> point;
    for (vtkIdType c = 0; c < result->GetNumberOfCells(); ++c)
    {
      result->GetCellAtId(c, point);
      for (vtkIdType j = 0; j < point->GetNumberOfIds(); ++j)
      {
        point->SetId(j, ids->GetValue(point->GetId(j)));
      }
      result->ReplaceCellAtId(c, point);
    }
    return result;
  };
  output->SetVerts(mapped(made->GetVerts()));
  output->SetLines(mapped(made->GetLines()));
  output->SetPolys(mapped(made->GetPolys()));
  output->SetStrips(mapped(made->GetStrips()));
  output->GetCellData()->ShallowCopy(made->GetCellData());
}
}

vtkSmartPointer<vtkPolyData> PolyDataInput(vtkInformationVector* port)
{
  vtkDataSet* input = port ? vtkDataSet::GetData(port) : nullptr;
  if (!input)
  {
    return nullptr;
  }
  if (auto* poly = vtkPolyData::SafeDownCast(input))
  {
    return poly;
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  auto* pointSet = vtkPointSet::SafeDownCast(input);
  if (pointSet && pointSet->GetPoints())
  {
    poly->SetPoints(pointSet->GetPoints());
  }
  else
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(input->GetNumberOfPoints());
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      points->SetPoint(i, input->GetPoint(i));
    }
    poly->SetPoints(points);
  }
  poly->GetPointData()->ShallowCopy(input->GetPointData());
  poly->GetFieldData()->ShallowCopy(input->GetFieldData());
  if (pointSet && pointSet->GetNumberOfCells() > 0 && pointSet->GetNumberOfPoints() > 0)
  {
    SurfaceCells(pointSet, poly);
  }
  return poly;
}

vtkSmartPointer<vtkPointSet> PointSetInput(vtkInformationVector** inputVector)
{
  return PolyDataInput(inputVector[0]);
}

void PassInput(vtkPointSet* input, vtkPointSet* output)
{
  output->ShallowCopy(input);
  auto* poly = vtkPolyData::SafeDownCast(output);
  if (poly && poly->GetNumberOfCells() == 0 && poly->GetNumberOfPoints() > 0)
  {
    const vtkIdType n = poly->GetNumberOfPoints();
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfTuples(n);
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfTuples(n + 1);
    for (vtkIdType i = 0; i <= n; ++i)
    {
      if (i < n)
      {
        connectivity->SetValue(i, i);
      }
      offsets->SetValue(i, i);
    }
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    poly->SetVerts(verts);
  }
}
}
