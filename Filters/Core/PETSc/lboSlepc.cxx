// SPDX-License-Identifier: BSD-3-Clause
#include "lboSlepc.h"

#include "lboBlockEigensolver.h"

#include <mpi.h>
#include <slepceps.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <numeric>

namespace lbo::slepc
{
namespace
{
// PETSc and SLEPc, once per process, on `comm`; never finalised here.
PetscErrorCode Initialize(MPI_Comm comm)
{
  PetscBool initialized = PETSC_FALSE;
  PetscCall(PetscInitialized(&initialized));
  if (!initialized)
  {
    PETSC_COMM_WORLD = comm;
    PetscCall(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr));
    PetscCall(SlepcInitializeNoArguments());
    // Every matrix factorized here is symmetric positive definite, so SuperLU_dist needs no row
    // permutation for stability; its default (MC64's, computed on one rank) took a quarter to a
    // third of the factorization (README, Running in parallel). Unless PETSC_OPTIONS sets it.
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, "-mat_superlu_dist_rowperm", &set));
    if (!set)
    {
      PetscCall(PetscOptionsSetValue(nullptr, "-mat_superlu_dist_rowperm", "NOROWPERM"));
    }
  }
  else
  {
    PetscBool slepc = PETSC_FALSE;
    PetscCall(SlepcInitialized(&slepc));
    if (!slepc)
    {
      PetscCall(SlepcInitializeNoArguments());
    }
  }
  return 0;
}

