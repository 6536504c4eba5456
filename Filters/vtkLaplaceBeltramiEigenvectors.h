// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiEigenvectors
 * @brief The smallest eigenpairs of the Laplace-Beltrami operator of a raw point cloud.
 *
 * Assembles the heat-kernel operator of Eq. 5 of Qin et al. (AVD), in symmetric form
 * S h = lambda A h with A = diag(AreaElement) and, for neighbours i != j,
 * w_ij = c A_i A_j exp(-|p_i - p_j|^2 / 4t), S_ij = -w_ij, S_ii = sum_j w_ij,
 * so that -Delta = A^-1 S, and computes its NumberOfEigenpairs smallest eigenpairs with Spectra's
 * shift-invert Lanczos solver. c = 1 / (4 pi t^2), corrected for the kernel's cut-off at
 * |p_i - p_j|^2 = 4 t KernelSupport so that the operator is exact on quadratics in the plane.
 *
 * The area elements and normals are taken from the input point arrays `AreaElement` and
 * `Normals` when they are present and valid; otherwise they are computed as
 * vtkLaplaceBeltramiAreaElements and vtkLaplaceBeltramiNormals do (with this filter's
 * NumberOfNeighbors, Radius and RadiusFactor) and added to the output.
 *
 * Kernel width: t defaults to KernelWidthFactor * h^2 with h the median local point spacing
 * (h = r_k sqrt(pi / (k + 1/2)), r_k the k-th neighbour distance), so it follows the scale of the
 * data: a cloud scaled by s gives eigenvalues scaled by 1/s^2. The factor 1 balances the two
 * errors of the heat kernel: the smoothing bias, which grows with t (eigenvalues come out low by
 * about lambda t / 3), and the quadrature noise of irregular samplings, which grows as t shrinks.
 * Measured on the unit sphere with 8000 points (max relative error of eigenvalues l = 1..5):
 * Fibonacci 2.1 %, i.i.d. random 4.9 %. About 110 matrix entries per row at the defaults.
 *
 * Output port 0: the input (points, cells, all point data passed through) plus point arrays
 * `Eigenvector_000`, `Eigenvector_001`, ... (ascending eigenvalue; 000 is the constant mode),
 * A-orthonormal (sum_i A_i h_j(i) h_l(i) = delta_jl), and field data `Eigenvalues` (the
 * eigenvalues of -Delta, ascending) and `KernelWidth` (t used). Output port 1: a vtkTable with
 * columns `Index` and `Eigenvalue`, for plotting the spectrum.
 *
 * Cost: the operator build is O(N m) with m about 110; the eigensolve factorizes an N x N sparse
 * matrix once (Eigen SimplicialLDLT) and runs Lanczos iterations with it.
 *
 * @sa vtkLaplaceBeltramiAreaElements vtkLaplaceBeltramiNormals
 */
#ifndef vtkLaplaceBeltramiEigenvectors_h
#define vtkLaplaceBeltramiEigenvectors_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkPointSetAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiEigenvectors : public vtkPointSetAlgorithm
{
public:
  static vtkLaplaceBeltramiEigenvectors* New();
  vtkTypeMacro(vtkLaplaceBeltramiEigenvectors, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How many of the smallest eigenpairs to compute (the constant mode included). Default 20,
   * range 1-10000; more than the number of points is reduced to it with a warning.
   */
  vtkSetClampMacro(NumberOfEigenpairs, int, 1, 10000);
  vtkGetMacro(NumberOfEigenpairs, int);
  ///@}

  ///@{
  /**
   * The number k of nearest neighbours for the normals, the area elements and the local
   * spacing, when they are computed. Default 20, range 3-1000.
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 3, 1000);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /**
   * The area-element neighbourhood radius delta in coordinate units; 0 (the default) selects
   * RadiusFactor times the local spacing. See vtkLaplaceBeltramiAreaElements.
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * delta in multiples of the local spacing when Radius is 0. Default 3, range 1-20.
   */
  vtkSetClampMacro(RadiusFactor, double, 1.0, 20.0);
  vtkGetMacro(RadiusFactor, double);
  ///@}

  ///@{
  /**
   * The heat kernel width t, in squared coordinate units. 0 (the default) selects
   * KernelWidthFactor * h^2, h the median point spacing.
   */
  vtkSetClampMacro(KernelWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(KernelWidth, double);
  ///@}

  ///@{
  /**
   * t in multiples of the squared median spacing when KernelWidth is 0. Default 1, range
   * 0.1-100.
   */
  vtkSetClampMacro(KernelWidthFactor, double, 0.1, 100.0);
  vtkGetMacro(KernelWidthFactor, double);
  ///@}

  ///@{
  /**
   * Where the kernel is cut off: pairs with |p_i - p_j|^2 > 4 t KernelSupport get no weight
   * (the kernel has fallen to exp(-KernelSupport) there). Default 9, range 1-50. Larger values
   * add entries (about 12 KernelSupport t / h^2 per row) and cost.
   */
  vtkSetClampMacro(KernelSupport, double, 1.0, 50.0);
  vtkGetMacro(KernelSupport, double);
  ///@}

protected:
  vtkLaplaceBeltramiEigenvectors();
  ~vtkLaplaceBeltramiEigenvectors() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfEigenpairs = 20;
  int NumberOfNeighbors = 20;
  double Radius = 0.0;
  double RadiusFactor = 3.0;
  double KernelWidth = 0.0;
  double KernelWidthFactor = 1.0;
  double KernelSupport = 9.0;

private:
  vtkLaplaceBeltramiEigenvectors(const vtkLaplaceBeltramiEigenvectors&) = delete;
  void operator=(const vtkLaplaceBeltramiEigenvectors&) = delete;
};

#endif
