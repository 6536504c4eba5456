// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSlepc.h"

#include <mpi.h>
#include <slepceps.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

namespace vtkLaplaceBeltramiSlepc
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
  return 0;
}

// KSPPREONLY with a parallel direct factorization: SuperLU_dist's LU by default (3.3 times
// faster than MUMPS's Cholesky on 2 ranks at 30 000 points, README, Running in parallel), the
// PC's type and solver package as PETSC_OPTIONS leave them (on `ksp`'s prefix).
PetscErrorCode DirectSolver(KSP ksp, PC* pc)
{
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PetscCall(KSPGetPC(ksp, pc));
  PetscCall(PCSetType(*pc, PCLU));
  PetscCall(PCFactorSetMatSolverType(*pc, MATSOLVERSUPERLU_DIST));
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

PetscErrorCode Run(const Problem& p, Result& result, MPI_Comm comm, PetscInt& converged)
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
  std::vector<double> values(count);
  Eigen::MatrixXd vectors(local, count);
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

  // Ascending order (SLEPc sorts by distance to the target, the same below the spectrum).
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
  PetscInt converged = 0;
  const PetscErrorCode code = Run(problem, result, comm, converged);
  if (code != 0)
  {
    return Failure(code, "SLEPc");
  }
  if (converged < problem.Pairs)
  {
    return "SLEPc converged " + std::to_string(converged) + " of the " +
           std::to_string(problem.Pairs) + " eigenpairs";
  }
  return {};
}
}

namespace vtkLaplaceBeltramiSlepc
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
}
