// SPDX-License-Identifier: BSD-3-Clause
#include "lboEigensolver.h"
#include "lboShiftInvert.h"

#include "lboTestShapes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

using namespace lbo;

namespace
{

void CheckPath(Index n, Index nev, double massScale)
{
  const SparseMatrix s = shapes::PathLaplacian(n);
  const Eigen::VectorXd mass = Eigen::VectorXd::Constant(n, massScale);
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  const EigenResult r = SmallestEigenpairs(s, mass, options);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  ASSERT_EQ(r.Values.size(), nev);
  for (Index k = 0; k < nev; ++k)
  {
    const double exact = (2.0 - 2.0 * std::cos(M_PI * static_cast<double>(k) / static_cast<double>(n))) / massScale;
    EXPECT_NEAR(r.Values[k], exact, 1e-9 * (1.0 + exact)) << "k = " << k;
  }
  const Eigen::MatrixXd gram = r.Vectors.transpose() * mass.asDiagonal() * r.Vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), 1e-8);
}
}

TEST(Eigensolver, PathGraphDense)
{
  CheckPath(60, 10, 1.0);
}

TEST(Eigensolver, PathGraphSparse)
{
  CheckPath(3000, 12, 1.0);
}

TEST(Eigensolver, PathGraphWithMass)
{
  CheckPath(2000, 8, 1e-4);
}

TEST(Eigensolver, DisconnectedComponentsGiveSeveralZeros)
{
  // Two paths side by side: two zero eigenvalues.
  const Index n = 1000;
  const SparseMatrix a = shapes::PathLaplacian(n);
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < a.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(a, k); it; ++it)
    {
      t.emplace_back(it.row(), it.col(), it.value());
      t.emplace_back(it.row() + n, it.col() + n, it.value());
    }
  }
  SparseMatrix s(2 * n, 2 * n);
  s.setFromTriplets(t.begin(), t.end());
  EigenOptions options;
  options.NumberOfEigenpairs = 4;
  const EigenResult r = SmallestEigenpairs(s, Eigen::VectorXd::Ones(2 * n), options);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  EXPECT_NEAR(r.Values[0], 0.0, 1e-10);
  EXPECT_NEAR(r.Values[1], 0.0, 1e-10);
  EXPECT_GT(r.Values[2], 1e-7);
}

TEST(Eigensolver, RejectsBadCounts)
{
  const SparseMatrix s = shapes::PathLaplacian(10);
  EigenOptions options;
  options.NumberOfEigenpairs = 0;
  EXPECT_FALSE(SmallestEigenpairs(s, Eigen::VectorXd::Ones(10), options).Outcome.Ok);
  options.NumberOfEigenpairs = 11;
  EXPECT_FALSE(SmallestEigenpairs(s, Eigen::VectorXd::Ones(10), options).Outcome.Ok);
}

TEST(Eigensolver, SignIsFixed)
{
  const EigenResult r = SmallestEigenpairs(shapes::PathLaplacian(500), Eigen::VectorXd::Ones(500));
  ASSERT_TRUE(r.Outcome.Ok);
  for (Index j = 0; j < r.Vectors.cols(); ++j)
  {
    Index at = 0;
    r.Vectors.col(j).cwiseAbs().maxCoeff(&at);
    EXPECT_GT(r.Vectors(at, j), 0.0);
  }
}

// ---- The block Krylov-Schur solver against Spectra, and its guarantees ----
#include "lboBlockEigensolver.h"
#include "lboCloud.h"

#include <Eigen/SparseCholesky>

#include <cstring>
#include <stdexcept>

