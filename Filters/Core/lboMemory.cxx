// SPDX-License-Identifier: BSD-3-Clause
#include "lboMemory.h"

#include "lboBlockEigensolver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <unistd.h>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace lbo
{
double HeatKernelEntriesPerRow(double t, double support, double h, Index n)
{
  const double disk = h > 0.0 ? 4.0 * M_PI * support * t / (h * h) : static_cast<double>(n);
  return std::min(static_cast<double>(n), 1.0 + disk);
}

namespace
{
#ifdef __linux__
// madvise(advice) on the whole pages of `page` bytes (a power of two) inside [block, block +
// bytes); advice only, its result ignored.
void AdvisePages(void* block, std::size_t bytes, std::uintptr_t page, int advice)
{
  if (!block)
  {
    return;
  }
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t begin = (first + page - 1) & ~(page - 1);
  const std::uintptr_t end = (first + bytes) & ~(page - 1);
  if (end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, advice);
  }
}
#endif
}

void AdviseHugePages(void* block, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  if (bytes >= 2 * huge)
  {
    AdvisePages(block, bytes, huge, MADV_HUGEPAGE);
  }
#else
  (void)block;
  (void)bytes;
#endif
}

void ReleasePages(void* block, std::size_t bytes)
{
#ifdef __linux__
  AdvisePages(block, bytes, 4096, MADV_DONTNEED);
#else
  (void)block;
  (void)bytes;
#endif
}

MemoryEstimate EstimateCloudMemory(Index n, Index k)
{
  MemoryEstimate m;
  m.Vectors = (16.0 * static_cast<double>(k) + 240.0) * static_cast<double>(n);
  return m;
}

MemoryEstimate EstimateOperatorMemory(Index n, double entriesPerRow)
{
  MemoryEstimate m;
  m.Operator = 48.0 * static_cast<double>(n) * entriesPerRow;
  return m;
}

MemoryEstimate EstimateEigenMemory(Index n, Index nev, double entriesPerRow, Index outputPoints,
  EigensolverType solver, Index pairsPerSlice)
{
  const double nd = static_cast<double>(n);
  MemoryEstimate m = EstimateOperatorMemory(n, entriesPerRow);
  if (n <= 400 || nev >= n / 2)
  {
    m.Factorization = 3.0 * 8.0 * nd * nd;
  }
  else
  {
    m.Factorization = 10.0 * 0.6 * entriesPerRow * nd * std::log2(nd);
    const Index block = 8;
    const Index per = solver == EigensolverType::Block ? SlicePairs(pairsPerSlice, nev) : 0;
    if (per > 0)
    {
      // Spectrum slicing: one slice's basis, its locked copy of earlier pairs and its Ritz
      // vectors (at most 2 per and per columns), and one array of the accepted pairs (nev + per
      // columns) that becomes the result in place; a second factor (LDL^T) beside the first.
      m.Factorization *= 2.0;
      const Index ncv = std::min(BlockBasis(0, per, block), n - block) + 2 * block + 3 * per;
      m.Basis = 8.0 * nd * static_cast<double>(ncv);
      m.Vectors = 8.0 * (static_cast<double>(nev + per) * nd +
                          static_cast<double>(nev) * static_cast<double>(outputPoints));
      return m;
    }
    const Index ncv = solver == EigensolverType::Block
      ? std::min(BlockBasis(0, nev, block), n - block) + 2 * block
      : std::min(n, std::max<Index>(2 * nev + 1, nev + 20));
    m.Basis = 8.0 * nd * static_cast<double>(ncv);
  }
  m.Vectors = 8.0 * static_cast<double>(nev) * (2.0 * nd + static_cast<double>(outputPoints));
  return m;
}

double PhysicalMemory()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long size = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && size > 0)
  {
    return static_cast<double>(pages) * static_cast<double>(size);
  }
#endif
  return 0.0;
}

std::string FormatBytes(double bytes)
{
  const char* units[] = { "bytes", "kB", "MB", "GB", "TB", "PB" };
  int u = 0;
  while (bytes >= 1000.0 && u < 5)
  {
    bytes /= 1000.0;
    ++u;
  }
  char text[32];
  std::snprintf(text, sizeof(text), bytes < 10.0 && u > 0 ? "%.1f %s" : "%.0f %s", bytes, units[u]);
  return text;
}
}
