// SPDX-License-Identifier: BSD-3-Clause
// Compiled in builds with CHOLMOD only (the file is empty otherwise).
#ifdef LBO_HAVE_CHOLMOD
#include "lboCholmod.h"
#include "lboMemory.h"

#include <chrono>
#include <cstdlib>
#include <mutex>

namespace lbo
{
namespace
{
#ifdef LBO_HAVE_SUITESPARSE_CONFIG
#define LBO_HUGE_PAGES
void* HugeMalloc(std::size_t size)
{
  void* p = std::malloc(size);
  AdviseHugePages(p, size);
  return p;
}

void* HugeCalloc(std::size_t count, std::size_t size)
{
  void* p = std::calloc(count, size);
  AdviseHugePages(p, count * size);
  return p;
}

void* HugeRealloc(void* block, std::size_t size)
{
  void* p = std::realloc(block, size);
  AdviseHugePages(p, size);
  return p;
}
#endif

// CHOLMOD's large arrays (the factor's values, hundreds of MB at 1M rows, and the supernodal
// workspace) on huge pages: with 4 KiB pages the factorization spends a fifth of its time in
// page faults on first touch, and the solves miss the TLB on every supernode. SuiteSparse's
// allocator hooks are process-wide; these keep malloc/free semantics (a block from them is
// freed by free(), and a block from plain malloc is resized by realloc), so any other user of
// SuiteSparse in the process is unaffected.
void UseHugePages()
{
#ifdef LBO_HUGE_PAGES
  static std::once_flag once;
  std::call_once(once,
    []
    {
      SuiteSparse_config.malloc_func = HugeMalloc;
      SuiteSparse_config.calloc_func = HugeCalloc;
      SuiteSparse_config.realloc_func = HugeRealloc;
    });
#endif
}
}

cholmod_factor* AnalyzeOrdered(const SparseMatrix& m, OrderingType ordering,
  const Points* coordinates, cholmod_common& common, FactorizationStatistics& stats)
{
  UseHugePages();
  const auto t0 = std::chrono::steady_clock::now();
  const Index n = m.rows();
  cholmod_sparse a = Eigen::viewAsCholmod(m.selfadjointView<Eigen::Lower>());
  std::vector<int> perm;
  const bool wanted = ordering == OrderingType::Coordinates ||
    (ordering == OrderingType::Automatic && n >= CoordinateOrderingFrom);
  if (wanted && coordinates && coordinates->cols() == n)
  {
    Dissection d = CoordinateDissection(*coordinates, m);
    perm.swap(d.Permutation);
    // Minimum degree within every part, the parts in their order.
    if (IsPermutation(perm, n) &&
      !cholmod_camd(&a, nullptr, 0, d.Part.data(), perm.data(), &common))
    {
      perm.clear();
    }
  }
  cholmod_factor* f = nullptr;
  if (IsPermutation(perm, n))
  {
    // The given permutation as the only method, then CHOLMOD's settings as they were.
    const int methods = common.nmethods;
    const int method0 = common.method[0].ordering;
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_GIVEN;
    f = cholmod_analyze_p(&a, perm.data(), nullptr, 0, &common);
    common.nmethods = methods;
    common.method[0].ordering = method0;
    stats.Ordering = OrderingType::Coordinates;
  }
  else
  {
    f = cholmod_analyze(&a, &common);
    stats.Ordering = OrderingType::Cholmod;
  }
  stats.FactorEntries = f ? common.lnz : 0.0;
  stats.FactorFlops = f ? common.fl : 0.0;
  stats.AnalysisSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return f;
}
}
#endif
