// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiInternals.h"
#include "vtkLaplaceBeltramiSchedule.h"

#include "lboMemory.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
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
#include <cstdlib>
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
}

std::string GetPoints(vtkPointSet* input, lbo::Points& points, Eigen::Vector3d& center)
{
  const vtkIdType n = input->GetNumberOfPoints();
  points.resize(3, n);
  vtkIdType bad = 0, first = -1;
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(i, points.col(i).data());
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
  // The middle of the bounding box: the core then works on coordinates of the size of the cloud,
  // so that a large offset does not cost digits in sums (the differences of nearby points are
  // exact either way).
  center = 0.5 * (points.rowwise().minCoeff() + points.rowwise().maxCoeff());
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
  normals.resize(3, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    array->GetTuple(i, normals.col(i).data());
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

bool StartRequest(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, const char* what,
  Geometry& g, int& status)
{
  status = 1;
  if (self->CheckAbort())
  {
    return false; // cancelled before it started
  }
  const std::string why = PrepareCloud(self, input, numberOfNeighbors, g);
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

std::string PrepareCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g)
{
  const vtkIdType n = input->GetNumberOfPoints();
  if (n < 4)
  {
    return "the input has " + std::to_string(n) +
      " points, and a tangent plane needs at least 4; give a larger cloud";
  }
  const std::string bad = GetPoints(input, g.InputPoints, g.Center);
  if (!bad.empty())
  {
    return bad + "; remove or repair such points first";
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
  const double magnitude = (g.InputPoints.colwise() + g.Center).cwiseAbs().maxCoeff();
  if (extents[1] <= std::max(lbo::DuplicateTolerance * h, 16.0 * epsilon * magnitude))
  {
    return "all " + std::to_string(n) + " points lie on one straight line (spread " +
      Number(extents[1]) + " across it, " + Number(extents[0]) +
      " along it), and the operator needs points that sample a surface; give such a cloud";
  }
  const lbo::MergeSummary& merged = g.Merged->GetSummary();
  if (merged.Coincident > 0)
  {
    vtkWarningWithObjectMacro(
      self, << merged.Coincident << " of the " << n
            << " points coincide with another point (closer than " << lbo::DuplicateTolerance
            << " times their spacing; the first is point " << merged.FirstCoincident
            << "). Each group of coincident points is treated as one point whose area element is "
               "shared equally among them and whose values they all take.");
  }
  if (merged.Outliers > 0)
  {
    vtkWarningWithObjectMacro(self,
      << merged.Outliers << " of the " << n
      << " points are isolated outliers (their neighbourhood is more than "
      << lbo::OutlierFactor(g.Cloud->GetGraph().K)
      << " times wider than their neighbours'; the first is point " << merged.FirstOutlier
      << "). They are left out of the operator: each gets area element 0 and the values of the "
         "nearest other point. Remove them first to silence this warning.");
  }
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
    g.Normals = lbo::GatherColumns(given, g.Map());
    g.NormalsComputed = false;
    return;
  }
  if (!why.empty() && !g.NormalsComputed)
  {
    vtkWarningWithObjectMacro(self, "Estimating normals instead of using the input's: " << why << ".");
  }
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
  lbo::Index numberOfEigenpairs, const char* countName)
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
    ? lbo::EstimateEigenMemory(m, numberOfEigenpairs, entries, g.InputSize())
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
        << lbo::FormatBytes(need.Vectors) << ", Lanczos basis " << lbo::FormatBytes(need.Basis)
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

std::string ComputeSpectrum(vtkLaplaceBeltramiOperatorAlgorithm* self, vtkPointSet* input,
  Geometry& g, int numberOfEigenpairs, const char* countName, lbo::EigenResult& spectrum)
{
  // The memory check comes first, with the distinct points before any degenerate one is detached
  // (an upper bound).
  const std::string memory =
    CheckMemory(self, g, std::min<lbo::Index>(numberOfEigenpairs, g.Size()), countName);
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
  if (options.NumberOfEigenpairs > n)
  {
    vtkWarningWithObjectMacro(self,
      "Asked for " << numberOfEigenpairs << " " << countName << " of " << n
                   << (n < g.InputSize() ? " distinct" : "") << " points; computing " << n << ".");
    options.NumberOfEigenpairs = n;
  }
  self->UpdateProgress(0.6);
  if (self->CheckAbort())
  {
    return "cancelled";
  }
  // Polled before every solve with the factorization. Every 16 solves it also reports progress
  // (0.7: the number of solves is not known in advance), so that an observer, or ParaView's
  // Cancel, can stop the longest stage while it runs.
  int solves = 0;
  options.Abort = [self, &solves]()
  {
    if (++solves % 16 == 0)
    {
      self->UpdateProgress(0.7);
    }
    return self->GetAbortExecute() != 0;
  };
  spectrum = lbo::SmallestEigenpairs(stiffness, Eigen::Map<const Eigen::VectorXd>(g.Area.data(), n), options);
  if (!spectrum.Outcome.Ok)
  {
    return spectrum.Outcome.Message + "; ask for fewer " + countName;
  }
  return {};
}

void AddComputedArrays(const Geometry& g, vtkPointData* pd)
{
  const lbo::PointMap& map = g.Map();
  if (g.NormalsComputed)
  {
    pd->SetNormals(MakeNormalsArray(lbo::ExpandColumns(g.Normals, map)));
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

vtkFieldData* RecordSettings(vtkLaplaceBeltramiAlgorithm* self, const Geometry& g, vtkPointSet* input, vtkPointSet* output)
{
  vtkNew<vtkFieldData> fd;
  fd->PassData(input->GetFieldData());
  const auto addString = [&](const char* name, const char* value) {
    vtkNew<vtkStringArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    fd->AddArray(array);
  };
  if (!g.Boundary.empty())
  {
    addString("AreaMethod", self->GetAreaMethodAsString());
  }
  if (auto* op = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self))
  {
    addString("OperatorType", op->GetOperatorTypeAsString());
    if (op->GetOperatorType() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel)
    {
      fd->AddArray(MakeScalarArray("KernelWidth", &g.KernelWidth, 1));
      const double flags[3] = { static_cast<double>(op->GetAdaptiveKernelWidth() != 0),
        static_cast<double>(op->GetNormalizeKernel() != 0),
        static_cast<double>(op->GetCreaseAwareDistance() != 0) };
      fd->AddArray(MakeScalarArray("AdaptiveKernelWidth", flags, 1));
      fd->AddArray(MakeScalarArray("NormalizeKernel", flags + 1, 1));
      fd->AddArray(MakeScalarArray("CreaseAwareDistance", flags + 2, 1));
    }
  }
  output->SetFieldData(fd);
  return fd;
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

vtkSmartPointer<vtkDoubleArray> MakeScalarArray(const char* name, const double* values, lbo::Index n)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(n);
  std::copy(values, values + n, array->GetPointer(0));
  return array;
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
