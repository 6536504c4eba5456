// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboCommon.h
 * @brief Types shared by the VTK-free numerical core of LaplaceBeltrami.
 *
 * The core works on points stored column-wise in a 3xN Eigen matrix. Every per-point kernel is
 * written as a serial loop over a range [begin, end) of point indices and is handed to a
 * ParallelFor, so the caller decides how ranges are scheduled (the VTK filters use vtkSMPTools,
 * the core tests run serially). A kernel writes only the slots of its own range, so the result is
 * the same for any schedule and any thread count.
 */
#ifndef lboCommon_h
#define lboCommon_h

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <string>

namespace lbo
{
using Index = std::ptrdiff_t;
using Points = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Normals = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// A serial kernel over point indices [begin, end).
using RangeFunction = std::function<void(Index begin, Index end)>;
/// Runs a RangeFunction over [0, n), split into ranges in any way, possibly concurrently.
/// It returns false when the work was cancelled before it completed.
using ParallelFor = std::function<bool(Index n, const RangeFunction& kernel)>;

/// The default schedule: one range, on the calling thread.
inline bool SerialFor(Index n, const RangeFunction& kernel)
{
  kernel(0, n);
  return true;
}

/// What a core step reports: success, or a sentence that says what went wrong.
struct Status
{
  bool Ok = true;
  std::string Message;

  static Status Success() { return {}; }
  static Status Failure(std::string message) { return { false, std::move(message) }; }
};
}

#endif
