// SPDX-License-Identifier: BSD-3-Clause
#include "lboEigensolver.h"

#include "lboBlockEigensolver.h"
#include "lboShiftInvert.h"
#include "lboBoundary.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>
#ifdef LBO_HAVE_CHOLMOD
#include "lboCholmod.h"
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>
#include <exception>
#include <new>
#include <sstream>
#include <vector>

namespace lbo
{
namespace
{
constexpr Index DenseLimit = 400;
constexpr Index AutomaticSlicingAbove = 500;
constexpr Index AutomaticPairsPerSlice = 250;

// Thrown by the shift-invert operation when EigenOptions::Abort asks to stop.
struct Cancelled
{
};

// M - sigma I.
SparseMatrix Shifted(const SparseMatrix& m, double sigma)
{
  SparseMatrix shifted = m;
  for (Index i = 0; i < shifted.rows(); ++i)
  {
    shifted.coeffRef(i, i) -= sigma;
  }
  return shifted;
}

// The ordering of EigenOptions for CHOLMOD's factorizations (Eigen's keep their own AMD), and
// what their last analysis reported.
template <class Factorization>
void SetOrdering(Factorization&, const EigenOptions&)
{
}

template <class Factorization>
FactorizationStatistics Analysis(const Factorization&)
{
  return {};
}

#ifdef LBO_HAVE_CHOLMOD
template <class Base>
void SetOrdering(CholmodFactor<Base>& f, const EigenOptions& options)
{
  f.Ordering = options.Ordering;
  f.Coordinates = options.Coordinates;
}

template <class Base>
FactorizationStatistics Analysis(const CholmodFactor<Base>& f)
{
  return f.Statistics;
}
#endif

// y = (M - sigma I)^-1 x, the operation Spectra's shift-invert mode needs, with a sparse
// Cholesky factorization of M - sigma I (positive definite for sigma below the spectrum).
template <class Factorization>
class ShiftInvert
{
public:
  using Scalar = double;