namespace
{
struct Problem
{
  SparseMatrix S;
  Eigen::VectorXd A;
};

Problem HeatKernelProblem(const Points& p)
{
  const Cloud cloud(p, 20);
  const std::vector<double> area = cloud.ComputeAreaElements(cloud.ComputeNormals());
  return { cloud.HeatKernelStiffness(area),
    Eigen::Map<const Eigen::VectorXd>(area.data(), p.cols()) };
}

Problem FiniteVolumeProblem(const Points& p)
{
  const Cloud cloud(p, 20);
  CellOptions options;
  options.Couplings = true;
  const Cells cells = cloud.ComputeCells(cloud.ComputeNormals(), options);
  return { cloud.FiniteVolumeStiffness(cells),
    Eigen::Map<const Eigen::VectorXd>(cells.Area.data(), p.cols()) };
}

EigenResult Solve(const Problem& p, Index nev, EigensolverType type)
{
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  options.Eigensolver = type;
  return SmallestEigenpairs(p.S, p.A, options);
}

// Both solvers stop when ||T y - theta y|| <= tol theta for T = (M - sigma I)^-1, so each
// eigenvalue of T is within tol theta of a Ritz value, i.e. lambda within about tol (lambda -
// sigma) (first order), sigma = -1 / sum A. Two such answers differ by at most 2 tol (lambda -
// sigma) = 2e-10 (lambda + 1 / sum A); 1e-9 of that scale leaves a factor 5.
void ExpectSameValues(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double totalMass)
{
  ASSERT_EQ(a.size(), b.size());
  for (Index k = 0; k < a.size(); ++k)
  {
    EXPECT_NEAR(a[k], b[k], 1e-9 * (std::abs(b[k]) + 1.0 / totalMass)) << "k = " << k;
  }
}

// Orthonormal y (to rounding, kept by reorthogonalisation) give A-orthonormal h: 1e-10.
void ExpectAOrthonormal(const EigenResult& r, const Eigen::VectorXd& mass)
{
  const Index nev = r.Vectors.cols();
  const Eigen::MatrixXd gram = r.Vectors.transpose() * mass.asDiagonal() * r.Vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), 1e-10);
}

void CompareWithSpectra(const Problem& p, Index nev)
{
  const EigenResult block = Solve(p, nev, EigensolverType::Block);
  const EigenResult spectra = Solve(p, nev, EigensolverType::Spectra);
  ASSERT_TRUE(block.Outcome.Ok) << block.Outcome.Message;
  ASSERT_TRUE(spectra.Outcome.Ok) << spectra.Outcome.Message;
  ExpectSameValues(block.Values, spectra.Values, p.A.sum());
  ExpectAOrthonormal(block, p.A);
}

// Two copies of one problem side by side: a block-diagonal S, every eigenvalue doubled.
Problem Doubled(const Problem& p)
{
  const Index n = p.S.rows();
  std::vector<Eigen::Triplet<double>> t;
  for (Index k = 0; k < p.S.outerSize(); ++k)
  {
    for (SparseMatrix::InnerIterator it(p.S, k); it; ++it)
    {
      t.emplace_back(it.row(), it.col(), it.value());
      t.emplace_back(it.row() + n, it.col() + n, it.value());
    }
  }
  Problem d;
  d.S.resize(2 * n, 2 * n);
  d.S.setFromTriplets(t.begin(), t.end());
  d.A.resize(2 * n);
  d.A << p.A, p.A;
  return d;
}
}

namespace
{
// Solves without Abort: the progress reports stay within [0, 1] and end at 1.
void ExpectProgressToOne(const Problem& p, EigenOptions options)
{
  std::vector<double> progress;
  options.Abort = nullptr;
  options.Progress = [&progress](double f) { progress.push_back(f); };
  const EigenResult r = SmallestEigenpairs(p.S, p.A, options);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  ASSERT_FALSE(progress.empty());
  EXPECT_DOUBLE_EQ(progress.back(), 1.0);
  for (const double f : progress)
  {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
  }
}
}

TEST(Eigensolver, BlockMatchesSpectraOnSphere)
{
  CompareWithSpectra(FiniteVolumeProblem(shapes::FibonacciSphere(4000)), 36);
}

TEST(Eigensolver, BlockMatchesSpectraOnNoisySphere)
{
  CompareWithSpectra(HeatKernelProblem(shapes::NoisySphere(3000, 0.05, 3)), 30);
}

TEST(Eigensolver, BlockMatchesSpectraOnTorus)
{
  CompareWithSpectra(FiniteVolumeProblem(shapes::RandomTorus(3000, 1.0, 0.4, 7)), 40);
}

TEST(Eigensolver, BlockMatchesSpectraOnPath)
{
  // Simple, well separated eigenvalues 2 - 2 cos(pi k / n), and the constant mode.
  const Index n = 2000;
  const Problem p{ shapes::PathLaplacian(n), Eigen::VectorXd::Ones(n) };
  CompareWithSpectra(p, 12);
  const EigenResult r = Solve(p, 12, EigensolverType::Block);
  for (Index k = 0; k < 12; ++k)
  {
    const double exact =
      2.0 - 2.0 * std::cos(M_PI * static_cast<double>(k) / static_cast<double>(n));
    EXPECT_NEAR(r.Values[k], exact, 1e-9 * (exact + 1.0 / n)) << k;
  }
}

