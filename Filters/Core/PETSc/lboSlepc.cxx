// SPDX-License-Identifier: BSD-3-Clause
#include "lboSlepc.h"

#include <mpi.h>
#include <petscksp.h>
#include <slepcsys.h>

#include <algorithm>
#include <cmath>
#include <memory>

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

}

bool Flag(const char* name)
{
  PetscBool initialized = PETSC_FALSE;
  PetscBool set = PETSC_FALSE;
  if (PetscInitialized(&initialized) == 0 && initialized)
  {
    PetscOptionsGetBool(nullptr, nullptr, name, &set, nullptr);
  }
  return set == PETSC_TRUE;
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
  Mat BlockX = nullptr, BlockB = nullptr; // the dense blocks of the last multi-column solve
  PetscInt Rows = 0;
  PetscInt Columns = 0; // of BlockX and BlockB

  ~Implementation()
  {
    MatDestroy(&this->BlockX);
    MatDestroy(&this->BlockB);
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

  // x = M^-1 rhs: one column by KSPSolve, more by one multi-right-hand-side solve (KSPMatSolve:
  // MUMPS's and SuperLU_dist's MatMatSolve, a small multiple of one column's time), the dense
  // blocks kept for the next solve with as many columns.
  PetscErrorCode Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, KSPConvergedReason& reason)
  {
    const PetscInt columns = static_cast<PetscInt>(rhs.cols());
    x.resize(this->Rows, columns);
    reason = KSP_CONVERGED_ITS;
    if (columns == 1)
    {
      PetscCall(this->SolveColumn(rhs, x, reason));
    }
    else if (columns > 1)
    {
      PetscCall(this->SolveBlock(rhs, x, reason));
    }
    int mine = static_cast<int>(reason), all = 0; // the same verdict on every rank
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, this->Communicator);
    reason = static_cast<KSPConvergedReason>(all);
    return 0;
  }

  PetscErrorCode SolveColumn(
    const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, KSPConvergedReason& reason)
  {
    PetscScalar* data = nullptr;
    PetscCall(VecGetArray(this->B, &data));
    for (PetscInt r = 0; r < this->Rows; ++r)
    {
      data[r] = rhs(r, 0);
    }
    PetscCall(VecRestoreArray(this->B, &data));
    PetscCall(KSPSolve(this->Solver, this->B, this->X));
    PetscCall(KSPGetConvergedReason(this->Solver, &reason));
    const PetscScalar* solved = nullptr;
    PetscCall(VecGetArrayRead(this->X, &solved));
    for (PetscInt r = 0; r < this->Rows; ++r)
    {
      x(r, 0) = PetscRealPart(solved[r]);
    }
    PetscCall(VecRestoreArrayRead(this->X, &solved));
    return 0;
  }

  PetscErrorCode SolveBlock(
    const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x, KSPConvergedReason& reason)
  {
    const PetscInt columns = static_cast<PetscInt>(rhs.cols());
    if (columns != this->Columns)
    {
      PetscCall(MatDestroy(&this->BlockB));
      PetscCall(MatDestroy(&this->BlockX));
      PetscCall(MatCreateDense(this->Communicator, this->Rows, PETSC_DECIDE, PETSC_DETERMINE,
        columns, nullptr, &this->BlockB));
      PetscCall(MatCreateDense(this->Communicator, this->Rows, PETSC_DECIDE, PETSC_DETERMINE,
        columns, nullptr, &this->BlockX));
      this->Columns = columns;
    }
    PetscInt ldb = 0, ldx = 0;
    PetscCall(MatDenseGetLDA(this->BlockB, &ldb));
    PetscScalar* data = nullptr;
    PetscCall(MatDenseGetArrayWrite(this->BlockB, &data));
    for (PetscInt j = 0; j < columns; ++j)
    {
      for (PetscInt r = 0; r < this->Rows; ++r)
      {
        data[r + j * ldb] = rhs(r, j);
      }
    }
    PetscCall(MatDenseRestoreArrayWrite(this->BlockB, &data));
    PetscCall(KSPMatSolve(this->Solver, this->BlockB, this->BlockX));
    PC pc;
    PetscCall(KSPGetPC(this->Solver, &pc));
    PCFailedReason failed = PC_NOERROR;
    PetscCall(PCGetFailedReason(pc, &failed));
    reason = failed != PC_NOERROR ? KSP_DIVERGED_PC_FAILED : KSP_CONVERGED_ITS;
    PetscCall(MatDenseGetLDA(this->BlockX, &ldx));
    const PetscScalar* solved = nullptr;
    PetscCall(MatDenseGetArrayRead(this->BlockX, &solved));
    for (PetscInt j = 0; j < columns; ++j)
    {
      for (PetscInt r = 0; r < this->Rows; ++r)
      {
        x(r, j) = PetscRealPart(solved[r + j * ldx]);
      }
    }
    PetscCall(MatDenseRestoreArrayRead(this->BlockX, &solved));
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

const std::string& ProblemSolver::Info() const
{
  static const std::string none;
  return this->Solver ? this->Solver->Info : none;
}

lbo::Status ProblemSolver::Solve(const Eigen::MatrixXd& rhs, Eigen::MatrixXd& x)
{
  return this->Solver ? FromMessage(this->Solver->Solve(rhs, x))
                      : lbo::Status::Failure("the distributed linear solver was not factorized");
}
}