// M = a A + b S of the problem's rows (MPIAIJ, this rank's rows FirstRow ... in global
// numbering; off-rank columns by their global ids), the one assembly of the eigensolve and the
// linear solves. Each entry is computed as in serial (lbo::MassPlusStiffness): b S_pq, plus
// a A_p on the diagonal, so a = 0, b = 1 gives S exactly. A row without a diagonal entry gets
// one.
PetscErrorCode Assemble(const Problem& p, MPI_Comm comm, double a, double b, Mat* m)
{
  const PetscInt local = static_cast<PetscInt>(p.Mass.size());
  const PetscInt first = static_cast<PetscInt>(p.FirstRow);
  // Preallocation: entries per row in this rank's column block and outside it.
  std::vector<PetscInt> diagonal(local, 0), offDiagonal(local, 0);
  std::vector<char> hasDiagonal(local, 0);
  for (PetscInt r = 0; r < local; ++r)
  {
    for (std::int64_t e = p.Offsets[r]; e < p.Offsets[r + 1]; ++e)
    {
      const std::int64_t c = p.Columns[e];
      (c >= first && c < first + local ? diagonal[r] : offDiagonal[r])++;
      hasDiagonal[r] = hasDiagonal[r] || c == first + r;
    }
    diagonal[r] += hasDiagonal[r] ? 0 : 1;
  }
  PetscCall(MatCreateAIJ(comm, local, local, PETSC_DETERMINE, PETSC_DETERMINE, 0, diagonal.data(),
    0, offDiagonal.data(), m));
  std::vector<PetscInt> columns;
  std::vector<PetscScalar> values;
  for (PetscInt r = 0; r < local; ++r)
  {
    const PetscInt row = first + r;
    const std::int64_t begin = p.Offsets[r], count = p.Offsets[r + 1] - begin;
    columns.assign(p.Columns.begin() + begin, p.Columns.begin() + begin + count);
    values.resize(static_cast<std::size_t>(count));
    for (std::int64_t e = 0; e < count; ++e)
    {
      values[e] = b * p.Values[begin + e];
      if (columns[e] == row)
      {
        values[e] += a * p.Mass[r];
      }
    }
    if (!hasDiagonal[r])
    {
      columns.push_back(row);
      values.push_back(a * p.Mass[r]);
    }
    PetscCall(MatSetValues(*m, 1, &row, static_cast<PetscInt>(columns.size()), columns.data(),
      values.data(), INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(*m, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*m, MAT_FINAL_ASSEMBLY));
  PetscCall(MatSetOption(*m, MAT_SYMMETRIC, PETSC_TRUE));
  if (a > 0.0 && b >= 0.0)
  {
    // a A + b S with A > 0 and S >= 0: positive definite (MUMPS's Cholesky then skips pivoting).
    PetscCall(MatSetOption(*m, MAT_SPD, PETSC_TRUE));
  }
  return 0;
}

// KSPPREONLY with a parallel direct factorization: MUMPS's Cholesky by default (on 2 ranks at 1M
// points a rank's peak memory is 0.55 times the serial run's, against 1.44 times with
// SuperLU_dist's LU, whose symbolic factorization holds the whole matrix on every rank; its
// eigensolve is 1.7 times the serial one, SuperLU_dist's 1.2 times: README, Running in
// parallel), the PC's type and solver package as PETSC_OPTIONS leave them (on `ksp`'s prefix).
PetscErrorCode DirectSolver(KSP ksp, PC* pc)
{
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PetscCall(KSPGetPC(ksp, pc));
  PetscCall(PCSetType(*pc, PCCHOLESKY));
  PetscCall(PCFactorSetMatSolverType(*pc, MATSOLVERMUMPS));
  return 0;
}

// What PC `pc` factorizes with, for the Info strings.
PetscErrorCode Describe(PC pc, std::string& info)
{
  const char* type = nullptr;
  PetscCall(PCGetType(pc, &type));
  MatSolverType solver = nullptr;
  PetscCall(PCFactorGetMatSolverType(pc, &solver));
  info = std::string(type ? type : "?") + " " + (solver ? solver : "");
  return 0;
}

std::string Failure(PetscErrorCode code, const char* who)
{
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  return std::string(who) + " failed (" + (text ? text : "unknown error") +
         "); PETSC_OPTIONS may hold a setting that does not fit";
}

// SLEPc's Krylov-Schur (one vector per shift-invert solve): `values` and this rank's rows of the
// A-orthonormal `vectors`, in SLEPc's order.
PetscErrorCode KrylovSchur(const Problem& p, Result& result, MPI_Comm comm, PetscInt& converged,
  std::vector<double>& values, Eigen::MatrixXd& vectors)
{
  const PetscInt local = static_cast<PetscInt>(p.Mass.size());
  const PetscInt first = static_cast<PetscInt>(p.FirstRow);
  Mat S, A;
  PetscCall(Assemble(p, comm, 0.0, 1.0, &S));
  PetscCall(
    MatCreateAIJ(comm, local, local, PETSC_DETERMINE, PETSC_DETERMINE, 1, nullptr, 0, nullptr, &A));
  double localMass = 0.0;
  for (PetscInt r = 0; r < local; ++r)
  {
    PetscCall(MatSetValue(A, first + r, first + r, p.Mass[r], INSERT_VALUES));
    localMass += p.Mass[r];
  }
  PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE));
  double totalMass = 0.0;
  MPI_Allreduce(&localMass, &totalMass, 1, MPI_DOUBLE, MPI_SUM, comm);

  EPS eps;
  PetscCall(EPSCreate(comm, &eps));
  PetscCall(EPSSetOperators(eps, S, A));
  PetscCall(EPSSetProblemType(eps, EPS_GHEP));
  PetscCall(EPSSetType(eps, EPSKRYLOVSCHUR));
  PetscCall(EPSSetDimensions(eps, p.Pairs, PETSC_DEFAULT, PETSC_DEFAULT));
  PetscCall(EPSSetTolerances(eps, 1e-10, 1000));
  PetscCall(EPSSetWhichEigenpairs(eps, EPS_TARGET_MAGNITUDE));
  PetscCall(EPSSetTarget(eps, totalMass > 0.0 ? -1.0 / totalMass : -1.0));
  ST st;
  PetscCall(EPSGetST(eps, &st));
  PetscCall(STSetType(st, STSINVERT));
  KSP ksp;
  PetscCall(STGetKSP(st, &ksp));
  PC pc;
  PetscCall(DirectSolver(ksp, &pc));
  PetscCall(EPSSetFromOptions(eps));
  PetscCall(EPSSolve(eps));
  PetscCall(EPSGetConverged(eps, &converged));
  std::string factorization;
  PetscCall(Describe(pc, factorization));
  result.Info = "SLEPc Krylov-Schur, shift-invert, " + factorization;
  const PetscInt count = std::min<PetscInt>(converged, p.Pairs);
  values.resize(count);
  vectors.resize(local, count);
  Vec x, y;
  PetscCall(MatCreateVecs(S, &x, &y));
  for (PetscInt j = 0; j < count; ++j)
  {
    PetscScalar lambda = 0.0;
    PetscCall(EPSGetEigenpair(eps, j, &lambda, nullptr, x, nullptr));
    values[j] = PetscRealPart(lambda);
    // A-normalise (SLEPc's B-normalisation, made explicit).
    PetscScalar norm2 = 0.0;
    PetscCall(MatMult(A, x, y));
    PetscCall(VecDot(x, y, &norm2));
    const double scale = norm2 > 0.0 ? 1.0 / std::sqrt(PetscRealPart(norm2)) : 1.0;
    const PetscScalar* data = nullptr;
    PetscCall(VecGetArrayRead(x, &data));
    for (PetscInt r = 0; r < local; ++r)
    {
      vectors(r, j) = scale * PetscRealPart(data[r]);
    }
    PetscCall(VecRestoreArrayRead(x, &data));
  }
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&y));
  PetscCall(EPSDestroy(&eps));
  PetscCall(MatDestroy(&S));
  PetscCall(MatDestroy(&A));
  return 0;
}

