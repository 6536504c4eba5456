// SPDX-License-Identifier: BSD-3-Clause
#include "lboBlockEigensolver.h"
#include "lboMemory.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <numeric>
#include <sstream>

namespace lbo
{
void DisjointBasis::Project(Eigen::Ref<Eigen::MatrixXd> w) const
{
  if (this->Count == 0)
  {
    return;
  }
  Eigen::MatrixXd coef = Eigen::MatrixXd::Zero(this->Count, w.cols());
  const Index n = w.rows();
  for (Index j = 0; j < w.cols(); ++j)
  {
    for (Index i = 0; i < n; ++i)
    {
      if (this->Label[i] >= 0)
      {
        coef(this->Label[i], j) += this->Value[i] * w(i, j);
      }
    }
    for (Index i = 0; i < n; ++i)
    {
      if (this->Label[i] >= 0)
      {
        w(i, j) -= this->Value[i] * coef(this->Label[i], j);
      }
    }
  }
}

Eigen::MatrixXd DisjointBasis::Dense(Index count) const
{
  const Index n = static_cast<Index>(this->Label.size());
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(n, std::min(count, this->Count));
  for (Index i = 0; i < n; ++i)
  {
    if (this->Label[i] >= 0 && this->Label[i] < z.cols())
    {
      z(i, this->Label[i]) = this->Value[i];
    }
  }
  return z;
}

namespace
{
#ifdef LBO_HAVE_BLAS
extern "C" void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k,
  const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
  const double* beta, double* c, const int* ldc);
#endif

// c = alpha op(a) b + beta c for column-major blocks (op = transpose when `transpose`), through
// the optimized BLAS when the build has one (OpenBLAS picks the CPU's widest vector unit at run
// time; Eigen's own kernels are compiled for SSE2 only), else through Eigen.
template <class A, class B, class C>
void Gemm(bool transpose, double alpha, const A& a, const B& b, double beta, C&& c)
{
#ifdef LBO_HAVE_BLAS
  const int m = static_cast<int>(c.rows()), n = static_cast<int>(c.cols());
  const int k = static_cast<int>(b.rows());
  const int lda = static_cast<int>(a.outerStride()), ldb = static_cast<int>(b.outerStride());
  const int ldc = static_cast<int>(c.outerStride());
  if (m > 0 && n > 0)
  {
    dgemm_(transpose ? "T" : "N", "N", &m, &n, &k, &alpha, a.data(), &lda, b.data(), &ldb, &beta,
      c.data(), &ldc);
  }
#else
  if (beta == 0.0)
  {
    c.setZero();
  }
  else if (beta != 1.0)
  {
    c *= beta;
  }
  if (transpose)
  {
    c.noalias() += alpha * a.transpose() * b;
  }
  else
  {
    c.noalias() += alpha * a * b;
  }
#endif
}

// A fixed pseudo-random number in [-1, 1) from the row and column (splitmix64 finalizer), so the
// start block and any replacement column do not depend on a generator's state or library.
double Hash(Index row, Index col)
{
  std::uint64_t x = static_cast<std::uint64_t>(row) * 0x9E3779B97F4A7C15ull ^
    (static_cast<std::uint64_t>(col) + 1) * 0xC2B2AE3D27D4EB4Full;
  x ^= x >> 30;
  x *= 0xBF58476D1CE4E5B9ull;
  x ^= x >> 27;
  x *= 0x94D049BB133111EBull;
  x ^= x >> 31;
  return static_cast<double>(x >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// The dense products over the rows of the basis run on pieces of at most ChunkRows rows: the
// schedule's ranges cut at the multiples of ChunkRows. f(r0, rows, chunk, whole) gets a piece, the
// number of its chunk and whether it is the whole chunk (always so when the schedule cuts its
// ranges at multiples of ChunkRows, as lbo::SerialFor and the filters' schedule do: then every
// product is made of the same pieces whatever the thread count, and so are its results).
constexpr Index ChunkRows = 1024;

template <class F>
bool ForChunks(const ParallelFor& pfor, Index n, const F& f)
{
  return pfor(n,
    [&](Index begin, Index end)
    {
      for (Index r0 = begin; r0 < end;)
      {
        const Index chunk = r0 / ChunkRows;
        const Index r1 = std::min(end, (chunk + 1) * ChunkRows);
        f(r0, r1 - r0, chunk,
          r0 == chunk * ChunkRows && (r1 == (chunk + 1) * ChunkRows || r1 == n));
        r0 = r1;
      }
    });
}

// Column `col` of the fixed pseudo-random block, on the rows first, first + 1, ...
void FillHash(Eigen::Ref<Eigen::VectorXd> v, Index col, Index first)
{
  for (Index i = 0; i < v.size(); ++i)
  {
    v[i] = Hash(first + i, col);
  }
}

using Summation = std::function<void(double*, Index)>;

class Krylov
{
public:
  Krylov(Index n, Index b, Index mmax, const DisjointBasis& z, const Eigen::MatrixXd* x,
    const ParallelFor& pfor, const Summation& sum, Index first)
    : N(n)
    , B(b)
    , Z(z)
    , X(x && x->cols() > 0 ? x : nullptr)
    , Schedule(pfor)
    , Sum(sum)
    , FirstRow(first)
    , V(n, mmax)
    , W(n, b)
    , Q(n, b)
  {
    // First touched column by column: 4 KiB page faults cost about a tenth of the block
    // iteration at 128k points in a virtual machine.
    AdviseHugePages(this->V.data(), sizeof(double) * static_cast<std::size_t>(this->V.size()));
  }

  /// Adds `count` values over the processes (nothing on one process).
  void Reduce(double* data, Index count) const
  {
    if (this->Sum)
    {
      this->Sum(data, count);
    }
  }

  /// The columns' norms over all rows.
  Eigen::RowVectorXd Norms(const Eigen::MatrixXd& w) const
  {
    if (!this->Sum)
    {
      return w.colwise().norm();
    }
    Eigen::RowVectorXd squares = w.colwise().squaredNorm();
    this->Sum(squares.data(), squares.size());
    return squares.cwiseSqrt();
  }

  double Dot(const Eigen::Ref<const Eigen::VectorXd>& a,
    const Eigen::Ref<const Eigen::VectorXd>& b) const
  {
    double d = a.dot(b);
    this->Reduce(&d, 1);
    return d;
  }

  double Norm(const Eigen::Ref<const Eigen::VectorXd>& a) const
  {
    if (!this->Sum)
    {
      return a.norm();
    }
    double squares = a.squaredNorm();
    this->Sum(&squares, 1);
    return std::sqrt(squares);
  }

  /// Whether any process stops (`local` on this one).
  bool Stop(bool local) const
  {
    if (!this->Sum)
    {
      return local;
    }
    double any = local ? 1.0 : 0.0;
    this->Sum(&any, 1);
    return any > 0.0;
  }

  /// c = a^T w (a: n rows, k columns; c: k x b), as a sum of the products of the chunks of rows
  /// in the order of the chunks.
  void TransposeTimes(
    const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::MatrixXd& w, Eigen::MatrixXd& c)
  {
    const Index k = a.cols(), b = w.cols(), size = k * b;
    const Index chunks = (this->N + ChunkRows - 1) / ChunkRows;
    this->Partials.assign(static_cast<size_t>(size * chunks), 0.0);
    this->Reads += k;
    this->Cancelled |= !ForChunks(this->Schedule, this->N,
      [&](Index r0, Index rows, Index chunk, bool whole)
      {
        Eigen::Map<Eigen::MatrixXd> part(this->Partials.data() + chunk * size, k, b);
        std::unique_lock<std::mutex> lock(this->PartialsMutex, std::defer_lock);
        if (!whole)
        {
          lock.lock(); // a chunk split in two: its pieces add to the same term
        }
        Gemm(true, 1.0, a.middleRows(r0, rows), w.middleRows(r0, rows), 1.0, part);
      });
    c.setZero(k, b);
    for (Index chunk = 0; chunk < chunks; ++chunk)
    {
      c += Eigen::Map<const Eigen::MatrixXd>(this->Partials.data() + chunk * size, k, b);
    }
    this->Reduce(c.data(), c.size());
  }

  /// w -= a c, row chunk by row chunk.
  void SubtractTimes(
    const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::MatrixXd& c, Eigen::MatrixXd& w)
  {
    this->Reads += a.cols();
    this->Cancelled |= !ForChunks(this->Schedule, this->N,
      [&](Index r0, Index rows, Index, bool)
      { Gemm(false, -1.0, a.middleRows(r0, rows), c, 1.0, w.middleRows(r0, rows)); });
  }

  /// w -= a a^T w, and c = a^T w.
  void Project(const Eigen::Ref<const Eigen::MatrixXd>& a, Eigen::MatrixXd& w, Eigen::MatrixXd& c)
  {
    this->TransposeTimes(a, w, c);
    this->SubtractTimes(a, c, w);
  }

  /// w -= Z Z^T w and w -= V V^T w over the first j columns of V, c = V^T w. Classical
  /// Gram-Schmidt as matrix products: a first pass over the columns [local, j) only (the
  /// previous and current blocks, where a Lanczos block has its large components), then one
  /// over all j columns, and one more when that one still removed more than 0.3 of a column's
  /// norm ("twice is enough"). With local = 0 the first pass is the full one. Then one pass over
  /// the caller's locked vectors X (and again over V and X when that removed more than 0.3 of a
  /// column's norm).
  void Orthogonalize(Eigen::MatrixXd& w, Index j, Index local, Eigen::MatrixXd& c)
  {
    // Z first and last; X, which V is orthogonal to, once after the passes: the projections on
    // V and on Z and X commute, so one pass over X (two products with n x |X|) is enough.
    this->Z.Project(w);
    c.setZero(j, w.cols());
    for (int pass = 0; pass < 3 && j > 0; ++pass)
    {
      const Index from = pass == 0 ? local : 0;
      const Eigen::RowVectorXd before = this->Norms(w);
      this->Project(this->V.middleCols(from, j - from), w, this->C2);
      c.bottomRows(j - from) += this->C2;
      const Eigen::RowVectorXd after = this->Norms(w);
      if (from == 0 && !(after.array() < 0.7 * before.array()).any())
      {
        break;
      }
    }
    if (this->X)
    {
      const Eigen::RowVectorXd before = this->Norms(w);
      this->Deflate(w);
      // A column that was mostly in span(X) (a start or replacement vector, not T applied to
      // the basis) loses its V-part's accuracy with it: one more pass over V and X then.
      if (j > 0 && (this->Norms(w).array() < 0.7 * before.array()).any())
      {
        this->Project(this->V.leftCols(j), w, this->C2);
        c += this->C2;
        this->Deflate(w);
      }
    }
    else
    {
      this->Z.Project(w);
    }
  }

  /// w -= Z Z^T w, then w -= X X^T w (X: the locked vectors of the caller), one pass each.
  void Deflate(Eigen::MatrixXd& w)
  {
    this->Z.Project(w);
    if (this->X)
    {
      this->Project(*this->X, w, this->C3);
    }
  }

  /// Orthonormalizes the columns of w (already orthogonal to V's first j columns) among
  /// themselves by modified Gram-Schmidt twice: w_in = w_out r. A column that vanishes (below
  /// 1e-13 of `reference`) is replaced by a fixed pseudo-random unit vector orthogonal to
  /// everything, with a zero diagonal entry in r.
  void Orthonormalize(Eigen::MatrixXd& w, Index j, double reference, Eigen::MatrixXd& r)
  {
    const Index b = w.cols();
    r.setZero(b, b);
    for (Index i = 0; i < b; ++i)
    {
      for (int pass = 0; pass < 2; ++pass)
      {
        for (Index l = 0; l < i; ++l)
        {
          const double d = this->Dot(w.col(l), w.col(i));
          w.col(i) -= d * w.col(l);
          r(l, i) += d;
        }
      }
      const double norm = this->Norm(w.col(i));
      if (norm > 1e-13 * reference)
      {
        r(i, i) = norm;
        w.col(i) /= norm;
        continue;
      }
      // Replacement: orthogonal to Z, V and the block, each twice.
      Eigen::MatrixXd x(this->N, 1);
      FillHash(x.col(0), 1000003 + this->Replacements++, this->FirstRow);
      Eigen::MatrixXd unused;
      for (int pass = 0; pass < 2; ++pass)
      {
        this->Orthogonalize(x, j, 0, unused);
        for (Index l = 0; l < i; ++l)
        {
          x.col(0) -= this->Dot(w.col(l), x.col(0)) * w.col(l);
        }
        if (this->Sum)
        {
          x.col(0) /= this->Norm(x.col(0));
        }
        else
        {
          x.col(0).normalize();
        }
      }
      w.col(i) = x.col(0);
    }
  }

  /// V's columns [c0, c0 + k) = V's columns [c0, c0 + j) times s (j x k), in place by row chunks.
  void Rotate(Index c0, Index j, const Eigen::MatrixXd& s)
  {
    this->Reads += j;
    const Index k = s.cols();
    this->Cancelled |= !ForChunks(this->Schedule, this->N,
      [&](Index r0, Index rows, Index, bool)
      {
        thread_local Eigen::MatrixXd tmp; // at most ChunkRows x k, kept by each thread
        tmp.resize(rows, k);
        Gemm(false, 1.0, this->V.block(r0, c0, rows, j), s, 0.0, tmp);
        this->V.block(r0, c0, rows, k) = tmp;
      });
  }

  const Index N;
  const Index B;
  const DisjointBasis& Z;
  const Eigen::MatrixXd* const X;
  const ParallelFor& Schedule;
  const Summation& Sum;
  const Index FirstRow;
  std::vector<double> Partials; ///< the chunks' terms of TransposeTimes
  std::mutex PartialsMutex;
  bool Cancelled = false; ///< a product was cut short by the schedule's abort
  Eigen::MatrixXd C3;
  Eigen::MatrixXd V;
  Eigen::MatrixXd W;
  Eigen::MatrixXd Q;
  Eigen::MatrixXd C2;
  Index Replacements = 0;
  Index Reads = 0; ///< columns of V and X read by the products (memory-bound: their cost)
};
}

#ifdef LBO_HAVE_BLAS
extern "C" int openblas_get_num_threads();
extern "C" void openblas_set_num_threads(int);
#endif

namespace
{
// One OpenBLAS thread while the iteration runs (restored after): the block solves and the
// orthogonalization are memory-bound, and on a loaded machine a second OpenBLAS thread spinning
// for its share made them up to 2x slower (128k points, 36 pairs).
struct SingleBlasThread
{
#ifdef LBO_HAVE_BLAS
  SingleBlasThread()
    : Saved(openblas_get_num_threads())
  {
    openblas_set_num_threads(1);
  }
  ~SingleBlasThread() { openblas_set_num_threads(this->Saved); }
  const int Saved;
#endif
};
}

Index BlockBasis(Index maxBasis, Index pairs, Index blockSize)
{
  return maxBasis > 0 ? maxBasis : std::max(2 * pairs, pairs + 8 * std::max<Index>(1, blockSize));
}

BlockKrylovResult BlockKrylovSchur(const BlockOperator& apply, Index n,
  const DisjointBasis& deflation, const BlockKrylovOptions& options)
{
  const SingleBlasThread blasThreads;
  BlockKrylovResult result;
  const Index want = options.NumberOfEigenpairs;
  const bool spread = static_cast<bool>(options.Sum);
  if (spread &&
    (deflation.Count > 0 || (options.Locked && options.Locked->cols() > 0) ||
      options.GlobalRows < n || options.FirstRow < 0))
  {
    result.Outcome = Status::Failure("the block eigensolver on rows spread over processes takes "
                                     "no deflation and needs the global row count");
    return result;
  }
  const Index rows = spread ? options.GlobalRows : n; // over all processes
  const Index free =
    rows - deflation.Count - (options.Locked ? static_cast<Index>(options.Locked->cols()) : 0);
  const Index b = std::max<Index>(1, options.BlockSize);
  Index mmax = BlockBasis(options.MaxBasis, want, b);
  mmax = std::min(mmax, free - b);
  if (want < 1 || mmax < want + b)
  {
    result.Outcome = Status::Failure("the block eigensolver needs a space of at least the "
                                     "wanted pairs plus two blocks");
    return result;
  }
  Krylov k(n, b, mmax, deflation, options.Locked, options.Schedule, options.Sum,
    spread ? options.FirstRow : 0);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(mmax, mmax); // projected operator, active part
  Eigen::MatrixXd coupling = Eigen::MatrixXd::Zero(b, mmax); // T V_a = V_a H + Q coupling
  Eigen::MatrixXd c, r;
  std::vector<double> locked;

  // The start block: fixed pseudo-random columns.
  for (Index j = 0; j < b; ++j)
  {
    FillHash(k.Q.col(j), j, k.FirstRow);
  }
  k.Orthogonalize(k.Q, 0, 0, c);
  k.Orthonormalize(k.Q, 0, 1.0, r);

  Index lockedCount = 0; // columns [0, lockedCount) of V
  Index active = 0;      // columns [lockedCount, lockedCount + active)
  Index sinceCheck = 0;
  Index window = 0; // active columns that T applied to the newest block can couple to: from here
  Eigen::VectorXd theta;
  Eigen::MatrixXd s;
  Eigen::VectorXd residual;
  for (;;)
  {
    // Append the pending block Q to the basis.
    const Index col = active;
    k.V.middleCols(lockedCount + col, b) = k.Q;
    h.block(col, 0, b, col) = coupling.leftCols(col);
    h.block(0, col, col, b) = coupling.leftCols(col).transpose();
    active += b;
    if (k.Stop(k.Cancelled || (options.Abort && options.Abort())))
    {
      result.Outcome = Status::Failure("cancelled");
      return result;
    }
    apply(k.Q, k.W);
    result.Operations += b;
    const double reference = k.Norms(k.W).maxCoeff();
    k.Orthogonalize(k.W, lockedCount + active, lockedCount + window, c);
    window = col; // the previous block of the next iteration
    h.block(0, col, active, b) = c.bottomRows(active);
    h.block(col, 0, b, active) = c.bottomRows(active).transpose();
    k.Orthonormalize(k.W, lockedCount + active, reference, r);
    k.Q.swap(k.W);
    coupling.leftCols(active).setZero();
    coupling.block(0, col, b, b) = r;
    ++sinceCheck;

    // The projected problem costs about 10 active^3 flops; it is solved when the basis is full
    // or when that is at most a fifth of the block iterations since the last check (about
    // 50 n b flops each), a rule on sizes only, so the run is the same every time (and on
    // every process alike, with the rows of all of them).
    const bool full = lockedCount + active + b > mmax;
    const double checkCost = 10.0 * static_cast<double>(active) * active * active;
    if (!full && static_cast<double>(sinceCheck) * 50.0 * rows * b < 5.0 * checkCost)
    {
      continue;
    }
    sinceCheck = 0;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(h.topLeftCorner(active, active));
    if (es.info() != Eigen::Success)
    {
      result.Outcome = Status::Failure("the projected eigenproblem did not converge");
      return result;
    }
    theta = es.eigenvalues().reverse();
    s = es.eigenvectors().rowwise().reverse();
    if (options.Indefinite)
    {
      // Descending |theta| (ties by the ascending order's position, so the run is fixed).
      std::vector<Index> by(active);
      std::iota(by.begin(), by.end(), 0);
      std::stable_sort(by.begin(), by.end(),
        [&](Index a, Index b2) { return std::abs(theta[a]) > std::abs(theta[b2]); });
      const Eigen::VectorXd t0 = theta;
      const Eigen::MatrixXd s0 = s;
      for (Index j = 0; j < active; ++j)
      {
        theta[j] = t0[by[j]];
        s.col(j) = s0.col(by[j]);
      }
    }
    residual = (coupling.leftCols(active) * s).colwise().norm().transpose();
    const Index remaining = want - lockedCount;
    Index converged = 0;
    while (converged < std::min(remaining, active) &&
      residual[converged] <= options.Tolerance * std::abs(theta[converged]))
    {
      ++converged;
    }
    if (options.Progress)
    {
      options.Progress(static_cast<double>(lockedCount + converged) / static_cast<double>(want));
    }
    if (converged >= remaining)
    {
      k.Rotate(lockedCount, active, s.leftCols(remaining));
      locked.insert(locked.end(), theta.data(), theta.data() + remaining);
      lockedCount += remaining;
      break;
    }
    if (!full)
    {
      continue;
    }
    if (result.Restarts >= options.MaxRestarts)
    {
      Index worst = converged;
      std::ostringstream msg;
      msg << "the block eigensolver converged on " << options.Deflated + lockedCount + converged
          << " of " << options.Deflated + want
          << " eigenpairs in " << result.Restarts << " restarts (limit " << options.MaxRestarts
          << ", " << result.Operations << " solves); the first unconverged relative residual was "
          << residual[worst] / std::abs(theta[worst]) << " against the tolerance "
          << options.Tolerance;
      result.Outcome = Status::Failure(msg.str());
      return result;
    }
    ++result.Restarts;
    // Thick restart: lock the leading converged pairs, keep about half of the free space.
    const Index capacity = mmax - lockedCount - converged;
    const Index rest = remaining - converged;
    Index keep = rest + (capacity - rest) / 2;
    keep = std::min({ keep, capacity - b, active - converged });
    k.Rotate(lockedCount, active, s.leftCols(converged + keep));
    locked.insert(locked.end(), theta.data(), theta.data() + converged);
    const Eigen::MatrixXd kept = coupling.leftCols(active) * s.middleCols(converged, keep);
    lockedCount += converged; // the kept vectors follow the newly locked ones
    active = keep;
    window = 0; // the next block couples to every kept Ritz vector
    h.setZero();
    h.diagonal().head(keep) = theta.segment(converged, keep);
    coupling.setZero();
    coupling.leftCols(keep) = kept;
  }
  if (k.Stop(k.Cancelled))
  {
    result.Outcome = Status::Failure("cancelled");
    return result;
  }
  // Ascending order of lambda = descending theta; the order of locking may differ slightly.
  std::vector<Index> order(want);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(),
    [&](Index a, Index b2) { return std::abs(locked[a]) > std::abs(locked[b2]); });
  result.BasisReads = k.Reads;
  result.Values.resize(want);
  result.Vectors.resize(n, want);
  for (Index j = 0; j < want; ++j)
  {
    result.Values[j] = locked[order[j]];
    result.Vectors.col(j) = k.V.col(order[j]);
  }
  return result;
}
}