  ShiftInvert(const SparseMatrix& m, const EigenOptions& options)
    : Matrix(m)
    , Abort(options.Abort)
  {
    SetOrdering(this->Solver, options);
  }
  FactorizationStatistics AnalysisStatistics() const { return Analysis(this->Solver); }
  Index rows() const { return this->Matrix.rows(); }
  Index cols() const { return this->Matrix.cols(); }
  void set_shift(double sigma) { this->Solver.compute(Shifted(this->Matrix, sigma)); }
  bool Ok() const { return this->Solver.info() == Eigen::Success; }
  void perform_op(const double* in, double* out) const
  {
    if (this->Abort && this->Abort())
    {
      throw Cancelled(); // Spectra cannot be stopped otherwise; caught in ShiftInvertLanczos
    }
    Eigen::Map<const Eigen::VectorXd> x(in, this->rows());
    Eigen::Map<Eigen::VectorXd> y(out, this->rows());
    y = this->Solver.solve(x);
  }

private:
  const SparseMatrix& Matrix;
  const std::function<bool()>& Abort;
  Factorization Solver;
};

// Lanczos in shift-invert mode around sigma: the nev eigenpairs of m nearest sigma.
template <class Factorization>
Status ShiftInvertLanczos(const SparseMatrix& m, double sigma, const EigenOptions& options,
  Eigen::VectorXd& values, Eigen::MatrixXd& vectors, EigenStatistics& stats)
{
  const Index n = m.rows();
  const Index nev = options.NumberOfEigenpairs;
  auto t0 = std::chrono::steady_clock::now();
  ShiftInvert<Factorization> op(m, options);
  // 2 nev + 1 Lanczos vectors: fewer restart more often, more cost more orthogonalisation (at
  // 128k points and 36 pairs, 1.5 nev, 2 nev and 3 nev took 138, 132 and 157 solves).
  const Index ncv = std::min(n, std::max<Index>(2 * nev + 1, nev + 20));
  Spectra::SymEigsShiftSolver<ShiftInvert<Factorization>> solver(op, nev, ncv, sigma);
  if (!op.Ok())
  {
    return Status::Failure("the factorization of the shifted operator failed (is the stiffness "
                           "matrix symmetric and the mass positive?)");
  }
  auto t1 = std::chrono::steady_clock::now();
  Index converged = 0;
  try
  {
    solver.init();
    converged = solver.compute(Spectra::SortRule::LargestMagn, options.MaxIterations,
      options.Tolerance, Spectra::SortRule::SmallestAlge);
  }
  catch (const Cancelled&)
  {
    return Status::Failure("cancelled");
  }
  if (solver.info() != Spectra::CompInfo::Successful)
  {
    std::ostringstream msg;
    msg << "the eigensolver converged on " << converged << " of " << nev << " eigenpairs in "
        << solver.num_iterations() << " restarts (limit " << options.MaxIterations << ")";
    return Status::Failure(msg.str());
  }
  values = solver.eigenvalues();
  vectors = solver.eigenvectors();
  stats.FactorizationSeconds = std::chrono::duration<double>(t1 - t0).count();
  shiftinvert::Record(op.AnalysisStatistics(), stats);
  stats.IterationSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  stats.Operations = solver.num_operations();
  stats.Restarts = solver.num_iterations();
  return Status::Success();
}

// The constant mode of every connected component of S's graph, times sqrt(mass) and
// normalized, for the components on which S 1 = 0 (to 1e-10 of S's largest absolute row sum):
// exact null vectors of M = D S D with D = mass^-1/2. Components are numbered by their first
// point.
DisjointBasis ConstantModes(const SparseMatrix& s, const Eigen::VectorXd& sqrtMass)
{
  const Index n = s.rows();
  Index count = 0;
  const std::vector<Index> component = ConnectedComponents(s, count);
  const Eigen::VectorXd rowSums = s * Eigen::VectorXd::Ones(n);
  double largest = 0.0;
  for (Index k = 0; k < s.outerSize(); ++k)
  {
    double sum = 0.0;
    for (SparseMatrix::InnerIterator it(s, k); it; ++it)
    {
      sum += std::abs(it.value());
    }
    largest = std::max(largest, sum);
  }
  std::vector<char> exact(count, 1);
  std::vector<double> norm2(count, 0.0);
  for (Index i = 0; i < n; ++i)
  {
    if (!(std::abs(rowSums[i]) <= 1e-10 * largest))
    {
      exact[component[i]] = 0;
    }
    norm2[component[i]] += sqrtMass[i] * sqrtMass[i];
  }
  std::vector<Index> renumber(count, -1);
  DisjointBasis z;
  for (Index c = 0; c < count; ++c)
  {
    if (exact[c])
    {
      renumber[c] = z.Count++;
    }
  }
  z.Label.resize(n);
  z.Value.resize(n);
  for (Index i = 0; i < n; ++i)
  {
    z.Label[i] = renumber[component[i]];
    z.Value[i] = z.Label[i] >= 0 ? sqrtMass[i] / std::sqrt(norm2[component[i]]) : 0.0;
  }
  return z;
}

// out = f^-1 in for a block of right-hand sides.
template <class Factorization>
void SolveInto(Factorization& f, const Eigen::MatrixXd& in, Eigen::MatrixXd& out)
{
  out = f.solve(in);
}

#ifdef LBO_HAVE_CHOLMOD
template <class Base>
void SolveInto(CholmodFactor<Base>& f, const Eigen::MatrixXd& in, Eigen::MatrixXd& out)
{
  f.SolveInto(in, out);
}

Index Negatives(const CholmodLDLT& f)
{
  return f.Negatives();
}
#endif

// ShiftInverse of the serial path: a factorization of M - sigma I itself (Solver, public for
// spectrum slicing's symbolic analysis once and its inertia).
template <class Factorization>
class MatrixShiftInverse : public ShiftInverse
{
public:
  MatrixShiftInverse(const SparseMatrix& m, const EigenOptions& options)
    : Matrix(m)
  {
    SetOrdering(this->Solver, options);
  }
  Status Factor(double sigma) override
  {
    this->Solver.compute(Shifted(this->Matrix, sigma));
    return this->Solver.info() == Eigen::Success
      ? Status::Success()
      : Status::Failure("the factorization of the shifted operator failed (is the stiffness "
                        "matrix symmetric and the mass positive?)");
  }
  Status Apply(const Eigen::MatrixXd& in, Eigen::MatrixXd& out) override
  {
    SolveInto(this->Solver, in, out);
    return Status::Success();
  }
  FactorizationStatistics Analysis() const override { return lbo::Analysis(this->Solver); }

