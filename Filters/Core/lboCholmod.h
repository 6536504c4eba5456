// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboCholmod.h
 * @brief CHOLMOD's factorizations (through Eigen's wrappers) with the core's fill-reducing
 * ordering and block solves that keep their arrays. Internal to the core: only its .cxx files
 * include it, in builds with CHOLMOD (LBO_HAVE_CHOLMOD).
 *
 * The analysis orders the matrix by the nested dissection of its rows' points (lboOrdering.h)
 * when OrderingType says so and the points are given; CHOLMOD's CAMD then orders the rows within
 * every part of the dissection by minimum degree, keeping the parts' order, and the permutation
 * goes to CHOLMOD as its only method (CHOLMOD_GIVEN; CHOLMOD still postorders its elimination
 * tree). Otherwise CHOLMOD chooses (AMD, then METIS when AMD fills much). Only the lower
 * triangle is read.
 *
 * The first analysis points SuiteSparse's allocator at malloc/calloc/realloc followed by
 * AdviseHugePages (lboMemory.h), so the factor's values and the supernodal workspace lie on huge
 * pages: their first touch and the solves' scans of the factor are then far cheaper.
 */
#ifndef lboCholmod_h
#define lboCholmod_h

#include "lboOrdering.h"

#include <Eigen/CholmodSupport>

#include <new>

namespace lbo
{
/// The symbolic factor of the lower triangle of m for `common`, ordered as the file comment
/// says; nullptr when CHOLMOD fails (out of memory). Fills stats.Ordering, AnalysisSeconds,
/// FactorEntries and FactorFlops.
cholmod_factor* AnalyzeOrdered(const SparseMatrix& m, OrderingType ordering,
  const Points* coordinates, cholmod_common& common, FactorizationStatistics& stats);

/// A CHOLMOD factorization (Base: Eigen's CholmodSupernodalLLT or CholmodSimplicialLDLT, lower
/// triangle) analysed by AnalyzeOrdered. Its block solves keep their arrays: cholmod_solve2
/// reuses the solution and its two work arrays from one call to the next, where Eigen's solve()
/// allocates three n x b arrays and frees them on every call. For the simplicial LDL^T (no
/// pivoting; it factorizes indefinite matrices unless a pivot is exactly zero) it also gives the
/// inertia: the signs of D, the first entry of each column of the factor.
template <class Base>
class CholmodFactor : public Base
{
public:
  /// The ordering of the next analysis, and the points of the matrix's rows (not owned; they
  /// must outlive the analysis; nullptr: CHOLMOD's own ordering).
  OrderingType Ordering = OrderingType::Automatic;
  const Points* Coordinates = nullptr;

  CholmodFactor() = default;
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;
  ~CholmodFactor()
  {
    cholmod_free_dense(&this->X, &this->cholmod());
    cholmod_free_dense(&this->Y, &this->cholmod());
    cholmod_free_dense(&this->E, &this->cholmod());
  }

  /// Replaces Eigen's analysis (which leaves the ordering to CHOLMOD).
  void analyzePattern(const SparseMatrix& m)
  {
    if (this->m_cholmodFactor)
    {
      cholmod_free_factor(&this->m_cholmodFactor, &this->cholmod());
    }
    this->m_cholmodFactor =
      AnalyzeOrdered(m, this->Ordering, this->Coordinates, this->cholmod(), this->Statistics);
    this->m_isInitialized = true;
    this->m_analysisIsOk = this->m_cholmodFactor != nullptr;
    this->m_factorizationIsOk = false;
    this->m_info = this->m_analysisIsOk ? Eigen::Success : Eigen::NumericalIssue;
  }

  /// Analysis and numeric factorization (info() says whether they succeeded).
  void compute(const SparseMatrix& m)
  {
    this->analyzePattern(m);
    if (this->m_analysisIsOk)
    {
      this->Base::factorize(m);
    }
  }

  void SolveInto(const Eigen::MatrixXd& in, Eigen::MatrixXd& out)
  {
    cholmod_dense b{};
    b.nrow = static_cast<size_t>(in.rows());
    b.ncol = static_cast<size_t>(in.cols());
    b.nzmax = b.nrow * b.ncol;
    b.d = b.nrow;
    b.x = const_cast<double*>(in.data()); // read only
    b.xtype = CHOLMOD_REAL;
    b.dtype = CHOLMOD_DOUBLE;
    if (!cholmod_solve2(CHOLMOD_A, this->m_cholmodFactor, &b, nullptr, &this->X, nullptr,
          &this->Y, &this->E, &this->cholmod()))
    {
      throw std::bad_alloc(); // CHOLMOD fails a solve only when it cannot allocate
    }
    out = Eigen::Map<const Eigen::MatrixXd>(
      static_cast<const double*>(this->X->x), in.rows(), in.cols());
  }

  /// The number of negative entries of D (simplicial LDL^T only; -1 for any other factor).
  Index Negatives() const
  {
    const cholmod_factor* f = this->m_cholmodFactor;
    if (!f || f->is_super || f->is_ll || f->xtype != CHOLMOD_REAL)
    {
      return -1;
    }
    const auto* p = static_cast<const SparseMatrix::StorageIndex*>(f->p);
    const auto* x = static_cast<const double*>(f->x);
    Index count = 0;
    for (size_t j = 0; j < f->n; ++j)
    {
      count += x[p[j]] < 0.0 ? 1 : 0;
    }
    return count;
  }

  /// The last analysis (its FactorizationSeconds is left to the caller).
  FactorizationStatistics Statistics;

private:
  cholmod_dense* X = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
};

using CholmodLLT = CholmodFactor<Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower>>;
using CholmodLDLT = CholmodFactor<Eigen::CholmodSimplicialLDLT<SparseMatrix, Eigen::Lower>>;
}

#endif
