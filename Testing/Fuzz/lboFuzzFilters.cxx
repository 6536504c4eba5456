// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the VTK filters, beside the core's (lboFuzzCore.cxx): everything that
// enters through VTK and that the core target does not reach. One input builds a data object
// (vtkPolyData with or without cells, vtkUnstructuredGrid, vtkImageData, or a multiblock of
// such blocks, a table, a nested multiblock and an empty slot), point, cell and field arrays of
// random types, names, component and tuple counts with NaN and inf values, and runs it through
// one filter or a chain (Normals -> AreaElements -> Eigenvectors -> one of the nine filters), each
// with random settings inside and outside their ranges (NaN passes the clamp macros), and
// optionally cancels a run from its progress observer.
//
// Invariants (abort on violation): no crash, sanitizer report or hang (libFuzzer's -timeout);
// every filter's output (port 0) is a vtkPolyData (each block of a composite output); when no stage reported an
// error and none was cancelled, every named input point array of the right length is in the
// output's point data (but an input Eigenvector_NNN, whose family Eigenvectors replaces).
//
// Built by the CMake option LaplaceBeltrami_ENABLE_FUZZING (clang; module and core compiled with
// ASan, UBSan and coverage, ParaView's VTK uninstrumented); corpus in Testing/Fuzz/corpus-filters.
//
// Input layout: a header of bytes read in order (a byte past the end reads 0), then the points as
// triples of little-endian int16 scaled by 2^(exponent - 8), a lattice like the core target's.
#include "vtkLaplaceBeltramiAreaElements.h"
#include "vtkLaplaceBeltramiEigenvectors.h"
#include "vtkLaplaceBeltramiGeodesicDistance.h"
#include "vtkLaplaceBeltramiNormals.h"
#include "vtkLaplaceBeltramiOperator.h"
#include "vtkLaplaceBeltramiReconstruction.h"
#include "vtkLaplaceBeltramiSignatures.h"
#include "vtkLaplaceBeltramiSkeleton.h"
#include "vtkLaplaceBeltramiSpectralFilter.h"