  const SparseMatrix& Matrix;
  Factorization Solver;
};

// The number of negative entries of D in an LDL^T factorization: by Sylvester's law of inertia,
// the number of eigenvalues below sigma of the factorized M - sigma I.
Index Negatives(const Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>& f)
{
  return (f.vectorD().array() < 0.0).count();
}


// Spectrum slicing: the `want` smallest eigenpairs of m above the deflated z.Count zeros, in
// slices of about `per` pairs (see lboEigensolver.h). Slice 0 is the ordinary shift-invert
// below the spectrum (first, the Cholesky factorization of `Factorization`); every further slice
// factorizes M - sigma I (indefinite) by SimplicialLDLT, whose D gives by Sylvester's law of
// inertia nu(sigma), the number of eigenvalues below sigma, and runs the block solver on
// (M - sigma I)^-1 for the pairs of largest |theta| on the complement of the null modes and of
// every pair already accepted above lowCut. A pair is accepted when its eigenvalue is at or
// above `verified`, the largest shift below which the accepted pairs were counted complete.
// The results include the zero modes: `values` and the columns of `vectors` (z.Count + want)
// start with them.
template <class Factorization, class LDLT>
Status SlicedEigenpairs(const SparseMatrix& m, const PencilRows& rows, double sigma0,
  const DisjointBasis& z, Index want, Index per, const EigenOptions& options,
  Eigen::VectorXd& values, Eigen::MatrixXd& vectors, EigenStatistics& stats)
{
  const Collective serial;
  using Clock = std::chrono::steady_clock;
  const Index n = m.rows();
  const Index total = want + z.Count; // the counts of inertia include the zero modes
  // Room for the wanted pairs and one slice beyond (the last slice's overshoot); a slice put in
  // between after a count that did not match grows it by another slice (a copy, rarely needed).
  Index capacity = std::min(n - z.Count, want + per);
  const Index zeros = z.Count;
  Eigen::MatrixXd accepted(n, zeros + capacity);
  accepted.leftCols(zeros) = z.Dense(zeros);
  std::vector<double> lambda; // of accepted's columns zeros, zeros + 1, ...
  auto progress = [&](double inSlice)
  {
    if (options.Progress)
    {
      const double done = static_cast<double>(lambda.size()) + inSlice * static_cast<double>(per);
      options.Progress(std::min(1.0, done / static_cast<double>(want)));
    }
  };
  {
    if (options.SliceStarted)
    {
      options.SliceStarted(0, 0);
    }
    Eigen::VectorXd v;
    Eigen::MatrixXd x;
    MatrixShiftInverse<Factorization> first(m, options);
    const Status st = shiftinvert::FactorAndSolve(serial, first, rows, sigma0, z, per,
      BlockBasis(options.MaxBasis, per, options.BlockSize), options,
      [&](double f) { progress(f); }, v, x, stats);
    if (!st.Ok)
    {
      return st;
    }
    accepted.middleCols(zeros, per) = x;
    lambda.assign(v.data(), v.data() + per);
  }
  MatrixShiftInverse<LDLT> slicing(m, options);
  LDLT& ldlt = slicing.Solver;
  {
    const auto t0 = Clock::now();
    ldlt.analyzePattern(m);
    stats.FactorizationSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
    shiftinvert::Record(Analysis(ldlt), stats);
  }
  double verified = sigma0; // nu(sigma0) = 0
  double retry = 0.0;
  bool retrying = false;
  const Index maxSlices = 4 * (want / per) + 16;
  for (Index slice = 1;; ++slice)
  {
    if (slice > maxSlices)
    {
      return Status::Failure("spectrum slicing did not complete its counts within " +
        std::to_string(maxSlices) + " slices");
    }
    if (options.Abort && options.Abort())
    {
      return Status::Failure("cancelled");
    }
    if (options.SliceStarted)
    {
      options.SliceStarted(slice, static_cast<Index>(lambda.size()));
    }
    std::vector<double> sorted = lambda;
    std::sort(sorted.begin(), sorted.end());
    const Index count = static_cast<Index>(sorted.size()) + z.Count;
    // Density of eigenvalues (uniform on a surface by Weyl's law) and the half width of a slice.
    const double top = sorted.back();
    const double radius = 0.5 * static_cast<double>(per) * top / static_cast<double>(count);
    double sigma = top + 0.6 * radius;
    bool check = false;
    if (retrying)
    {
      sigma = retry;
    }
    else if (count >= total)
    {
      // Enough pairs: count them at a point between the wanted last one and the next distinct one.
      const double last = sorted[want - 1];
      const auto next = std::upper_bound(
        sorted.begin(), sorted.end(), last + 1e-8 * (std::abs(last) + sorted.front() + 1e-300));
      if (next != sorted.end())
      {
        sigma = 0.5 * (last + *next);
        check = true;
      }
    }
    retrying = false;
    const auto t0 = Clock::now();
    ldlt.factorize(Shifted(m, sigma));
    stats.FactorizationSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
    ++stats.Factorizations;
    if (ldlt.info() != Eigen::Success)
    {
      return Status::Failure("the LDL^T factorization of a shifted operator failed");
    }
    const Index nu = Negatives(ldlt);
    if (nu < 0)
    {
      return Status::Failure("the LDL^T factorization gave no inertia");
    }
    auto below = [&]()
    {
      return z.Count +
        std::count_if(lambda.begin(), lambda.end(), [&](double l) { return l < sigma; });
    };
    if (below() > nu)
    {
      std::ostringstream msg;
      msg << "spectrum slicing found " << below() << " eigenpairs below " << sigma
          << " where the inertia counts " << nu;
      return Status::Failure(msg.str());
    }
    if (check && below() == nu)
    {
      break; // the `total` smallest are all accepted, and nothing below sigma is missing
    }
    // The slice: pairs nearest sigma on the complement of every accepted pair above lowCut.
    const double lowCut = std::min(verified, sigma - 2.0 * radius);
    std::vector<Index> lockedCols;
    for (Index j = 0; j < static_cast<Index>(lambda.size()); ++j)
    {
      if (lambda[j] >= lowCut)
      {
        lockedCols.push_back(j);
      }
    }
    Eigen::MatrixXd locked(n, lockedCols.size());
    for (size_t j = 0; j < lockedCols.size(); ++j)
    {
      locked.col(j) = accepted.col(zeros + lockedCols[j]);
    }
    Eigen::VectorXd found;
    Eigen::MatrixXd vectors;
    const Status st = shiftinvert::Solve(serial, slicing, rows, sigma, z,
      std::min(per, n - z.Count - locked.cols() - 2 * options.BlockSize),
      BlockBasis(options.MaxBasis, per, options.BlockSize), &locked, options,
      [&](double f) { progress(f); }, found, vectors, stats);
    stats.Slices = slice + 1;
    if (!st.Ok)
    {
      return st;
    }
    locked.resize(0, 0);
    double lowestNew = sigma;
    for (Index j = 0; j < found.size(); ++j)
    {
      const double l = found[j];
      if (l < verified)
      {
        continue; // counted complete before: found again only as a numerical echo
      }
      if (static_cast<Index>(lambda.size()) >= capacity)
      {
        if (capacity >= n - z.Count)
        {
          return Status::Failure("spectrum slicing accepted more pairs than there are");
        }
        capacity = std::min(n - z.Count, capacity + per);
        accepted.conservativeResize(n, zeros + capacity);
      }
      accepted.col(zeros + lambda.size()) = vectors.col(j);
      lambda.push_back(l);
      lowestNew = std::min(lowestNew, l);
    }
    const Index now = below();
    if (now > nu)
    {
      std::ostringstream msg;
      msg << "spectrum slicing found " << now << " eigenpairs below " << sigma
          << " where the inertia counts " << nu;
      return Status::Failure(msg.str());
    }
    if (now == nu)
    {
      verified = std::max(verified, sigma);
    }
    else
    {
      // Some eigenvalue between `verified` and this slice's reach was missed: a slice between.
      retry = 0.5 * (verified + lowestNew);
      retrying = true;
    }
    progress(0.0);
  }
  // The `want` smallest accepted, ascending.
  std::vector<Index> order(lambda.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](Index a, Index b) { return lambda[a] < lambda[b]; });
  // Columns permuted in place (one cycle at a time), then the unwanted ones dropped: no second
  // n x want copy.
  values = Eigen::VectorXd::Zero(zeros + want);
  std::vector<char> done(order.size(), 0);
  Eigen::VectorXd hold;
  for (size_t start = 0; start < order.size(); ++start)
  {
    if (done[start] || order[start] == static_cast<Index>(start))
    {
      continue;
    }
    hold = accepted.col(zeros + start);
    size_t at = start;
    while (static_cast<size_t>(order[at]) != start)
    {
      accepted.col(zeros + at) = accepted.col(zeros + order[at]);
      done[at] = 1;
      at = order[at];
    }
    accepted.col(zeros + at) = hold;
    done[at] = 1;
  }
  for (Index j = 0; j < want; ++j)
  {
    values[zeros + j] = lambda[order[j]];
  }
  accepted.conservativeResize(n, zeros + want);
  vectors.swap(accepted);
  return Status::Success();
}
}