// The unit sphere's clusters l = 1, 2, 3, 4 (2l + 1 = 3, 5, 7, 9 eigenvalues near l (l + 1))
// come out complete: within 5 % of l (l + 1) (the heat kernel's bias, see SphereSpectrum), and
// the clusters are more than 5 % apart, so a missing or doubled eigenvalue shifts the count.
TEST(Eigensolver, BlockSphereMultiplicitiesComplete)
{
  const Problem p = HeatKernelProblem(shapes::FibonacciSphere(4000));
  const EigenResult r = Solve(p, 26, EigensolverType::Block);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  EXPECT_EQ(r.Values[0], 0.0); // deflated exactly
  Index k = 1;
  for (int l = 1; l <= 4; ++l)
  {
    for (int m = 0; m < 2 * l + 1; ++m, ++k)
    {
      EXPECT_NEAR(r.Values[k], l * (l + 1.0), 0.05 * l * (l + 1.0)) << "l = " << l << ", k = " << k;
    }
  }
  ExpectAOrthonormal(r, p.A);
}

// Two identical disconnected spheres: two exact zeros (one constant mode per component), then
// every eigenvalue of one sphere twice.
TEST(Eigensolver, BlockTwoDisconnectedSpheres)
{
  const Problem one = FiniteVolumeProblem(shapes::FibonacciSphere(2000));
  const Problem two = Doubled(one);
  const EigenResult single = Solve(one, 16, EigensolverType::Block);
  const EigenResult r = Solve(two, 32, EigensolverType::Block);
  ASSERT_TRUE(single.Outcome.Ok) << single.Outcome.Message;
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  EXPECT_EQ(r.Values[0], 0.0);
  EXPECT_EQ(r.Values[1], 0.0);
  EXPECT_GT(r.Values[2], 1.0);
  for (Index k = 1; k < 16; ++k)
  {
    // one.A.sum() is the total mass of each copy; the pair's scale is set by the doubled total.
    const double scale = std::abs(single.Values[k]) + 1.0 / two.A.sum();
    EXPECT_NEAR(r.Values[2 * k], single.Values[k], 1e-9 * scale) << k;
    EXPECT_NEAR(r.Values[2 * k + 1], single.Values[k], 1e-9 * scale) << k;
  }
  ExpectAOrthonormal(r, two.A);
}

TEST(Eigensolver, BlockIsDeterministic)
{
  const Problem p = FiniteVolumeProblem(shapes::RandomSphere(3000, 11));
  const EigenResult a = Solve(p, 20, EigensolverType::Block);
  const EigenResult b = Solve(p, 20, EigensolverType::Block);
  ASSERT_TRUE(a.Outcome.Ok && b.Outcome.Ok);
  ASSERT_EQ(a.Vectors.size(), b.Vectors.size());
  EXPECT_EQ(0, std::memcmp(a.Values.data(), b.Values.data(), sizeof(double) * a.Values.size()));
  EXPECT_EQ(0, std::memcmp(a.Vectors.data(), b.Vectors.data(), sizeof(double) * a.Vectors.size()));
}

// A schedule that runs the ranges [k step, (k + 1) step) on `threads` threads at once (k taken in
// turn), and returns false (cancelled) once `cancelAfter` ranges have run over all its calls.
ParallelFor ThreadedSchedule(Index step, int threads, int cancelAfter = -1)
{
  auto ran = std::make_shared<std::atomic<int>>(0);
  return [=](Index n, const RangeFunction& kernel)
  {
    std::atomic<Index> next(0);
    std::atomic<bool> cancelled(false);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
    {
      pool.emplace_back(
        [&]()
        {
          for (Index k = next++; k * step < n; k = next++)
          {
            if (cancelAfter >= 0 && *ran >= cancelAfter)
            {
              cancelled = true;
              return;
            }
            kernel(k * step, std::min(n, (k + 1) * step));
            ++*ran;
          }
        });
    }
    for (auto& t : pool)
    {
      t.join();
    }
    return !cancelled;
  };
}