#include "vtkBitArray.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkLogger.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace
{
void Require(bool condition)
{
  if (!condition)
  {
    std::abort();
  }
}

/// The header bytes, read in order; past the end every byte is 0 (the defaults).
struct Reader
{
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t At = 0;
  std::uint8_t Byte() { return this->At < this->Size ? this->Data[this->At++] : 0; }
};

constexpr std::size_t HeaderSize = 96;

/// A setting's value: mostly left at its default; else a special (NaN, infinities, 0, a
/// negative, extremes of double) or an ordinary value.
bool Real(Reader& r, double& value)
{
  const std::uint8_t selector = r.Byte();
  const std::uint8_t v = r.Byte();
  if (selector < 128)
  {
    return false;
  }
  const double specials[] = { std::numeric_limits<double>::quiet_NaN(),
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0.0, -1.0,
    1e-300, 1e300, v / 16.0, static_cast<double>(v), 1.0 + v / 64.0 };
  value = specials[selector % 10];
  return true;
}

bool Integer(Reader& r, int& value)
{
  const std::uint8_t selector = r.Byte();
  const std::uint8_t v = r.Byte();
  if (selector < 128)
  {
    return false;
  }
  const int specials[] = { -1, 0, 1, 2, v % 16, v, 1 << 20, std::numeric_limits<int>::max() };
  value = specials[selector % 8];
  return true;
}

#define LBO_FUZZ_REAL(filter, Name)                                                                \
  do                                                                                               \
  {                                                                                                \
    double value_;                                                                                 \
    if (Real(r, value_))                                                                           \
      (filter)->Set##Name(value_);                                                                 \
  } while (false)
#define LBO_FUZZ_INT(filter, Name)                                                                 \
  do                                                                                               \
  {                                                                                                \
    int value_;                                                                                    \
    if (Integer(r, value_))                                                                        \
      (filter)->Set##Name(value_);                                                                 \
  } while (false)

const char* const Names[] = { "f", "Normals", "AreaElement", "Eigenvector_001", "MeanCurvature",
  "Tag", "", "BoundaryPoints", "f_Laplacian", "Eigenvalues", "a name with spaces" };
constexpr int NumberOfNames = sizeof(Names) / sizeof(Names[0]);

/// One array: type, name, components, tuples (right, one short, one over, none) and values with
/// NaN and inf at chosen places.
vtkSmartPointer<vtkAbstractArray> MakeArray(Reader& r, vtkIdType tuplesWanted)
{
  const std::uint8_t type = r.Byte();
  const std::uint8_t name = r.Byte();
  const std::uint8_t shape = r.Byte();
  const std::uint8_t values = r.Byte();
  vtkSmartPointer<vtkAbstractArray> array;
  switch (type % 8)
  {
    case 0: array = vtkSmartPointer<vtkDoubleArray>::New(); break;
    case 1: array = vtkSmartPointer<vtkFloatArray>::New(); break;
    case 2: array = vtkSmartPointer<vtkIntArray>::New(); break;
    case 3: array = vtkSmartPointer<vtkUnsignedCharArray>::New(); break;
    case 4: array = vtkSmartPointer<vtkIdTypeArray>::New(); break;
    case 5: array = vtkSmartPointer<vtkBitArray>::New(); break;
    case 6: array = vtkSmartPointer<vtkStringArray>::New(); break;
    default: array = vtkSmartPointer<vtkDoubleArray>::New(); break;
  }
  if (name % 16 < NumberOfNames)
  {
    array->SetName(Names[name % 16]);
  }
  const int components[] = { 1, 1, 3, 2, 4, 9, 1, 3 };
  array->SetNumberOfComponents(components[shape % 8]);
  const vtkIdType tuples[] = { tuplesWanted, tuplesWanted, tuplesWanted, tuplesWanted - 1,
    tuplesWanted + 1, 0, tuplesWanted, 1 };
  const vtkIdType n = std::max<vtkIdType>(0, tuples[(shape >> 3) % 8]);
  array->SetNumberOfTuples(n);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (vtkIdType i = 0; i < n * array->GetNumberOfComponents(); ++i)
  {
    double v = std::sin(0.37 * static_cast<double>(i) * (1 + values % 7)) * (values >> 4);
    const bool real = type % 8 < 2 || type % 8 == 7; // NaN and inf only where they exist
    if (real && (values & 8) && i % 17 == values % 17)
    {
      v = (values & 1) ? nan : inf;
    }
    if (auto* data = vtkDataArray::SafeDownCast(array))
    {
      data->SetVariantValue(i, vtkVariant(v));
    }
    else
    {
      vtkStringArray::SafeDownCast(array)->SetValue(i, std::to_string(v));
    }
  }
  return array;
}

void AddArrays(Reader& r, vtkDataSet* data)
{
  const int count = r.Byte() % 5;
  for (int a = 0; a < count; ++a)
  {
    const std::uint8_t where = r.Byte();
    const vtkIdType points = data->GetNumberOfPoints();
    switch (where % 6)
    {
      case 4: data->GetCellData()->AddArray(MakeArray(r, data->GetNumberOfCells())); break;
      case 5: data->GetFieldData()->AddArray(MakeArray(r, 1 + where / 32)); break;
      default:
      {
        auto array = MakeArray(r, points);
        data->GetPointData()->AddArray(array);
        if (where & 64)
        {
          data->GetPointData()->SetActiveAttribute(array->GetName() ? array->GetName() : "",
            (where & 128) ? vtkDataSetAttributes::NORMALS : vtkDataSetAttributes::SCALARS);
        }
      }
    }
  }
}

vtkSmartPointer<vtkPoints> MakePoints(const std::uint8_t* data, std::size_t size, Reader& r)
{
  const std::uint8_t precision = r.Byte();
  const std::uint8_t special = r.Byte();
  const int exponent = (precision & 2) ? 8 * ((precision >> 2) % 64) - 256 : 0;
  vtkNew<vtkPoints> points;
  points->SetDataType((precision & 1) ? VTK_FLOAT : VTK_DOUBLE);
  const vtkIdType n = static_cast<vtkIdType>(size / 6);
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    for (int d = 0; d < 3; ++d)
    {
      std::int16_t v;
      std::memcpy(&v, data + 6 * i + 2 * d, 2);
      p[d] = std::ldexp(static_cast<double>(v), exponent - 8);
    }
    points->SetPoint(i, p);
  }
  if (n > 0 && (special & 1))
  {
    double p[3] = { 0, 0, 0 };
    p[special % 3] = (special & 2) ? std::numeric_limits<double>::quiet_NaN()
                                   : std::numeric_limits<double>::infinity();
    points->SetPoint((special >> 3) % n, p);
  }
  return points;
}