// The pairs in ascending order (SLEPc sorts by distance to the target, the same below the
// spectrum), each vector with the serial sign convention.
void Finish(const Problem& p, MPI_Comm comm, const std::vector<double>& values,
  const Eigen::MatrixXd& vectors, Result& result)
{
  const PetscInt local = static_cast<PetscInt>(p.Mass.size());
  const PetscInt count = static_cast<PetscInt>(values.size());
  std::vector<PetscInt> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](PetscInt a, PetscInt b) { return values[a] < values[b]; });
  result.Values.resize(count);
  result.Vectors.resize(local, count);
  for (PetscInt j = 0; j < count; ++j)
  {
    result.Values[j] = values[order[j]];
    result.Vectors.col(j) = vectors.col(order[j]);
  }
  // The serial sign convention: the entry of largest magnitude (lowest Order among equal ones)
  // is positive. Reduced as (magnitude, -order, sign) triples.
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  std::vector<double> mine(3 * count), all(3 * count * static_cast<std::size_t>(ranks));
  for (PetscInt j = 0; j < count; ++j)
  {
    double best = -1.0, sign = 1.0, key = 0.0;
    for (PetscInt r = 0; r < local; ++r)
    {
      const double a = std::abs(result.Vectors(r, j));
      const double k = static_cast<double>(p.Order[r]);
      if (a > best || (a == best && k < key))
      {
        best = a;
        key = k;
        sign = result.Vectors(r, j) < 0.0 ? -1.0 : 1.0;
      }
    }
    mine[3 * j] = best;
    mine[3 * j + 1] = key;
    mine[3 * j + 2] = sign;
  }
  MPI_Allgather(mine.data(), static_cast<int>(3 * count), MPI_DOUBLE, all.data(),
    static_cast<int>(3 * count), MPI_DOUBLE, comm);
  for (PetscInt j = 0; j < count; ++j)
  {
    double best = -1.0, key = 0.0, sign = 1.0;
    for (int q = 0; q < ranks; ++q)
    {
      const double* t = all.data() + 3 * (static_cast<std::size_t>(q) * count + j);
      if (t[0] > best || (t[0] == best && t[1] < key))
      {
        best = t[0];
        key = t[1];
        sign = t[2];
      }
    }
    if (sign < 0.0)
    {
      result.Vectors.col(j) = -result.Vectors.col(j);
    }
  }
}

// Adds `count` values over the ranks in rank order, so every rank gets the same sum bit for bit
// (the block solver's steps depend on it).
struct RankSum
{
  MPI_Comm Communicator;
  int Ranks = 1;
  std::vector<double> Buffer;

  void operator()(double* data, lbo::Index count)
  {
    this->Buffer.resize(static_cast<std::size_t>(count) * this->Ranks);
    MPI_Allgather(data, static_cast<int>(count), MPI_DOUBLE, this->Buffer.data(),
      static_cast<int>(count), MPI_DOUBLE, this->Communicator);
    for (lbo::Index i = 0; i < count; ++i)
    {
      double sum = 0.0;
      for (int q = 0; q < this->Ranks; ++q)
      {
        sum += this->Buffer[static_cast<std::size_t>(q) * count + i];
      }
      data[i] = sum;
    }
  }
};

