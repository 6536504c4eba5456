// SPDX-License-Identifier: BSD-3-Clause
#include "lboBlockEigensolver.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cstdint>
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

void FillHash(Eigen::Ref<Eigen::VectorXd> v, Index col)
{
  for (Index i = 0; i < v.size(); ++i)
  {
    v[i] = Hash(i, col);
  }
}

class Krylov
{
public:
  Krylov(Index n, Index b, Index mmax, const DisjointBasis& z)
    : N(n)
    , B(b)
    , Z(z)
    , V(n, mmax)
    , W(n, b)
    , Q(n, b)
  {
  }

  /// w -= Z Z^T w and w -= V V^T w over the first j columns of V (classical Gram-Schmidt as
  /// products, a second pass when a column lost more than 0.3 of its norm); c = V^T w.
  void Orthogonalize(Eigen::MatrixXd& w, Index j, Eigen::MatrixXd& c)
  {
    this->Z.Project(w);
    const Eigen::RowVectorXd before = w.colwise().norm();
    c.resize(j, w.cols());
    if (j == 0)
    {
      return;
    }
    c.noalias() = this->V.leftCols(j).transpose() * w;
    w.noalias() -= this->V.leftCols(j) * c;
    const Eigen::RowVectorXd after = w.colwise().norm();
    if ((after.array() < 0.7 * before.array()).any())
    {
      this->C2.noalias() = this->V.leftCols(j).transpose() * w;
      w.noalias() -= this->V.leftCols(j) * this->C2;
      c += this->C2;
      this->Z.Project(w);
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
          const double d = w.col(l).dot(w.col(i));
          w.col(i) -= d * w.col(l);
          r(l, i) += d;
        }
      }
      const double norm = w.col(i).norm();
      if (norm > 1e-13 * reference)
      {
        r(i, i) = norm;
        w.col(i) /= norm;
        continue;
      }
      // Replacement: orthogonal to Z, V and the block, each twice.
      Eigen::MatrixXd x(this->N, 1);
      FillHash(x.col(0), 1000003 + this->Replacements++);
      Eigen::MatrixXd unused;
      for (int pass = 0; pass < 2; ++pass)
      {
        this->Orthogonalize(x, j, unused);
        for (Index l = 0; l < i; ++l)
        {
          x.col(0) -= w.col(l).dot(x.col(0)) * w.col(l);
        }
        x.col(0).normalize();
      }
      w.col(i) = x.col(0);
    }
  }

  /// V's columns [c0, c0 + k) = V's columns [c0, c0 + j) times s (j x k), in place by row chunks.
  void Rotate(Index c0, Index j, const Eigen::MatrixXd& s)
  {
    const Index k = s.cols();
    const Index chunk = 4096;
    for (Index r0 = 0; r0 < this->N; r0 += chunk)
    {
      const Index rows = std::min(chunk, this->N - r0);
      this->Tmp.noalias() = this->V.block(r0, c0, rows, j) * s;
      this->V.block(r0, c0, rows, k) = this->Tmp;
    }
  }

  const Index N;
  const Index B;
  const DisjointBasis& Z;
  Eigen::MatrixXd V;
  Eigen::MatrixXd W;
  Eigen::MatrixXd Q;
  Eigen::MatrixXd C2;
  Eigen::MatrixXd Tmp;
  Index Replacements = 0;
};
}

BlockKrylovResult BlockKrylovSchur(
  const BlockOperator& apply, Index n, const DisjointBasis& deflation, const BlockKrylovOptions& options)
{
  BlockKrylovResult result;
  const Index want = options.NumberOfEigenpairs;
  const Index free = n - deflation.Count;
  const Index b = std::max<Index>(1, options.BlockSize);
  Index mmax = options.MaxBasis > 0 ? options.MaxBasis : 3 * want + 132;
  mmax = std::min(mmax, free - b);
  if (want < 1 || mmax < want + b)
  {
    result.Outcome = Status::Failure("the block eigensolver needs a space of at least the "
                                     "wanted pairs plus two blocks");
    return result;
  }
  Krylov k(n, b, mmax, deflation);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(mmax, mmax); // projected operator, active part
  Eigen::MatrixXd coupling = Eigen::MatrixXd::Zero(b, mmax); // T V_a = V_a H + Q coupling
  Eigen::MatrixXd c, r;
  std::vector<double> locked;

  // The start block: fixed pseudo-random columns.
  for (Index j = 0; j < b; ++j)
  {
    FillHash(k.Q.col(j), j);
  }
  k.Orthogonalize(k.Q, 0, c);
  k.Orthonormalize(k.Q, 0, 1.0, r);

  Index lockedCount = 0; // columns [0, lockedCount) of V
  Index active = 0;      // columns [lockedCount, lockedCount + active)
  Index sinceCheck = 0;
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
    if (options.Abort && options.Abort())
    {
      result.Outcome = Status::Failure("cancelled");
      return result;
    }
    apply(k.Q, k.W);
    result.Operations += b;
    const double reference = k.W.colwise().norm().maxCoeff();
    k.Orthogonalize(k.W, lockedCount + active, c);
    h.block(0, col, active, b) = c.bottomRows(active);
    h.block(col, 0, b, active) = c.bottomRows(active).transpose();
    k.Orthonormalize(k.W, lockedCount + active, reference, r);
    k.Q.swap(k.W);
    coupling.leftCols(active).setZero();
    coupling.block(0, col, b, b) = r;
    ++sinceCheck;

    // The projected problem costs about 10 active^3 flops; it is solved when the basis is full
    // or when that is at most a fifth of the block iterations since the last check (about
    // 50 n b flops each), a rule on sizes only, so the run is the same every time.
    const bool full = lockedCount + active + b > mmax;
    const double checkCost = 10.0 * static_cast<double>(active) * active * active;
    if (!full && static_cast<double>(sinceCheck) * 50.0 * n * b < 5.0 * checkCost)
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
    residual = (coupling.leftCols(active) * s).colwise().norm().transpose();
    const Index remaining = want - lockedCount;
    Index converged = 0;
    while (converged < std::min(remaining, active) &&
      residual[converged] <= options.Tolerance * theta[converged])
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
          << residual[worst] / theta[worst] << " against the tolerance " << options.Tolerance;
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
    h.setZero();
    h.diagonal().head(keep) = theta.segment(converged, keep);
    coupling.setZero();
    coupling.leftCols(keep) = kept;
  }
  // Ascending order of lambda = descending theta; the order of locking may differ slightly.
  std::vector<Index> order(want);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b2) { return locked[a] > locked[b2]; });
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