// The block solver's products run on the caller's schedule in pieces of 1024 rows summed in their
// order: bit for bit the serial result on 3 threads with ranges of 1024 or 2048 rows; to round-off
// with ranges that split the pieces (700 rows: a piece's terms are then added in the order the
// threads take them); a schedule that cancels ends the solve with "cancelled".
TEST(Eigensolver, BlockIsIndependentOfTheSchedule)
{
  const Problem p = FiniteVolumeProblem(shapes::RandomSphere(5000, 11));
  EigenOptions options;
  options.NumberOfEigenpairs = 20;
  const EigenResult serial = SmallestEigenpairs(p.S, p.A, options);
  ASSERT_TRUE(serial.Outcome.Ok) << serial.Outcome.Message;
  for (Index step : { 1024, 2048 })
  {
    options.Schedule = ThreadedSchedule(step, 3);
    const EigenResult threaded = SmallestEigenpairs(p.S, p.A, options);
    ASSERT_TRUE(threaded.Outcome.Ok) << threaded.Outcome.Message;
    EXPECT_EQ(0,
      std::memcmp(serial.Values.data(), threaded.Values.data(), sizeof(double) * serial.Values.size()));
    EXPECT_EQ(0,
      std::memcmp(serial.Vectors.data(), threaded.Vectors.data(), sizeof(double) * serial.Vectors.size()));
  }
  options.Schedule = ThreadedSchedule(700, 3);
  const EigenResult split = SmallestEigenpairs(p.S, p.A, options);
  ASSERT_TRUE(split.Outcome.Ok) << split.Outcome.Message;
  ExpectSameValues(serial.Values, split.Values, p.A.sum());
  options.Schedule = ThreadedSchedule(1024, 2, 40);
  const EigenResult cancelled = SmallestEigenpairs(p.S, p.A, options);
  EXPECT_FALSE(cancelled.Outcome.Ok);
  EXPECT_EQ(cancelled.Outcome.Message, "cancelled");
}

TEST(Eigensolver, BlockCancelsAndReportsProgress)
{
  const Problem p = FiniteVolumeProblem(shapes::FibonacciSphere(3000));
  EigenOptions options;
  options.NumberOfEigenpairs = 20;
  int calls = 0;
  options.Abort = [&calls]() { return ++calls > 3; };
  const EigenResult cancelled = SmallestEigenpairs(p.S, p.A, options);
  EXPECT_FALSE(cancelled.Outcome.Ok);
  EXPECT_EQ(cancelled.Outcome.Message, "cancelled");
  EXPECT_EQ(calls, 4);

  ExpectProgressToOne(p, options);
}

namespace
{
// Holds `count` threads until all of them have arrived (C++17 has no std::barrier).
class Barrier
{
public:
  explicit Barrier(int count)
    : Count(count)
  {
  }

  void Wait()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    const long generation = this->Generation;
    if (++this->Arrived == this->Count)
    {
      this->Arrived = 0;
      ++this->Generation;
      this->Changed.notify_all();
      return;
    }
    this->Changed.wait(lock, [&]() { return this->Generation != generation; });
  }

private:
  std::mutex Mutex;
  std::condition_variable Changed;
  const int Count;
  int Arrived = 0;
  long Generation = 0;
};
}

