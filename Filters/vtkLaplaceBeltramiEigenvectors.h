// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiEigenvectors
 * @brief The smallest eigenpairs of the Laplace-Beltrami operator of a raw point cloud.
 *
 * Assembles the operator chosen by OperatorType (see vtkLaplaceBeltramiOperatorAlgorithm: the
 * finite-volume operator on the local cells by default, or the paper's heat kernel) in symmetric
 * form S h = lambda A h with A = diag(AreaElement), and computes its NumberOfEigenpairs smallest
 * eigenpairs with Spectra's shift-invert Lanczos solver.
 *
 * Normals and area elements are taken from the input point arrays `Normals` and `AreaElement`
 * when present and valid; otherwise they are computed (see vtkLaplaceBeltramiAlgorithm) and added
 * to the output with `BoundaryPoints`. The finite-volume operator always builds the cells, for
 * their edge lengths, but uses an input `AreaElement` as its mass.
 *
 * Output port 0: the input (points, cells, all point data passed through) plus point arrays
 * `Eigenvector_000`, `Eigenvector_001`, ... (ascending eigenvalue; 000 is the constant mode),
 * A-orthonormal (sum_i A_i h_j(i) h_l(i) = delta_jl), and field data `Eigenvalues` (the
 * eigenvalues of -Delta, ascending), `OperatorType`, `AreaMethod` and, for the heat kernel,
 * `KernelWidth`. Output port 1: a vtkTable with columns `Index` and `Eigenvalue`, for plotting
 * the spectrum. Eigenvalues follow the scale: a cloud scaled by s gives eigenvalues times 1/s^2.
 * Input arrays `Eigenvector_NNN` (of an earlier run) are dropped from the output, so that the
 * family always matches `Eigenvalues`. An input `AreaElement` recorded with another AreaMethod
 * (field data `AreaMethod`) is recomputed with this filter's, with a warning.
 *
 * Cost: the operator build is O(N m); the eigensolve factorizes an N x N sparse matrix once
 * (Eigen SimplicialLDLT) and runs Lanczos iterations with it.
 *
 * @sa vtkLaplaceBeltramiAreaElements vtkLaplaceBeltramiNormals vtkLaplaceBeltramiOperatorAlgorithm
 */
#ifndef vtkLaplaceBeltramiEigenvectors_h
#define vtkLaplaceBeltramiEigenvectors_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiEigenvectors
  : public vtkLaplaceBeltramiOperatorAlgorithm
{
public:
  static vtkLaplaceBeltramiEigenvectors* New();
  vtkTypeMacro(vtkLaplaceBeltramiEigenvectors, vtkLaplaceBeltramiOperatorAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How many of the smallest eigenpairs to compute (the constant mode included). Default 20,
   * range 1-10000; more than the number of points is reduced to it with a warning.
   */
  vtkSetClampMacro(NumberOfEigenpairs, int, 1, 10000);
  vtkGetMacro(NumberOfEigenpairs, int);
  ///@}

protected:
  vtkLaplaceBeltramiEigenvectors();
  ~vtkLaplaceBeltramiEigenvectors() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfEigenpairs = 20;

private:
  vtkLaplaceBeltramiEigenvectors(const vtkLaplaceBeltramiEigenvectors&) = delete;
  void operator=(const vtkLaplaceBeltramiEigenvectors&) = delete;
};

#endif
