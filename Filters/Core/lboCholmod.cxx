// SPDX-License-Identifier: BSD-3-Clause
// Compiled in builds with CHOLMOD only (the file is empty otherwise).
#ifdef LBO_HAVE_CHOLMOD
#include "lboCholmod.h"

#include <chrono>

namespace lbo
{
cholmod_factor* AnalyzeOrdered(const SparseMatrix& m, OrderingType ordering,
  const Points* coordinates, cholmod_common& common, FactorizationStatistics& stats)
{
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