// The block solver with its rows spread over processes (BlockKrylovOptions::Sum), as the
// distributed eigensolve runs it (vtkLaplaceBeltramiSlepc.cxx): three threads stand for three
// ranks holding 1000, 1100 and 900 rows of T = D^-1 (S + A / sum A)^-1 D^-1, D^-1 = (A / mean)^1/2
// (one thread solves for all three), their sums added in thread order. Every thread takes the
// same steps, so their eigenvalues agree bit for bit; lambda = (sigma + 1 / theta) / mean, sigma =
// -1 / N, agrees with the one-process solve (which deflates the constant mode) within
// ExpectSameValues's bound, since both stop at the same residual test, and the rows put together
// are A-orthonormal.
namespace
{
// The core's Collective for threads standing in for processes, each holding some of the rows:
// sums and gathers in thread order through shared slots, two barriers a call.
class ThreadCollective : public Collective
{
public:
  ThreadCollective(int thread, Barrier& barrier, std::vector<Eigen::MatrixXd>& slots)
    : Thread(thread)
    , Wall(barrier)
    , Slots(slots)
  {
  }
  bool Distributed() const override { return true; }
  Status Agree(const char* stage, const Status& local) const override
  {
    const double failed = this->Sum(Eigen::MatrixXd::Constant(1, 1, local.Ok ? 0.0 : 1.0))(0, 0);
    return failed == 0.0 ? Status::Success() : Status::Failure(std::string(stage) + " failed");
  }
  Eigen::MatrixXd Sum(const Eigen::MatrixXd& local) const override
  {
    this->Slots[this->Thread] = local;
    this->Wall.Wait();
    Eigen::MatrixXd sum = this->Slots[0];
    for (size_t q = 1; q < this->Slots.size(); ++q)
    {
      sum += this->Slots[q];
    }
    this->Wall.Wait();
    return sum;
  }
  Points Gather(const Points& local) const override
  {
    this->Slots[this->Thread] = local;
    this->Wall.Wait();
    Index columns = 0;
    for (const Eigen::MatrixXd& slot : this->Slots)
    {
      columns += slot.cols();
    }
    Points all(3, columns);
    for (Index q = 0, at = 0; q < static_cast<Index>(this->Slots.size()); ++q)
    {
      all.middleCols(at, this->Slots[q].cols()) = this->Slots[q];
      at += this->Slots[q].cols();
    }
    this->Wall.Wait();
    return all;
  }

private:
  const int Thread;
  Barrier& Wall;
  std::vector<Eigen::MatrixXd>& Slots;
};

// The core's ShiftedSolver for those threads: thread 0 factorizes and solves the whole a A + b S,
// every thread gives and takes its rows.
struct SharedFactor
{
  const SparseMatrix& S;
  const Eigen::VectorXd& A;
  Barrier& Wall;
  Eigen::SimplicialLDLT<SparseMatrix> Factor;
  Eigen::MatrixXd In, Out;
};

class ThreadSolver : public ShiftedSolver
{
public:
  ThreadSolver(SharedFactor& shared, int thread, Index first, Index rows)
    : Shared(shared)
    , Thread(thread)
    , First(first)
    , Rows(rows)
  {
  }
  Status Factor(double a, double b) override
  {
    if (this->Thread == 0)
    {
      SparseMatrix k = b * this->Shared.S;
      for (Index i = 0; i < k.rows(); ++i)
      {
        k.coeffRef(i, i) += a * this->Shared.A[i];
      }
      this->Shared.Factor.compute(k);
    }
    this->Shared.Wall.Wait();
    return this->Shared.Factor.info() == Eigen::Success ? Status::Success()
                                                          : Status::Failure("not factorized");
  }
  Status Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) override
  {
    if (this->Thread == 0)
    {
      this->Shared.In.resize(this->Shared.S.rows(), rhs.cols());
    }
    this->Shared.Wall.Wait();
    this->Shared.In.middleRows(this->First, this->Rows) = rhs;
    this->Shared.Wall.Wait();
    if (this->Thread == 0)
    {
      this->Shared.Out = this->Shared.Factor.solve(this->Shared.In);
    }
    this->Shared.Wall.Wait();
    x = this->Shared.Out.middleRows(this->First, this->Rows);
    this->Shared.Wall.Wait();
    return Status::Success();
  }

private:
  SharedFactor& Shared;
  const int Thread;
  const Index First, Rows;
};
}