// out = D K^-1 D in for a block of columns (D = diag(d)), one multi-right-hand-side solve with
// the factorization in `ksp` (KSPMatSolve: SuperLU_dist's and MUMPS's MatMatSolve).
PetscErrorCode ApplyBlock(KSP ksp, Mat b, Mat x, const Eigen::VectorXd& d,
  const Eigen::MatrixXd& in, Eigen::MatrixXd& out)
{
  const Eigen::Index rows = d.size();
  out.resize(rows, in.cols());
  PetscInt ldb = 0, ldx = 0;
  PetscCall(MatDenseGetLDA(b, &ldb));
  PetscScalar* data = nullptr;
  PetscCall(MatDenseGetArrayWrite(b, &data));
  for (Eigen::Index j = 0; j < in.cols(); ++j)
  {
    for (Eigen::Index r = 0; r < rows; ++r)
    {
      data[r + j * ldb] = d[r] * in(r, j);
    }
  }
  PetscCall(MatDenseRestoreArrayWrite(b, &data));
  PetscCall(KSPMatSolve(ksp, b, x));
  PetscCall(MatDenseGetLDA(x, &ldx));
  const PetscScalar* solved = nullptr;
  PetscCall(MatDenseGetArrayRead(x, &solved));
  for (Eigen::Index j = 0; j < in.cols(); ++j)
  {
    for (Eigen::Index r = 0; r < rows; ++r)
    {
      out(r, j) = d[r] * PetscRealPart(solved[r + j * ldx]);
    }
  }
  PetscCall(MatDenseRestoreArrayRead(x, &solved));
  return 0;
}

// The right-hand sides per solve: 8 as in serial, or PETSC_OPTIONS's -lbo_block_size; 0 when
// that is not an integer from 1 to 2^20 (read as text: PETSc's own parsing prints its error
// trace and goes on).
PetscInt BlockColumns()
{
  char text[64] = "";
  PetscBool set = PETSC_FALSE;
  PetscOptionsGetString(nullptr, nullptr, "-lbo_block_size", text, sizeof(text), &set);
  if (!set)
  {
    return 8;
  }
  char* end = nullptr;
  const long columns = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && columns > 0 && columns <= (1L << 20) ? columns : 0;
}

// The block solver of the serial path (lboBlockEigensolver.h, blocks of `columns`) as the
// serial path runs it (lboEigensolver.h): mass scaled to mean 1, M = D S D with D = (A / mean)^-1/2,
// shift sigma = -1 / N, T = (M - sigma I)^-1 = D^-1 (S + A / sum A)^-1 D^-1, so one parallel
// factorization of S + A / sum A (assembled as the linear solves' matrices) and a
// multi-right-hand-side solve per block; its inner products summed over the ranks in rank order.
// No deflation of the constant modes (their components are not known across the ranks): the zero
// eigenvalues come out of the iteration, as from SLEPc's. `values` ascending in lambda,
// `vectors` this rank's rows, A-orthonormal. `failure` says why the iteration stopped, if it did.
PetscErrorCode BlockKrylovSchur(const Problem& p, PetscInt columns, Result& result,
  MPI_Comm comm, std::string& failure, std::vector<double>& values, Eigen::MatrixXd& vectors)
{
  const PetscInt local = static_cast<PetscInt>(p.Mass.size());
  RankSum sum{ comm };
  MPI_Comm_size(comm, &sum.Ranks);
  double totalMass = std::accumulate(p.Mass.begin(), p.Mass.end(), 0.0);
  sum(&totalMass, 1);
  const double unit = totalMass / static_cast<double>(p.GlobalRows);
  const double sigma = -1.0 / static_cast<double>(p.GlobalRows);
  Mat K;
  PetscCall(Assemble(p, comm, 1.0 / totalMass, 1.0, &K));
  KSP ksp;
  PetscCall(KSPCreate(comm, &ksp));
  PetscCall(KSPSetOperators(ksp, K, K));
  PC pc;
  PetscCall(DirectSolver(ksp, &pc));
  PetscCall(KSPSetFromOptions(ksp));
  const double start = MPI_Wtime();
  PetscCall(KSPSetUp(ksp)); // the factorization, once
  const double factored = MPI_Wtime();
  std::string factorization;
  PetscCall(Describe(pc, factorization));
  result.Info = "block Krylov-Schur (" + std::to_string(columns) +
    " right-hand sides per solve), shift-invert, " + factorization;
  Mat b, x;
  PetscCall(MatCreateDense(comm, local, PETSC_DECIDE, PETSC_DETERMINE, columns, nullptr, &b));
  PetscCall(MatCreateDense(comm, local, PETSC_DECIDE, PETSC_DETERMINE, columns, nullptr, &x));
  Eigen::VectorXd d(local); // D^-1 = (A / mean)^1/2
  for (PetscInt r = 0; r < local; ++r)
  {
    d[r] = std::sqrt(p.Mass[r] / unit);
  }
  PetscErrorCode failed = 0;
  double solving = 0.0;
  const lbo::BlockOperator apply = [&](const Eigen::MatrixXd& in, Eigen::MatrixXd& out)
  {
    if (failed == 0)
    {
      const double t = MPI_Wtime();
      failed = ApplyBlock(ksp, b, x, d, in, out);
      solving += MPI_Wtime() - t;
    }
  };
  lbo::BlockKrylovOptions o;
  o.NumberOfEigenpairs = p.Pairs;
  o.BlockSize = columns;
  o.Tolerance = 1e-10;
  o.MaxRestarts = 1000;
  o.Sum = std::ref(sum);
  o.GlobalRows = p.GlobalRows;
  o.FirstRow = p.FirstRow;
  o.Abort = [&failed]() { return failed != 0; };
  o.Progress = p.Progress;
  lbo::BlockKrylovResult r = lbo::BlockKrylovSchur(apply, local, lbo::DisjointBasis{}, o);
  PetscBool view = PETSC_FALSE;
  PetscCall(PetscOptionsGetBool(nullptr, nullptr, "-lbo_eigensolver_view", &view, nullptr));
  if (view)
  {
    PetscCall(PetscPrintf(comm,
      "%s: factorization %.2f s, iteration %.2f s (solves %.2f s), %ld solves, %ld restarts\n",
      result.Info.c_str(), factored - start, MPI_Wtime() - factored, solving,
      static_cast<long>(r.Operations), static_cast<long>(r.Restarts)));
  }
  PetscCall(MatDestroy(&b));
  PetscCall(MatDestroy(&x));
  PetscCall(KSPDestroy(&ksp));
  PetscCall(MatDestroy(&K));
  PetscErrorCode any = failed;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, comm);
  PetscCall(any);
  if (!r.Outcome.Ok)
  {
    failure = r.Outcome.Message;
    return 0;
  }
  // As the serial path: lambda = (sigma + 1 / theta) / mean, h = D y / sqrt(mean).
  values.resize(p.Pairs);
  for (int j = 0; j < p.Pairs; ++j)
  {
    values[j] = (sigma + 1.0 / r.Values[j]) / unit;
  }
  vectors.swap(r.Vectors);
  for (PetscInt i = 0; i < local; ++i)
  {
    vectors.row(i) *= 1.0 / d[i] / std::sqrt(unit);
  }
  return 0;
}
}