/// Cells of `size` points over consecutive point ids.
void AddCells(vtkCellArray* cells, vtkIdType points, int size)
{
  for (vtkIdType c = 0; c + size <= points; c += size)
  {
    std::vector<vtkIdType> ids(size);
    for (int j = 0; j < size; ++j)
    {
      ids[j] = c + j;
    }
    cells->InsertNextCell(size, ids.data());
  }
}

vtkSmartPointer<vtkDataSet> MakeBlock(
  int kind, Reader& r, const std::uint8_t* data, std::size_t size)
{
  auto points = MakePoints(data, size, r);
  const vtkIdType n = points->GetNumberOfPoints();
  vtkSmartPointer<vtkDataSet> block;
  switch (kind % 5)
  {
    case 0: // a bare cloud, or with a vertex per point
    case 1:
    {
      auto poly = vtkSmartPointer<vtkPolyData>::New();
      poly->SetPoints(points);
      if (kind % 5 == 1)
      {
        vtkNew<vtkCellArray> verts;
        AddCells(verts, n, 1);
        poly->SetVerts(verts);
      }
      block = poly;
      break;
    }
    case 2: // triangles and lines
    {
      auto poly = vtkSmartPointer<vtkPolyData>::New();
      poly->SetPoints(points);
      vtkNew<vtkCellArray> polys;
      AddCells(polys, n, 3);
      poly->SetPolys(polys);
      vtkNew<vtkCellArray> lines;
      AddCells(lines, std::min<vtkIdType>(n, 8), 2);
      poly->SetLines(lines);
      block = poly;
      break;
    }
    case 3: // tetrahedra, or vertices
    {
      auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
      grid->SetPoints(points);
      const bool tets = r.Byte() & 1;
      vtkNew<vtkCellArray> cells;
      AddCells(cells, n, tets ? 4 : 1);
      grid->SetCells(tets ? VTK_TETRA : VTK_VERTEX, cells);
      block = grid;
      break;
    }
    default: // image data as its points
    {
      auto image = vtkSmartPointer<vtkImageData>::New();
      const std::uint8_t shape = r.Byte();
      image->SetDimensions(1 + shape % 24, 1 + (shape >> 3) % 24, 1 + (shape >> 6));
      image->SetSpacing(1.0 + r.Byte() / 32.0, 1.0, (shape & 128) ? 0.0 : 1.0);
      block = image;
      break;
    }
  }
  AddArrays(r, block);
  return block;
}

vtkSmartPointer<vtkDataObject> MakeInput(Reader& r, const std::uint8_t* data, std::size_t size)
{
  const std::uint8_t kind = r.Byte();
  if (kind % 8 < 5)
  {
    return MakeBlock(kind % 8, r, data, size);
  }
  // A multiblock: the points split between up to three data-set blocks, plus optionally a table,
  // a nested multiblock and an empty slot.
  auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  const int parts = 1 + (kind >> 3) % 3;
  const std::size_t share = (size / 6 / parts) * 6;
  for (int b = 0; b < parts; ++b)
  {
    blocks->SetBlock(b, MakeBlock(r.Byte(), r, data + b * share, share));
  }
  const std::uint8_t extras = r.Byte();
  unsigned next = parts;
  if (extras & 1)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> column;
    column->SetName("x");
    column->SetNumberOfTuples(4);
    column->FillValue(1.0);
    table->AddColumn(column);
    blocks->SetBlock(next++, table);
  }
  if (extras & 2)
  {
    blocks->SetBlock(next++, nullptr);
  }
  if (extras & 4)
  {
    vtkNew<vtkMultiBlockDataSet> nested;
    nested->SetBlock(0, MakeBlock(r.Byte(), r, data, std::min<std::size_t>(size, 6 * 40)));
    blocks->SetBlock(next++, nested);
  }
  return blocks;
}

using FilterPointer = vtkSmartPointer<vtkLaplaceBeltramiFilter>;

void AlgorithmSettings(Reader& r, vtkLaplaceBeltramiAlgorithm* f)
{
  LBO_FUZZ_INT(f, AreaMethod);
  LBO_FUZZ_REAL(f, Radius);
  LBO_FUZZ_REAL(f, RadiusFactor);
}