Index SlicePairs(Index pairsPerSlice, Index pairs)
{
  const Index per = pairsPerSlice > 0 ? pairsPerSlice : AutomaticPairsPerSlice;
  const Index above = pairsPerSlice > 0 ? pairsPerSlice : AutomaticSlicingAbove;
  return pairs > above ? per : 0;
}

bool HaveCholmod()
{
#ifdef LBO_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

namespace
{
EigenResult Smallest(
  const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const EigenOptions& options)
{
  EigenResult result;
  const Index n = stiffness.rows();
  const Index nev = options.NumberOfEigenpairs;
  if (nev < 1 || nev > n)
  {
    result.Outcome = Status::Failure("the number of eigenpairs must be between 1 and the number of "
                                     "points");
    return result;
  }
  if (mass.size() != n || !(mass.array() > 0.0).all() || !mass.allFinite())
  {
    result.Outcome = Status::Failure("every area element must be finite and positive");
    return result;
  }
  // The mass is scaled to mean 1 (eigenvalues times Unit): Spectra's convergence test floors
  // the Ritz values of the shift-inverted operator at eps^(2/3) = 4e-11, so a cloud of size 1e-6
  // (eigenvalues ~1e12) would converge to 1e-4 instead of the tolerance.
  const Collective serial;
  const PencilRows rows(serial, mass, n);
  const SparseMatrix m = rows.D.asDiagonal() * stiffness * rows.D.asDiagonal();
  bool cholmod = false;
#ifdef LBO_HAVE_CHOLMOD
  cholmod = options.Factorization != FactorizationType::SimplicialLDLT;
#endif
  using EigenLDLT = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower>;

  Eigen::VectorXd values;
  Eigen::MatrixXd y;
  if (n <= DenseLimit || nev >= n / 2)
  {
    const Eigen::MatrixXd full(m);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(full);
    if (dense.info() != Eigen::Success)
    {
      result.Outcome = Status::Failure("the dense eigensolver did not converge");
      return result;
    }
    values = dense.eigenvalues().head(nev);
    y = dense.eigenvectors().leftCols(nev);
  }
  else
  {
    // The block solver runs on the complement of the exact null vectors; it needs room for the
    // wanted pairs and two blocks there, else Spectra solves the whole problem.
    DisjointBasis z;
    bool block = options.Eigensolver == EigensolverType::Block;
    if (block)
    {
      z = ConstantModes(stiffness, (mass / rows.Unit).cwiseSqrt());
      block = z.Count >= nev || n >= nev + 2 * std::max<Index>(1, options.BlockSize);
    }
    const Index per = block ? SlicePairs(options.PairsPerSlice, nev - z.Count) : 0;
    if (block && z.Count < nev && per > 0)
    {
      const double sigma = -1.0 / static_cast<double>(n); // -1 / sum of the scaled mass
#ifdef LBO_HAVE_CHOLMOD
      if (cholmod)
      {
        result.Outcome = SlicedEigenpairs<CholmodLLT, CholmodLDLT>(
          m, rows, sigma, z, nev - z.Count, per, options, values, y, result.Statistics);
      }
#endif
      if (!cholmod)
      {
        result.Outcome = SlicedEigenpairs<EigenLDLT, EigenLDLT>(
          m, rows, sigma, z, nev - z.Count, per, options, values, y, result.Statistics);
      }
    }
    else if (block)
    {
#ifdef LBO_HAVE_CHOLMOD
      if (cholmod)
      {
        MatrixShiftInverse<CholmodLLT> inverse(m, options);
        return ShiftInvertEigenpairs(serial, inverse, rows, z, options);
      }
#endif
      MatrixShiftInverse<EigenLDLT> inverse(m, options);
      return ShiftInvertEigenpairs(serial, inverse, rows, z, options);
    }
    else
    {
      const double sigma = -1.0 / static_cast<double>(n);
#ifdef LBO_HAVE_CHOLMOD
      if (cholmod)
      {
        result.Outcome =
          ShiftInvertLanczos<CholmodLLT>(m, sigma, options, values, y, result.Statistics);
      }
#endif
      if (!cholmod)
      {
        result.Outcome =
          ShiftInvertLanczos<EigenLDLT>(m, sigma, options, values, y, result.Statistics);
      }
    }
    if (!result.Outcome.Ok)
    {
      return result;
    }
  }
  shiftinvert::Finish(serial, rows, values, y, result);
  return result;
}

// Smallest on the rows options.Dirichlet leaves (lboBoundary.h), the eigenvectors expanded
// with 0 on the flagged rows; Smallest itself without flags or when none is set.
EigenResult SmallestFree(
  const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const EigenOptions& options)
{
  const Index n = stiffness.rows();
  const std::vector<Index> free =
    options.Dirichlet ? FreeRows(*options.Dirichlet) : std::vector<Index>();
  const Index m = static_cast<Index>(free.size());
  EigenOptions reduced = options;
  reduced.Dirichlet = nullptr;
  EigenResult result;
  if (!options.Dirichlet || (m == n && static_cast<Index>(options.Dirichlet->size()) == n))
  {
    return Smallest(stiffness, mass, reduced);
  }
  if (static_cast<Index>(options.Dirichlet->size()) != n || options.NumberOfEigenpairs > m)
  {
    result.Outcome = Status::Failure(static_cast<Index>(options.Dirichlet->size()) != n
        ? "the Dirichlet flags must have one entry per row"
        : "with the Dirichlet boundary condition the number of eigenpairs must not exceed the " +
          std::to_string(m) + " points off the boundary");
    return result;
  }
  Eigen::VectorXd freeMass(m);
  Points coordinates(3, options.Coordinates ? m : 0);
  for (Index k = 0; k < m; ++k)
  {
    freeMass[k] = mass[free[k]];
    if (options.Coordinates)
    {
      coordinates.col(k) = options.Coordinates->col(free[k]);
    }
  }
  reduced.Coordinates = options.Coordinates ? &coordinates : nullptr;
  result = Smallest(RestrictSymmetric(stiffness, free), freeMass, reduced);
  if (result.Outcome.Ok)
  {
    Eigen::MatrixXd vectors = Eigen::MatrixXd::Zero(n, result.Vectors.cols());
    for (Index k = 0; k < m; ++k)
    {
      vectors.row(free[k]) = result.Vectors.row(k);
    }
    result.Vectors.swap(vectors);
  }
  return result;
}
}

EigenResult SmallestEigenpairs(
  const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const EigenOptions& options)
{
  // Nothing escapes: allocation failures and the exceptions of Spectra (or of a callback)
  // become a failed outcome.
  try
  {
    return SmallestFree(stiffness, mass, options);
  }
  catch (const std::bad_alloc&)
  {
    EigenResult result;
    result.Outcome = Status::Failure("the eigensolver ran out of memory");
    return result;
  }
  catch (const std::exception& e)
  {
    EigenResult result;
    result.Outcome = Status::Failure(std::string("the eigensolver failed: ") + e.what());
    return result;
  }
  catch (...)
  {
    EigenResult result;
    result.Outcome = Status::Failure("the eigensolver failed");
    return result;
  }
}
}