// The eigensolve written once (ShiftInvertEigenpairs) with the rows spread over three threads
// standing in for processes, as the parallel module runs it (sums through the Collective, the
// factorization of S + A / sum A through a ShiftedSolver, no deflation): every thread gets the
// same eigenvalues bit for bit, they match the serial solve, the rows together are A-orthonormal
// and every vector's entry of largest magnitude is positive.
TEST(Eigensolver, BlockRowsSpreadOverProcesses)
{
  const Problem p = FiniteVolumeProblem(shapes::RandomSphere(3000, 5));
  const Index n = p.S.rows(), nev = 20;
  const EigenResult serial = Solve(p, nev, EigensolverType::Block);
  ASSERT_TRUE(serial.Outcome.Ok) << serial.Outcome.Message;

  const int threads = 3;
  const Index first[threads + 1] = { 0, 1000, 2100, 3000 };
  Barrier barrier(threads);
  std::vector<Eigen::MatrixXd> slots(threads);
  SharedFactor shared{ p.S, p.A, barrier, {}, {}, {} };
  std::vector<EigenResult> results(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    pool.emplace_back(
      [&, t]()
      {
        const Index r0 = first[t], rows = first[t + 1] - first[t];
        const ThreadCollective across(t, barrier, slots);
        ThreadSolver solver(shared, t, r0, rows);
        const PencilRows pencil(across, p.A.segment(r0, rows), n, r0);
        ScaledShiftedSolver inverse(solver, pencil);
        EigenOptions options;
        options.NumberOfEigenpairs = nev;
        results[t] = ShiftInvertEigenpairs(across, inverse, pencil, DisjointBasis{}, options);
      });
  }
  for (auto& t : pool)
  {
    t.join();
  }
  EigenResult spread;
  spread.Vectors.resize(n, nev);
  for (int t = 0; t < threads; ++t)
  {
    ASSERT_TRUE(results[t].Outcome.Ok) << results[t].Outcome.Message;
    ASSERT_EQ(results[t].Values.size(), nev);
    EXPECT_EQ(0,
      std::memcmp(results[0].Values.data(), results[t].Values.data(), sizeof(double) * nev));
    spread.Vectors.middleRows(first[t], first[t + 1] - first[t]) = results[t].Vectors;
  }
  spread.Values = results[0].Values;
  ExpectSameValues(serial.Values, spread.Values, p.A.sum());
  ExpectAOrthonormal(spread, p.A);
  for (Index j = 0; j < nev; ++j)
  {
    Index at = 0;
    spread.Vectors.col(j).cwiseAbs().maxCoeff(&at);
    EXPECT_GT(spread.Vectors(at, j), 0.0) << "j = " << j;
  }

  // Deflation is not summed over processes: refused, not silently wrong.
  BlockKrylovOptions o;
  o.NumberOfEigenpairs = nev;
  o.GlobalRows = n;
  o.Sum = [](double*, Index) {};
  DisjointBasis z;
  z.Label.assign(n, 0);
  z.Value = Eigen::VectorXd::Constant(n, 1.0 / std::sqrt(static_cast<double>(n)));
  z.Count = 1;
  const BlockOperator unused = [](const Eigen::MatrixXd& x, Eigen::MatrixXd& y) { y = x; };
  EXPECT_FALSE(BlockKrylovSchur(unused, n, z, o).Outcome.Ok);
}

TEST(Eigensolver, BlockReportsNonConvergence)
{
  const Problem p = FiniteVolumeProblem(shapes::FibonacciSphere(3000));
  EigenOptions options;
  options.NumberOfEigenpairs = 30;
  options.MaxBasis = 30 + 16;
  options.MaxIterations = 0;
  const EigenResult r = SmallestEigenpairs(p.S, p.A, options);
  EXPECT_FALSE(r.Outcome.Ok);
  EXPECT_NE(r.Outcome.Message.find("converged on"), std::string::npos) << r.Outcome.Message;
}

TEST(Eigensolver, ExceptionsBecomeFailures)
{
  const Problem p = FiniteVolumeProblem(shapes::FibonacciSphere(1000));
  for (const EigensolverType type : { EigensolverType::Block, EigensolverType::Spectra })
  {
    EigenOptions options;
    options.NumberOfEigenpairs = 10;
    options.Eigensolver = type;
    options.Abort = []() -> bool { throw std::runtime_error("from the callback"); };
    EigenResult r;
    EXPECT_NO_THROW(r = SmallestEigenpairs(p.S, p.A, options));
    EXPECT_FALSE(r.Outcome.Ok);
    EXPECT_NE(r.Outcome.Message.find("from the callback"), std::string::npos) << r.Outcome.Message;
  }
}