void OperatorSettings(Reader& r, vtkLaplaceBeltramiOperatorAlgorithm* f)
{
  AlgorithmSettings(r, f);
  LBO_FUZZ_INT(f, OperatorType);
  LBO_FUZZ_REAL(f, KernelWidth);
  LBO_FUZZ_REAL(f, KernelWidthFactor);
  LBO_FUZZ_REAL(f, KernelSupport);
  const std::uint8_t flags = r.Byte();
  f->SetAdaptiveKernelWidth(flags & 1);
  f->SetNormalizeKernel((flags & 2) != 0);
  f->SetCreaseAwareDistance(flags & 4);
}

void SpectralSettings(Reader& r, vtkLaplaceBeltramiSpectralAlgorithm* f)
{
  OperatorSettings(r, f);
  LBO_FUZZ_INT(f, PairsPerSlice);
}

/// Filter `which` (0-8) with random settings.
FilterPointer MakeFilter(int which, Reader& r)
{
  FilterPointer filter;
  switch (which)
  {
    case 0:
    {
      vtkNew<vtkLaplaceBeltramiNormals> f;
      LBO_FUZZ_INT(f, RobustIterations);
      LBO_FUZZ_REAL(f, RobustScale);
      LBO_FUZZ_INT(f, Orientation);
      f->SetKeepInputNormals(r.Byte() & 1);
      filter = f;
      break;
    }
    case 1:
    {
      vtkNew<vtkLaplaceBeltramiAreaElements> f;
      AlgorithmSettings(r, f);
      filter = f;
      break;
    }
    case 2:
    {
      vtkNew<vtkLaplaceBeltramiEigenvectors> f;
      SpectralSettings(r, f);
      LBO_FUZZ_INT(f, NumberOfEigenpairs);
      LBO_FUZZ_INT(f, Eigensolver);
      filter = f;
      break;
    }
    case 3:
    {
      vtkNew<vtkLaplaceBeltramiOperator> f;
      OperatorSettings(r, f);
      const std::uint8_t flags = r.Byte();
      f->SetComputeMeanCurvature(flags & 1);
      f->SetSmoothing(flags & 2);
      f->SetExportOperator(flags & 4);
      LBO_FUZZ_REAL(f, SmoothingWidthFactor);
      filter = f;
      break;
    }
    case 4:
    {
      vtkNew<vtkLaplaceBeltramiSignatures> f;
      SpectralSettings(r, f);
      LBO_FUZZ_INT(f, NumberOfEigenpairs);
      LBO_FUZZ_INT(f, NumberOfTimes);
      LBO_FUZZ_REAL(f, MinimumTime);
      LBO_FUZZ_REAL(f, MaximumTime);
      LBO_FUZZ_INT(f, NumberOfEnergies);
      LBO_FUZZ_INT(f, NumberOfGPSComponents);
      filter = f;
      break;
    }
    case 5:
    {
      vtkNew<vtkLaplaceBeltramiSpectralFilter> f;
      SpectralSettings(r, f);
      LBO_FUZZ_INT(f, Method);
      LBO_FUZZ_INT(f, Transfer);
      LBO_FUZZ_INT(f, NumberOfBases);
      LBO_FUZZ_REAL(f, Cutoff);
      LBO_FUZZ_REAL(f, TaperWidth);
      LBO_FUZZ_REAL(f, BandLow);
      LBO_FUZZ_REAL(f, BandHigh);
      LBO_FUZZ_REAL(f, Gain);
      LBO_FUZZ_REAL(f, Time);
      LBO_FUZZ_INT(f, ImplicitSteps);
      filter = f;
      break;
    }
    case 6:
    {
      vtkNew<vtkLaplaceBeltramiReconstruction> f;
      SpectralSettings(r, f);
      LBO_FUZZ_INT(f, NumberOfBases);
      filter = f;
      break;
    }
    case 7:
    {
      vtkNew<vtkLaplaceBeltramiGeodesicDistance> f;
      OperatorSettings(r, f);
      LBO_FUZZ_REAL(f, TimeFactor);
      filter = f;
      break;
    }
    default:
    {
      vtkNew<vtkLaplaceBeltramiSkeleton> f;
      OperatorSettings(r, f);
      LBO_FUZZ_REAL(f, ContractionWeight);
      LBO_FUZZ_REAL(f, ContractionGrowth);
      LBO_FUZZ_REAL(f, AttractionWeight);
      LBO_FUZZ_REAL(f, AreaRatio);
      LBO_FUZZ_INT(f, MaximumIterations);
      LBO_FUZZ_REAL(f, SampleRadiusFactor);
      LBO_FUZZ_REAL(f, LoopLength);
      filter = f;
      break;
    }
  }
  const std::uint8_t k = r.Byte();
  if (k & 128)
  {
    filter->SetNumberOfNeighbors(k % 64);
  }
  const std::uint8_t selection = r.Byte();
  if (selection & 128)
  {
    filter->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, Names[selection % NumberOfNames]);
  }
  else if (selection & 64)
  {
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      vtkDataSetAttributes::SCALARS);
  }
  return filter;
}