std::string Solve(const Problem& problem, Result& result)
{
  MPI_Comm comm = *static_cast<MPI_Comm*>(problem.Communicator);
  if (Initialize(comm) != 0)
  {
    return "PETSc/SLEPc could not be initialised";
  }
  // The block solver unless PETSC_OPTIONS says -lbo_eigensolver krylovschur, or the problem is
  // too small for its basis (the wanted pairs and two blocks, lboBlockEigensolver.h).
  char name[32] = "block";
  PetscBool set = PETSC_FALSE;
  PetscOptionsGetString(nullptr, nullptr, "-lbo_eigensolver", name, sizeof(name), &set);
  const PetscInt columns = BlockColumns();
  if (columns == 0)
  {
    return "PETSC_OPTIONS's -lbo_block_size (right-hand sides per solve) must be an integer "
           "from 1 to 1048576";
  }
  const bool block =
    std::string(name) != "krylovschur" && problem.GlobalRows >= problem.Pairs + 2 * columns;
  std::vector<double> values;
  Eigen::MatrixXd vectors;
  if (block)
  {
    std::string failure;
    const PetscErrorCode code = BlockKrylovSchur(problem, columns, result, comm, failure, values, vectors);
    if (code != 0)
    {
      return Failure(code, "the distributed eigensolve (PETSc)");
    }
    if (!failure.empty())
    {
      result.Unconverged = true;
      return failure;
    }
  }
  else
  {
    PetscInt converged = 0;
    const PetscErrorCode code = KrylovSchur(problem, result, comm, converged, values, vectors);
    if (code != 0)
    {
      return Failure(code, "SLEPc");
    }
    if (converged < problem.Pairs)
    {
      result.Unconverged = true;
      return "SLEPc converged " + std::to_string(converged) + " of the " +
        std::to_string(problem.Pairs) + " eigenpairs";
    }
  }
  Finish(problem, comm, values, vectors, result);
  return {};
}
}

