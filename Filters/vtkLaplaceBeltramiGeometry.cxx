// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiGeometry.h"

#include "vtkLaplaceBeltramiChecks.h"
#include "vtkLaplaceBeltramiArrays.h"
#include "vtkLaplaceBeltramiSchedule.h"
#include "vtkLaplaceBeltramiSharedCloud.h"

#include "lboDimension.h"
#include "lboMemory.h"

#include "vtkAlgorithm.h"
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
namespace
{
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

namespace
{
// The memory check, the points and their scale, and the merged cloud: the part of PrepareCloud a
// shared cloud saves. Returns an empty string on success (or when cancelled).
std::string BuildCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g)
{
  const vtkIdType n = input->GetNumberOfPoints();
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
  g.Owner = std::make_shared<vtkWeakPointer<vtkAlgorithm>>(self);
  g.Merged =
    std::make_shared<lbo::MergedCloud>(g.InputPoints, numberOfNeighbors, MakeSchedule(g.Owner));
  g.Cloud = &g.Merged->GetCloud();
  return {};
}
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
  const bool taken = TakeSharedCloud(self, input, numberOfNeighbors, g);
  if (!taken)
  {
    const std::string failure = BuildCloud(self, input, numberOfNeighbors, g);
    if (!failure.empty() || self->GetAbortExecute())
    {
      return failure;
    }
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
  if (!taken && !self->GetAbortExecute())
  {
    ShareCloud(input, numberOfNeighbors, g);
  }
  return {};
}
}
