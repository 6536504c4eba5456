// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiStages.h"

#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiGeometry.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiSchedule.h"
#include "vtkLaplaceBeltramiSharedCloud.h"

#include "lboBoundary.h"
#include "lboMemory.h"

#include "vtkAlgorithm.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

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
  const int method = self->GetAreaMethodInUse();
  options.Method = method == vtkLaplaceBeltramiAlgorithm::PBMH ? lbo::AreaMethod::PBMH
    : method == vtkLaplaceBeltramiAlgorithm::BSW               ? lbo::AreaMethod::BSW
    : method == vtkLaplaceBeltramiAlgorithm::Geodesic          ? lbo::AreaMethod::Geodesic
    : method == vtkLaplaceBeltramiAlgorithm::Adaptive          ? lbo::AreaMethod::Adaptive
                                                               : lbo::AreaMethod::AVD;
  options.Radius = self->GetRadiusInUse();
  options.RadiusFactor = self->GetRadiusFactorInUse();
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
    // On the structures shared along a chain the cells are taken from a filter upstream, or
    // computed with their couplings and shared (vtkLaplaceBeltramiSharedCloud.h).
    const bool shared = pass == 0 && SharesCloud(input, g);
    if (!shared || !TakeSharedCells(input, g, options, cells))
    {
      lbo::CellOptions computed = options;
      computed.Couplings = couplings || shared;
      auto full = std::make_shared<lbo::Cells>(g.Cloud->ComputeCells(g.Normals, computed));
      if (self->GetAbortExecute())
      {
        return {};
      }
      if (shared)
      {
        ShareCells(input, g, computed, full);
        cells.Area = full->Area;
        cells.Boundary = full->Boundary;
        if (couplings)
        {
          cells.Offsets = full->Offsets;
          cells.Neighbor = full->Neighbor;
          cells.Coupling = full->Coupling;
        }
      }
      else
      {
        cells = std::move(*full);
      }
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
    // The structures a filter upstream left are not changed: this filter detaches on its own.
    if (!OwnCloud(self, g))
    {
      return {}; // cancelled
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
  Geometry& g, lbo::SparseMatrix& stiffness, bool boundary)
{
  std::string why;
  std::vector<double> given;
  bool haveArea = GetAreaElement(input, given, why);
  bool haveCells = false;
  lbo::Cells cells;
  const bool finiteVolume =
    self->GetOperatorTypeInUse() == vtkLaplaceBeltramiOperatorAlgorithm::FiniteVolume;
  if (finiteVolume || boundary)
  {
    const std::string failure = ComputeCells(self, input, g, finiteVolume, cells);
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
  if (self->GetOperatorTypeInUse() == vtkLaplaceBeltramiOperatorAlgorithm::FiniteVolume)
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
  if (self->GetOperatorTypeInUse() == vtkLaplaceBeltramiOperatorAlgorithm::HeatKernel)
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
  const bool dirichlet =
    self->GetBoundaryCondition() == vtkLaplaceBeltramiSpectralAlgorithm::Dirichlet;
  const std::string failure = BuildOperator(self, input, g, stiffness, dirichlet);
  if (!failure.empty() || self->GetAbortExecute())
  {
    return failure;
  }
  // Dirichlet: the eigenpairs live on the points off the boundary (the rest are 0).
  const lbo::Index n = dirichlet ? static_cast<lbo::Index>(lbo::FreeRows(g.Boundary).size())
                                 : g.Size();
  if (n == 0)
  {
    return "every point is a boundary point (BoundaryPoints), so the Dirichlet boundary "
           "condition leaves nothing to solve for; use BoundaryCondition Neumann";
  }
  if (dirichlet)
  {
    const lbo::Index closed = lbo::ComponentsWithoutBoundary(stiffness, g.Boundary);
    if (closed > 0)
    {
      vtkWarningWithObjectMacro(self,
        << closed << (closed == 1 ? " connected component has" : " connected components have")
        << " no boundary points, so the Dirichlet boundary condition does not hold it anywhere: "
           "each keeps a zero eigenvalue (its constant mode), as with Neumann.");
    }
  }
  lbo::EigenOptions options;
  options.NumberOfEigenpairs = numberOfEigenpairs;
  options.Eigensolver = solver;
  // The fill-reducing ordering of the factorizations from the points (lboOrdering.h).
  options.Coordinates = &g.Cloud->GetPoints();
  if (options.NumberOfEigenpairs > n)
  {
    vtkWarningWithObjectMacro(self,
      "Asked for " << numberOfEigenpairs << " " << countName << " of " << n
                   << (dirichlet                ? " points off the boundary"
                          : n < g.InputSize() ? " distinct points"
                                              : " points")
                   << "; computing " << n << ".");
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
  options.Dirichlet = dirichlet ? &g.Boundary : nullptr;
  options.Schedule = MakeSchedule(self);
  // Spectrum slicing: the slice and the pairs found so far beside the progress bar.
  options.SliceStarted = [self, &options](lbo::Index slice, lbo::Index accepted)
  {
    const std::string text = "eigensolve (" + std::to_string(options.NumberOfEigenpairs) +
      " pairs): slice " + std::to_string(slice + 1) + ", " + std::to_string(accepted) + " found";
    self->SetProgressText(text.c_str());
  };
  spectrum = lbo::SmallestEigenpairs(
    stiffness, Eigen::Map<const Eigen::VectorXd>(g.Area.data(), g.Size()), options);
  if (!spectrum.Outcome.Ok)
  {
    return spectrum.Outcome.Message + "; ask for fewer " + countName;
  }
  return {};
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
}