namespace lbo::slepc
{
struct LinearSolver::Implementation
{
  MPI_Comm Communicator = MPI_COMM_NULL;
  Mat M = nullptr;
  KSP Solver = nullptr;
  Vec X = nullptr, B = nullptr;
  PetscInt Rows = 0;

  ~Implementation()
  {
    VecDestroy(&this->X);
    VecDestroy(&this->B);
    KSPDestroy(&this->Solver);
    MatDestroy(&this->M);
  }

  PetscErrorCode Factor(const Problem& p, double a, double b, std::string& info)
  {
    this->Rows = static_cast<PetscInt>(p.Mass.size());
    PetscCall(Assemble(p, this->Communicator, a, b, &this->M));
    PetscCall(KSPCreate(this->Communicator, &this->Solver));
    PetscCall(KSPSetOperators(this->Solver, this->M, this->M));
    PC pc;
    PetscCall(DirectSolver(this->Solver, &pc));
    PetscCall(KSPSetFromOptions(this->Solver));
    PetscCall(KSPSetUp(this->Solver)); // the factorization, once
    PetscCall(MatCreateVecs(this->M, &this->X, &this->B));
    std::string factorization;
    PetscCall(Describe(pc, factorization));
    info = "PETSc KSP " + std::string("preonly, ") + factorization;
    return 0;
  }

  PetscErrorCode Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, KSPConvergedReason& reason)
  {
    x.resize(this->Rows, rhs.cols());
    reason = KSP_CONVERGED_ITS;
    for (Eigen::Index j = 0; j < rhs.cols(); ++j)
    {
      PetscScalar* data = nullptr;
      PetscCall(VecGetArray(this->B, &data));
      for (PetscInt r = 0; r < this->Rows; ++r)
      {
        data[r] = rhs(r, j);
      }
      PetscCall(VecRestoreArray(this->B, &data));
      PetscCall(KSPSolve(this->Solver, this->B, this->X));
      KSPConvergedReason column;
      PetscCall(KSPGetConvergedReason(this->Solver, &column));
      reason = column < 0 ? column : reason;
      const PetscScalar* solved = nullptr;
      PetscCall(VecGetArrayRead(this->X, &solved));
      for (PetscInt r = 0; r < this->Rows; ++r)
      {
        x(r, j) = PetscRealPart(solved[r]);
      }
      PetscCall(VecRestoreArrayRead(this->X, &solved));
    }
    int mine = static_cast<int>(reason), all = 0; // the same verdict on every rank
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, this->Communicator);
    reason = static_cast<KSPConvergedReason>(all);
    return 0;
  }
};

LinearSolver::LinearSolver() = default;

LinearSolver::~LinearSolver() = default;

std::string LinearSolver::Factor(const Problem& problem, double a, double b)
{
  this->Impl.reset();
  MPI_Comm comm = *static_cast<MPI_Comm*>(problem.Communicator);
  if (Initialize(comm) != 0)
  {
    return "PETSc/SLEPc could not be initialised";
  }
  auto impl = std::make_unique<Implementation>();
  impl->Communicator = comm;
  const PetscErrorCode code = impl->Factor(problem, a, b, this->Info);
  if (code != 0)
  {
    return Failure(code, "the distributed factorization (PETSc)");
  }
  this->Impl = std::move(impl);
  return {};
}

std::string LinearSolver::Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x) const
{
  if (!this->Impl)
  {
    return "the distributed linear solver was not factorized";
  }
  KSPConvergedReason reason = KSP_CONVERGED_ITS;
  const PetscErrorCode code = this->Impl->Solve(rhs, x, reason);
  if (code != 0)
  {
    return Failure(code, "the distributed solve (PETSc)");
  }
  if (reason < 0)
  {
    return std::string("the distributed solve failed (") + KSPConvergedReasons[reason] +
           "): the matrix may be singular (an area element that is not positive)";
  }
  return {};
}

namespace
{
lbo::Status FromMessage(const std::string& why)
{
  return why.empty() ? lbo::Status::Success() : lbo::Status::Failure(why);
}
}

lbo::Status ProblemSolver::Factor(double a, double b)
{
  this->Solver.reset(); // the previous factorization first: one alive at a time
  this->Solver.reset(new LinearSolver);
  return FromMessage(this->Solver->Factor(this->Rows, a, b));
}

lbo::Status ProblemSolver::Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x)
{
  return this->Solver ? FromMessage(this->Solver->Solve(rhs, x))
                      : lbo::Status::Failure("the distributed linear solver was not factorized");
}
}
