// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiEigenvectors
 * @brief The smallest eigenpairs of the Laplace-Beltrami operator of a raw point cloud.
 *
 * Assembles the operator chosen by OperatorType (see vtkLaplaceBeltramiOperatorAlgorithm: the
 * finite-volume operator on the local cells by default, or the paper's heat kernel) in symmetric
 * form S h = lambda A h with A = diag(AreaElement), and computes its NumberOfEigenpairs smallest
 * eigenpairs in shift-invert mode, by the block Krylov-Schur solver of the core (default) or by
 * Spectra's Lanczos solver (Eigensolver).
 *
 * Normals and area elements are taken from the input point arrays `Normals` and `AreaElement`
 * when present and valid; otherwise they are computed (see vtkLaplaceBeltramiAlgorithm) and added
 * to the output with `BoundaryPoints`. The finite-volume operator always builds the cells, for
 * their edge lengths, but uses an input `AreaElement` as its mass.
 *
 * Output port 0: the input (points, cells, all point data passed through) plus point arrays
 * `Eigenvector_000`, `Eigenvector_001`, ... (ascending eigenvalue; 000 is the constant mode
 * under the default BoundaryCondition Neumann; under Dirichlet every eigenvector is 0 on the
 * `BoundaryPoints`, see vtkLaplaceBeltramiSpectralAlgorithm), A-orthonormal
 * (sum_i A_i h_j(i) h_l(i) = delta_jl), and field data `Eigenvalues` (the eigenvalues of -Delta,
 * ascending), `OperatorType`, `AreaMethod`, `BoundaryCondition` and, for the heat kernel,
 * `KernelWidth`. Output port 1: a vtkTable with columns `Index` and `Eigenvalue`, for plotting
 * the spectrum. Eigenvalues follow the scale: a cloud scaled by s gives eigenvalues times 1/s^2.
 * The eigenvector arrays are vtkDoubleArray, or vtkFloatArray with EigenvectorPrecision Float
 * (vtkLaplaceBeltramiSpectralAlgorithm); the solver's double copy is released column by column
 * as they are written, so the eigenvectors are never held twice in full.
 * Input arrays `Eigenvector_NNN` (of an earlier run) are dropped from the output, so that the
 * family always matches `Eigenvalues`. An input `AreaElement` recorded with another AreaMethod
 * (field data `AreaMethod`) is recomputed with this filter's, with a warning.
 *
 * Cost: the operator build is O(N m); the eigensolve factorizes an N x N sparse matrix once
 * (CHOLMOD's supernodal Cholesky, or Eigen's SimplicialLDLT without it) and iterates with it:
 * the block solver solves 8 right-hand sides at a time and needs N x max(2 NumberOfEigenpairs,
 * NumberOfEigenpairs + 64) doubles for its basis, Spectra about N x 2 NumberOfEigenpairs; the
 * block solver's dense products run on the vtkSMPTools threads (the same results for any thread
 * count). Above 500 pairs the block
 * solver slices the spectrum (lboEigensolver.h; PairsPerSlice, see
 * vtkLaplaceBeltramiOperatorAlgorithm): slices of 250 pairs, each around its own shift with an
 * LDL^T factorization whose inertia proves that no eigenpair is missed or doubled; its basis is
 * then that of one slice, about N x 1270 doubles, plus the eigenvectors in the solver, which the
 * output arrays replace as they are written.
 * Progress is reported per block iteration of every slice, and Abort stops between solves.
 *
 * @sa vtkLaplaceBeltramiAreaElements vtkLaplaceBeltramiNormals vtkLaplaceBeltramiOperatorAlgorithm
 */
#ifndef vtkLaplaceBeltramiEigenvectors_h
#define vtkLaplaceBeltramiEigenvectors_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiEigenvectors
  : public vtkLaplaceBeltramiSpectralAlgorithm
{
public:
  static vtkLaplaceBeltramiEigenvectors* New();
  vtkTypeMacro(vtkLaplaceBeltramiEigenvectors, vtkLaplaceBeltramiSpectralAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How many of the smallest eigenpairs to compute (the constant mode included). Default 20,
   * range 1-10000; more than the number of points is reduced to it with a warning.
   */
  vtkSetClampMacro(NumberOfEigenpairs, int, 1, 10000);
  vtkGetMacro(NumberOfEigenpairs, int);
  ///@}

  enum EigensolverTypes
  {
    BLOCK = 0,  ///< block Krylov-Schur, 8 right-hand sides per solve (lboBlockEigensolver.h)
    SPECTRA = 1 ///< Spectra's Lanczos, one right-hand side per solve
  };

  ///@{
  /**
   * Which iterative eigensolver runs (small problems are solved densely either way). Default
   * BLOCK (0): block Krylov-Schur with multi-right-hand-side solves, locking and exact
   * deflation of the constant mode of every connected component, the default because it takes
   * about half Spectra's time or less (README, Speed: the table of the eigensolvers); SPECTRA (1):
   * Spectra's Lanczos solver, the reference. Both give the same eigenvalues to the convergence
   * tolerance.
   */
  vtkSetClampMacro(Eigensolver, int, BLOCK, SPECTRA);
  vtkGetMacro(Eigensolver, int);
  void SetEigensolverToBlock() { this->SetEigensolver(BLOCK); }
  void SetEigensolverToSpectra() { this->SetEigensolver(SPECTRA); }
  ///@}

protected:
  vtkLaplaceBeltramiEigenvectors();
  ~vtkLaplaceBeltramiEigenvectors() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  const char* GetFailurePrefix() const override { return "Cannot compute eigenvectors"; }
  /// This filter's output is the spectrum itself: Execute computes it on the whole input; the
  /// back-end runs the whole request on a distributed cloud (the distributed eigensolve of
  /// NumberOfEigenpairs pairs, DescribePiece).
  int GetPieceReach() const override { return ReachSpectrum; }
  bool PreparesGeometry() const override { return true; }
  bool ExecutesOnEmptyInput() const override { return false; }
  void DescribePiece(vtkLaplaceBeltramiPieceSettings& settings) override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  int NumberOfEigenpairs = 20;
  int Eigensolver = BLOCK;

private:
  vtkLaplaceBeltramiEigenvectors(const vtkLaplaceBeltramiEigenvectors&) = delete;
  void operator=(const vtkLaplaceBeltramiEigenvectors&) = delete;
};

#endif
