// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiSchedule.h
 * @brief The vtkSMPTools schedule the LaplaceBeltrami filters hand to the core (header only, so
 * that the benchmark runs the per-point stages exactly as the filters do).
 *
 * The core's per-point kernels run with vtkSMPTools::For in blocks of 1024 points. Before each
 * block a thread polls the filter's AbortExecute flag (atomic); once it is set every thread stops.
 * (vtkSMPTools::GetSingleThread() is not used: VTK 9.2's STDThread backend crashes in it when For
 * runs a short range inline.)
 *
 * Threads: this ParaView's default SMP backend is Sequential, one thread. Unless the user chose a
 * backend (the environment variable VTK_SMP_BACKEND_IN_USE, or vtkSMPTools::SetBackend() with
 * anything but Sequential), the loops run with the STDThread backend, on all cores or on the
 * number of threads set with vtkSMPTools::Initialize(n). Results do not depend on the backend or
 * the thread count, bit for bit: every index writes only its own slot (checked by
 * TestLaplaceBeltramiDeterminism).
 */
#ifndef vtkLaplaceBeltramiSchedule_h
#define vtkLaplaceBeltramiSchedule_h

#include "lboCommon.h"

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"
#include "vtkWeakPointer.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace vtkLaplaceBeltramiInternals
{
/// Whether the schedule switches to the STDThread backend (see the file comment).
inline bool UseThreadBackend()
{
  return std::getenv("VTK_SMP_BACKEND_IN_USE") == nullptr &&
    std::strcmp(vtkSMPTools::GetBackend(), "Sequential") == 0;
}

/// The schedule; `polled()` gives the filter (may be null) polled for abort before each block.
template <class Polled>
lbo::ParallelFor MakeScheduleOf(Polled polled)
{
  return [polled](lbo::Index n, const lbo::RangeFunction& kernel) {
    constexpr lbo::Index block = 1024;
    std::atomic<bool> aborted(false);
    const auto loop = [&]() {
      vtkSMPTools::For(0, n, block, [&](vtkIdType begin, vtkIdType end) {
        for (vtkIdType b = begin; b < end; b += block)
        {
          vtkAlgorithm* self = aborted ? nullptr : polled();
          if (aborted || (self && self->GetAbortExecute()))
          {
            aborted = true;
            return;
          }
          kernel(b, std::min<vtkIdType>(end, b + block));
        }
      });
    };
    if (UseThreadBackend())
    {
      // The current settings with the backend changed: a thread count set with
      // vtkSMPTools::Initialize(n) is kept (Config("STDThread") alone would reset it to all cores).
      vtkSMPTools::Config config(vtk::detail::smp::vtkSMPToolsAPI::GetInstance());
      config.Backend = "STDThread";
      vtkSMPTools::LocalScope(config, loop);
    }
    else
    {
      loop();
    }
    return !aborted;
  };
}

/// The schedule; `self` (may be null) is polled for abort.
inline lbo::ParallelFor MakeSchedule(vtkAlgorithm* self)
{
  return MakeScheduleOf([self]() { return self; });
}

/// The schedule of neighbour structures that filters along a chain share
/// (vtkLaplaceBeltramiSharedCloud.h): it polls the filter `owner` holds at the time, the one
/// working on them (none once that filter is deleted).
inline lbo::ParallelFor MakeSchedule(std::shared_ptr<vtkWeakPointer<vtkAlgorithm>> owner)
{
  return MakeScheduleOf([owner]() { return owner->GetPointer(); });
}
}

#endif