struct Counter
{
  int Errors = 0;
  int Progress = 0;
  int AbortAt = -1;
};

void OnError(vtkObject*, unsigned long, void* data, void*)
{
  static_cast<Counter*>(data)->Errors++;
}

void OnProgress(vtkObject* caller, unsigned long, void* data, void*)
{
  auto* counter = static_cast<Counter*>(data);
  if (counter->Progress++ == counter->AbortAt)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}

void RequirePolyData(vtkDataObject* output)
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(output))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      Require(vtkPolyData::SafeDownCast(it->GetCurrentDataObject()) != nullptr);
    }
    return;
  }
  Require(vtkPolyData::SafeDownCast(output) != nullptr);
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // The filters' messages are expected; printing them would only slow the run.
  vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < HeaderSize)
  {
    return 0;
  }
  Reader r{ data, HeaderSize };
  const std::uint8_t plan = r.Byte();
  const std::uint8_t cancel = r.Byte();
  vtkSmartPointer<vtkDataObject> input = MakeInput(r, data + HeaderSize, size - HeaderSize);
  // The chain: any of Normals, AreaElements, Eigenvectors (bits 4-6), then filter plan % 9.
  std::vector<FilterPointer> chain;
  for (int stage = 0; stage < 3; ++stage)
  {
    if (plan & (16 << stage))
    {
      chain.push_back(MakeFilter(stage, r));
    }
  }
  chain.push_back(MakeFilter((plan & 15) % 9, r));

  Counter counter;
  counter.AbortAt = (cancel & 128) ? cancel % 32 : -1;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetCallback(OnError);
  onError->SetClientData(&counter);
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetCallback(OnProgress);
  onProgress->SetClientData(&counter);
  for (std::size_t s = 0; s < chain.size(); ++s)
  {
    chain[s]->AddObserver(vtkCommand::ErrorEvent, onError);
    chain[s]->AddObserver(vtkCommand::ProgressEvent, onProgress);
    if (s == 0)
    {
      chain[s]->SetInputData(input);
    }
    else
    {
      chain[s]->SetInputConnection(chain[s - 1]->GetOutputPort());
    }
  }
  vtkLaplaceBeltramiFilter* last = chain.back();
  last->Update();
  // Port 0 of every filter is a vtkPolyData (port 1: Eigenvectors' spectrum table, Skeleton's
  // curve).
  for (const auto& stage : chain)
  {
    RequirePolyData(stage->GetOutputDataObject(0));
  }
  for (int port = 1; port < last->GetNumberOfOutputPorts(); ++port)
  {
    Require(last->GetOutputDataObject(port) != nullptr);
  }

  // Passed through: a run that ended without an error or a cancel keeps the input point arrays.
  auto* source = vtkDataSet::SafeDownCast(input);
  auto* output = vtkDataSet::SafeDownCast(last->GetOutputDataObject(0));
  bool cancelled = false;
  for (const auto& stage : chain)
  {
    cancelled = cancelled || stage->GetAbortExecute();
  }
  if (source && output && counter.Errors == 0 && !cancelled && output->GetNumberOfPoints() > 0)
  {
    vtkPointData* in = source->GetPointData();
    for (int a = 0; a < in->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* array = in->GetAbstractArray(a);
      const char* name = array->GetName();
      // The Eigenvector_NNN family is replaced as a whole by Eigenvectors (README).
      if (name && *name && array->GetNumberOfTuples() == source->GetNumberOfPoints() &&
        std::strncmp(name, "Eigenvector_", 12) != 0)
      {
        Require(output->GetPointData()->GetAbstractArray(name) != nullptr);
      }
    }
  }
  return 0;
}