// ---- Spectrum slicing against a single shift ----
namespace
{
EigenResult SolveSliced(const Problem& p, Index nev, Index perSlice,
  FactorizationType factorization = FactorizationType::Automatic)
{
  EigenOptions options;
  options.NumberOfEigenpairs = nev;
  options.Factorization = factorization;
  options.PairsPerSlice = perSlice; // std::numeric_limits<Index>::max(): one shift
  return SmallestEigenpairs(p.S, p.A, options);
}

// Slice k stops when ||T y - theta y|| <= tol |theta| for T = (M - sigma_k I)^-1, so lambda is
// within about tol |lambda - sigma_k| of an eigenvalue; the accepted eigenvalues of a slice lie
// between the previous shift and the next, where |lambda - sigma_k| < 2 lambda: within 2e-10
// lambda, and the single shift within 1e-10 (lambda + 1 / sum A). ExpectSameValues' bound
// 1e-9 (|lambda| + 1 / sum A) keeps a factor 3. A missing or doubled eigenvalue moves every
// later index by one, which the clusters' gaps (far above the bound) show.
void CompareSlicedWithSingle(const Problem& p, Index nev, Index perSlice,
  FactorizationType factorization = FactorizationType::Automatic)
{
  const EigenResult single = SolveSliced(p, nev, std::numeric_limits<Index>::max());
  const EigenResult sliced = SolveSliced(p, nev, perSlice, factorization);
  ASSERT_TRUE(single.Outcome.Ok) << single.Outcome.Message;
  ASSERT_TRUE(sliced.Outcome.Ok) << sliced.Outcome.Message;
  ExpectSameValues(sliced.Values, single.Values, p.A.sum());
  ExpectAOrthonormal(sliced, p.A);
}
}

TEST(Eigensolver, SlicingMatchesSingleShift)
{
  // 200 pairs in slices of 40: five or more slices, each edge between two shifts.
  CompareSlicedWithSingle(FiniteVolumeProblem(shapes::RandomSphere(3000, 5)), 200, 40);
}

// Slices of 8 pairs cut the unit sphere's clusters of 9 (l = 4) and 11 (l = 5): every cluster
// near a slice edge is found in parts by two slices and must come out complete and orthonormal.
// Complete: every eigenvalue within 5 % of l (l + 1) (the finite-volume error at 4000 points is
// far below; the windows of consecutive l are (l + 2) / l >= 1.4 apart, so they are disjoint).
TEST(Eigensolver, SlicingSphereClustersAcrossSliceEdges)
{
  const Problem p = FiniteVolumeProblem(shapes::FibonacciSphere(4000));
  CompareSlicedWithSingle(p, 36, 8);
  const EigenResult r = SolveSliced(p, 36, 8);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  EXPECT_EQ(r.Values[0], 0.0);
  Index k = 1;
  for (int l = 1; l <= 5; ++l)
  {
    for (int m = 0; m < 2 * l + 1; ++m, ++k)
    {
      EXPECT_NEAR(r.Values[k], l * (l + 1.0), 0.05 * l * (l + 1.0)) << "l = " << l << ", k = " << k;
    }
  }
}

// The same with Eigen's SimplicialLDLT for every factorization (the inertia from its D; the
// build without CHOLMOD, or FactorizationType::SimplicialLDLT).
TEST(Eigensolver, SlicingWithEigenLDLT)
{
  CompareSlicedWithSingle(FiniteVolumeProblem(shapes::FibonacciSphere(4000)), 36, 8,
    FactorizationType::SimplicialLDLT);
}

// Two identical disconnected spheres: two exact zeros, then every eigenvalue twice, so every
// slice edge cuts a pair of equal eigenvalues or lies next to one.
TEST(Eigensolver, SlicingTwoComponents)
{
  const Problem two = Doubled(FiniteVolumeProblem(shapes::FibonacciSphere(2000)));
  CompareSlicedWithSingle(two, 60, 13);
  const EigenResult r = SolveSliced(two, 60, 13);
  ASSERT_TRUE(r.Outcome.Ok) << r.Outcome.Message;
  EXPECT_EQ(r.Values[0], 0.0);
  EXPECT_EQ(r.Values[1], 0.0);
  EXPECT_GT(r.Values[2], 1.0);
}

TEST(Eigensolver, SlicingCancelsAndReportsProgress)
{
  const Problem p = FiniteVolumeProblem(shapes::FibonacciSphere(3000));
  EigenOptions options;
  options.NumberOfEigenpairs = 60;
  options.PairsPerSlice = 20;
  // Cancelled in a later slice (the first slice alone needs more than 20 solves of 8 columns).
  int calls = 0;
  options.Abort = [&calls]() { return ++calls > 40; };
  const EigenResult cancelled = SmallestEigenpairs(p.S, p.A, options);
  EXPECT_FALSE(cancelled.Outcome.Ok);
  EXPECT_EQ(cancelled.Outcome.Message, "cancelled");
  EXPECT_EQ(calls, 41);

  ExpectProgressToOne(p, options);
}
