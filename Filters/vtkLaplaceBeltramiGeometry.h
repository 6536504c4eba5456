// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiGeometry.h
 * @brief The geometry a LaplaceBeltrami filter works on (private, not wrapped): the input's
 * distinct points and their neighbour structures, prepared once per request (or handed over by a
 * distributed run), with the warnings about merged and detached points.
 */
#ifndef vtkLaplaceBeltramiGeometry_h
#define vtkLaplaceBeltramiGeometry_h

#include "lboCloud.h"
#include "lboMerge.h"

#include "vtkWeakPointer.h"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPointSet;

namespace vtkLaplaceBeltramiInternals
{
/// What the stages of a filter share: the points, their neighbour structures, and the normals and
/// area elements, taken from the input or computed.
///
/// The core works on the distinct points of the input (lboMerge.h: coincident points merged,
/// isolated outliers and degenerate points detached), centred on the middle of their bounding box
/// so that large coordinate offsets cost no precision. Normals, Area and Boundary hold one value
/// per distinct point; the Map gives every input point its distinct point and its area share.
struct Geometry
{
  lbo::Points InputPoints; ///< every input point, minus Center
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  /// Shared with the filters downstream on the same points (vtkLaplaceBeltramiSharedCloud.h).
  std::shared_ptr<lbo::MergedCloud> Merged;
  const lbo::Cloud* Cloud = nullptr; ///< the distinct points' neighbour structures (in Merged)
  /// The filter that Merged's loops poll for abort: the one working on it now.
  std::shared_ptr<vtkWeakPointer<vtkAlgorithm>> Owner;
  lbo::Normals Normals;
  bool NormalsComputed = false;
  std::vector<double> Area;
  bool AreaComputed = false;
  std::vector<unsigned char> Boundary; ///< set when the cells were computed
  double KernelWidth = 0.0;            ///< set when a heat kernel was assembled

  const lbo::PointMap& Map() const { return this->Merged->GetMap(); }
  /// The number of distinct points.
  lbo::Index Size() const { return this->Cloud->Size(); }
  /// The number of input points.
  lbo::Index InputSize() const { return this->InputPoints.cols(); }
};

/// Checks the input (at least 4 points, finite coordinates at a scale double can carry, memory
/// for the neighbour structures, at least 4 distinct points, not all on one line), merges
/// coincident points and detaches isolated outliers and off-surface background points (a warning
/// says how many), and builds the cloud with k-NN graph of `numberOfNeighbors` (a warning when it
/// exceeds the other points, and one when a tenth or more of the points look like a curve or a
/// volume rather than a surface, lboDimension.h).
/// The neighbour structures are taken from a filter upstream on the same, unchanged points with
/// the same `numberOfNeighbors` when it left them (vtkLaplaceBeltramiSharedCloud.h), else built
/// and left for the filters downstream; the checks and warnings are the same either way.
/// Returns an empty string on success, else what is wrong and what to do, for the caller's error
/// message.
std::string PrepareCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g);

/// Set while a distributed run prepares a rank's piece or runs a filter on it
/// (Filters/Parallel/vtkLaplaceBeltramiMPI.h). With Depth > 0 the nested RequestData does not distribute
/// again, the Operator's smoothing takes MedianSpacing (the whole cloud's, when positive),
/// PrepareCloud gives no merge warnings (they would count the piece's points, ghosts
/// included: the distributed run gives them once, for the whole cloud, by WarnCoincident and
/// WarnDetached), and GetPoints centres the points on Center, the whole cloud's per-axis median
/// (the serial run's centre) instead of the piece's own, so that a piece's coordinates are those
/// of the serial run, bit for bit.
struct PieceRun
{
  int Depth = 0;
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  double MedianSpacing = 0.0;
};
extern thread_local PieceRun InPiece;

/// The warning that `count` of `n` points coincide with another, the first being point `first`.
void WarnCoincident(vtkAlgorithm* self, long long count, long long n, long long first);
/// The warning that `count` of `n` points are left out of the operator, the first being point
/// `first`, for the reason `why` (a predicate: "are isolated outliers (...)").
void WarnDetached(
  vtkAlgorithm* self, long long count, long long n, const std::string& why, long long first);

/// While it lives, the next StartRequest on `input` with `numberOfNeighbors` takes `prepared`
/// (moved out, so it happens once) instead of running PrepareCloud again: a distributed run builds
/// a piece's neighbour structures once, for the piece's normals and for the filter's own run on
/// the same piece (Filters/Parallel/vtkLaplaceBeltramiMPI.cxx). `prepared` must come from PrepareCloud on
/// the same points.
class PreparedCloud
{
public:
  PreparedCloud(vtkPointSet* input, int numberOfNeighbors, Geometry& prepared);
  ~PreparedCloud();
  PreparedCloud(const PreparedCloud&) = delete;
  PreparedCloud& operator=(const PreparedCloud&) = delete;
};

/// The start of a filter's work on a cloud (after its settings were checked): PrepareCloud and
/// CheckScaledSettings, with the abort checks before and after them. Returns true to go on; otherwise `status` is what RequestData returns (1 when
/// cancelled; 0 after one error "<what>: <why>.").
bool StartRequest(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, const char* what,
  Geometry& g, int& status);
}

#endif
