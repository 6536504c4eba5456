// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiArrays.h"

#include "vtkLaplaceBeltramiGeometry.h"

#include "lboMemory.h"

#include "vtkCellData.h"
#include "vtkLaplaceBeltramiRequest.h"
#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGeometryFilter.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <new>
#include <sstream>

namespace vtkLaplaceBeltramiInternals
{
namespace
{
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

std::string RecordedSetting(vtkFieldData* fd, const char* name)
{
  auto* recorded = vtkStringArray::SafeDownCast(fd ? fd->GetAbstractArray(name) : nullptr);
  return recorded && recorded->GetNumberOfValues() > 0 ? recorded->GetValue(0) : std::string();
}

double RecordedNumber(vtkFieldData* fd, const char* name)
{
  vtkDataArray* recorded = fd ? fd->GetArray(name) : nullptr;
  return recorded && recorded->GetNumberOfValues() > 0 ? recorded->GetComponent(0, 0)
                                                         : std::numeric_limits<double>::quiet_NaN();
}

double RecordedWithin(vtkFieldData* fd, const char* name, double low, double high,
  double otherwise)
{
  const double value = RecordedNumber(fd, name);
  return value >= low && value <= high ? value : otherwise;
}

std::string RecordedMismatch(vtkAlgorithm* self, vtkPointSet* input, bool withOperator)
{
  vtkFieldData* fd = input->GetFieldData();
  std::string why;
  // A recorded number is a copy of the setting that made the arrays, so only equality matches.
  const auto compareNumber = [&](const char* name, double mine)
  {
    const double recorded = RecordedNumber(fd, name);
    if (why.empty() && !std::isnan(recorded) && recorded != mine)
    {
      std::ostringstream text;
      text << "they were made with " << name << " " << recorded
           << " (the input's field data) and this filter's " << name << " is " << mine;
      why = text.str();
    }
  };
  if (auto* f = vtkLaplaceBeltramiFilter::SafeDownCast(self))
  {
    compareNumber("NumberOfNeighbors", f->GetNumberOfNeighborsInUse());
  }
  // `unrecorded`: what a missing record means (nullptr: anything).
  const auto compare = [&](const char* name, const char* mine, const char* unrecorded = nullptr)
  {
    const std::string recorded = RecordedSetting(fd, name);
    const bool has = !recorded.empty();
    const std::string value = has ? recorded : std::string(unrecorded ? unrecorded : mine);
    if (why.empty() && value != mine)
    {
      why = std::string("they were made with ") + name + " " + value +
        (has ? " (the input's field data)" : " (none is recorded in the input's field data)") +
        " and this filter's " + name + " is " + mine;
    }
  };
  if (auto* a = vtkLaplaceBeltramiAlgorithm::SafeDownCast(self))
  {
    compareNumber("Radius", a->GetRadiusInUse());
    compareNumber("RadiusFactor", a->GetRadiusFactorInUse());
    compare("AreaMethod", a->GetAreaMethodInUseAsString());
  }
  auto* o = vtkLaplaceBeltramiOperatorAlgorithm::SafeDownCast(self);
  if (o && withOperator)
  {
    compare("OperatorType", o->GetOperatorTypeInUseAsString());
  }
  // An eigenbasis without a recorded boundary condition is Neumann's (made before the setting).
  auto* spectral = vtkLaplaceBeltramiSpectralAlgorithm::SafeDownCast(self);
  if (spectral && withOperator)
  {
    compare("BoundaryCondition", spectral->GetBoundaryConditionAsString(), "Neumann");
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

void ReleaseColumns(Eigen::MatrixXd& m, lbo::Index from)
{
  const lbo::Index first = from * m.rows();
  lbo::ReleasePages(m.data() + first, sizeof(double) * static_cast<std::size_t>(m.size() - first));
}

namespace
{
// Column j of `vectors` as an array of `rows` values (through `map` when given).
template <class ArrayT>
vtkSmartPointer<vtkDataArray> EigenvectorArray(
  const Eigen::MatrixXd& vectors, lbo::Index j, lbo::Index rows, const lbo::PointMap* map)
{
  auto array = vtkSmartPointer<ArrayT>::New();
  array->SetNumberOfTuples(rows);
  auto* out = array->GetPointer(0);
  using Value = typename ArrayT::ValueType;
  const double* column = vectors.col(j).data();
  for (lbo::Index i = 0; i < rows; ++i)
  {
    out[i] = static_cast<Value>(column[map ? map->Target[i] : i]);
  }
  return array;
}
}

void AddSpectrum(const double* values, lbo::Index count, Eigen::MatrixXd& vectors,
  lbo::Index rows, vtkPointSet* output, vtkTable* table, bool single, const lbo::PointMap* map)
{
  if (output)
  {
    vtkPointData* pd = output->GetPointData();
    // The whole family is replaced: an input's Eigenvector_008... of an earlier, larger request
    // would otherwise stay next to fewer Eigenvalues.
    RemoveFamily(pd, "Eigenvector_");
    // Last column first, the columns written released every 32, then added in ascending order.
    std::vector<vtkSmartPointer<vtkDataArray>> arrays(static_cast<size_t>(count));
    for (lbo::Index j = count - 1; j >= 0; --j)
    {
      arrays[j] = single ? EigenvectorArray<vtkFloatArray>(vectors, j, rows, map)
                         : EigenvectorArray<vtkDoubleArray>(vectors, j, rows, map);
      if (j % 32 == 0)
      {
        ReleaseColumns(vectors, j);
      }
    }
    vectors.resize(0, 0);
    for (lbo::Index j = 0; j < count; ++j)
    {
      char name[32];
      std::snprintf(name, sizeof(name), "Eigenvector_%03d", static_cast<int>(j));
      arrays[j]->SetName(name);
      pd->AddArray(arrays[j]);
      arrays[j] = nullptr;
    }
    if (count > 0)
    {
      pd->SetActiveScalars(count > 1 ? "Eigenvector_001" : "Eigenvector_000");
    }
    output->GetFieldData()->AddArray(MakeScalarArray("Eigenvalues", values, count));
  }
  vectors.resize(0, 0);
  if (table)
  {
    vtkNew<vtkIntArray> index;
    index->SetName("Index");
    index->SetNumberOfTuples(count);
    for (lbo::Index j = 0; j < count; ++j)
    {
      index->SetValue(j, static_cast<int>(j));
    }
    table->AddColumn(index);
    table->AddColumn(MakeScalarArray("Eigenvalue", values, count));
  }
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

bool AcceptInput(vtkAlgorithm* self, vtkInformationVector** inputVector, int& status)
{
  const char* accepted = "the LaplaceBeltrami filters take point sets (vtkPolyData, "
                         "vtkUnstructuredGrid, vtkStructuredGrid, ...), or image data and "
                         "rectilinear grids, whose points they use; convert it first (Table To "
                         "Points for a table)";
  for (int port = 0; port < self->GetNumberOfInputPorts(); ++port)
  {
    vtkDataObject* input = vtkDataObject::GetData(inputVector[port]);
    if (!input || vtkDataSet::SafeDownCast(input))
    {
      continue;
    }
    // vtkCompositeDataPipeline runs a filter once per leaf of a composite input, the leaf in place
    // of the input, and scales the progress of leaf i of n to [i/n, (i+1)/n]: the only record of
    // which block this is. A composite of one leaf reads as an input of its own.
    const double scale = self->GetProgressScale();
    if (scale > 0.0 && scale < 1.0)
    {
      const long blocks = std::lround(1.0 / scale);
      const long block = std::lround(self->GetProgressShift() / scale);
      vtkErrorWithObjectMacro(self, "Block " << block << " (of " << blocks
                                    << " non-empty blocks, counted from 0 in order) of the "
                                       "composite input is a "
                                    << input->GetClassName()
                                    << ", which has no points: its output block is left empty, "
                                       "the other blocks are processed; "
                                    << accepted << ".");
      status = 1;
      return false;
    }
    vtkErrorWithObjectMacro(
      self, "Cannot take a " << input->GetClassName() << " as input: " << accepted << ".");
    status = 0;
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
