// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLaplaceBeltramiSlepc.h"

#include <mpi.h>
#include <slepceps.h>

#include <algorithm>
#include <cmath>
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

PetscErrorCode Run(const Problem& p, Result& result, MPI_Comm comm, PetscInt& converged)
{
  const PetscInt local = static_cast<PetscInt>(p.Mass.size());
  const PetscInt first = static_cast<PetscInt>(p.FirstRow);
  // Preallocation: entries per row in this rank's column block and outside it.
  std::vector<PetscInt> diagonal(local, 0), offDiagonal(local, 0);
  for (PetscInt r = 0; r < local; ++r)
  {
    for (std::int64_t e = p.Offsets[r]; e < p.Offsets[r + 1]; ++e)
    {
      const std::int64_t c = p.Columns[e];
      (c >= first && c < first + local ? diagonal[r] : offDiagonal[r])++;
    }
  }
  Mat S, A;
  PetscCall(MatCreateAIJ(comm, local, local, PETSC_DETERMINE, PETSC_DETERMINE, 0, diagonal.data(),
    0, offDiagonal.data(), &S));
  PetscCall(
    MatCreateAIJ(comm, local, local, PETSC_DETERMINE, PETSC_DETERMINE, 1, nullptr, 0, nullptr, &A));
  std::vector<PetscInt> columns;
  double localMass = 0.0;
  for (PetscInt r = 0; r < local; ++r)
  {
    const PetscInt row = first + r;
    const std::int64_t begin = p.Offsets[r], count = p.Offsets[r + 1] - begin;
    columns.assign(p.Columns.begin() + begin, p.Columns.begin() + begin + count);
    PetscCall(MatSetValues(S, 1, &row, static_cast<PetscInt>(count), columns.data(),
      p.Values.data() + begin, INSERT_VALUES));
    PetscCall(MatSetValue(A, row, row, p.Mass[r], INSERT_VALUES));
    localMass += p.Mass[r];
  }
  PetscCall(MatAssemblyBegin(S, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(S, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatSetOption(S, MAT_SYMMETRIC, PETSC_TRUE));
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
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PC pc;
  PetscCall(KSPGetPC(ksp, &pc));
  // SuperLU_dist's LU: 3.3 times faster than MUMPS's Cholesky on 2 ranks at 30 000 points
  // (README, Running in parallel).
  PetscCall(PCSetType(pc, PCLU));
  PetscCall(PCFactorSetMatSolverType(pc, MATSOLVERSUPERLU_DIST));
  PetscCall(EPSSetFromOptions(eps));
  PetscCall(EPSSolve(eps));
  PetscCall(EPSGetConverged(eps, &converged));
  {
    const char* type = nullptr;
    PetscCall(PCGetType(pc, &type));
    MatSolverType solver = nullptr;
    PetscCall(PCFactorGetMatSolverType(pc, &solver));
    result.Info = std::string("SLEPc Krylov-Schur, shift-invert, ") + (type ? type : "?") + " " +
                  (solver ? solver : "");
  }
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
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    return std::string("SLEPc failed (") + (text ? text : "unknown error") +
           "); PETSC_OPTIONS may hold a setting that does not fit";
  }
  if (converged < problem.Pairs)
  {
    return "SLEPc converged " + std::to_string(converged) + " of the " +
           std::to_string(problem.Pairs) + " eigenpairs";
  }
  return {};
}
}
