// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiOperatorAlgorithm
 * @brief Superclass of the LaplaceBeltrami filters that assemble the operator: the choice of
 * discretisation and its settings.
 *
 * Both operators are assembled in symmetric form S h = lambda A h, -Delta = A^-1 S, with
 * A = diag(AreaElement) and S a graph Laplacian (S 1 = 0, S symmetric positive semi-definite):
 * - OperatorType FiniteVolume (default): on the local cells (see vtkLaplaceBeltramiAlgorithm),
 *   (Delta f)(p) = (1 / A_p) sum_j (l_pj / d_pj)(f_j - f_p), with l_pj the length of the cell edge
 *   on the bisector of neighbour j and d_pj its placed distance, symmetrised by the mean
 *   w_pj = (l_pj / d_pj + l_jp / d_jp) / 2; about 7 entries per row. Edges on a cell's bound
 *   carry no flux (Neumann boundary). On the unit sphere (8000 points) its eigenvalues for
 *   l = 1..5 are within 0.3 % (Fibonacci) and 0.6 % (i.i.d. random) of l(l+1).
 * - OperatorType HeatKernel: the paper's operator (Qin et al., Eq. 5),
 *   w_ij = c A_i A_j exp(-|p_i - p_j|^2 / 4t), c = 1 / (4 pi t^2) corrected for the cut-off of
 *   the kernel at |p_i - p_j|^2 = 4 t KernelSupport; about 110 entries per row at the defaults.
 *   t defaults to KernelWidthFactor times the squared median spacing (factor 1): the kernel's
 *   smoothing lowers eigenvalues by about lambda t / 3, the quadrature noise of irregular
 *   samplings grows as t shrinks, and 1 balances the two (Fibonacci sphere 2.1 %, random 4.9 %).
 *
 * The finite-volume operator is the default because it is 5-10 times more accurate on every
 * measured cloud and 15 times sparser; the heat kernel stays available as the paper's method.
 *
 * Memory: before anything is assembled, the memory of the operator (and of the eigensolve, for
 * the eigenvector filters) is estimated (Filters/Core/lboMemory.h: eigenvectors N nev doubles,
 * Lanczos basis N (2 nev + 1), the operator and its sparse factorization); a request that needs
 * more than the machine's physical memory, or than the environment variable
 * LAPLACEBELTRAMI_MEMORY_LIMIT (bytes) allows, is refused with an error giving the amount. An
 * eigensolve that does not converge is reported with the number of pairs reached.
 *
 * @sa vtkLaplaceBeltramiEigenvectors vtkLaplaceBeltramiAlgorithm
 */
#ifndef vtkLaplaceBeltramiOperatorAlgorithm_h
#define vtkLaplaceBeltramiOperatorAlgorithm_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiOperatorAlgorithm
  : public vtkLaplaceBeltramiAlgorithm
{
public:
  vtkTypeMacro(vtkLaplaceBeltramiOperatorAlgorithm, vtkLaplaceBeltramiAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OperatorTypes
  {
    HeatKernel = 0,
    FiniteVolume = 1
  };

  ///@{
  /**
   * The discretisation: HeatKernel (0, the paper's Eq. 5) or FiniteVolume (1, default).
   */
  vtkSetClampMacro(OperatorType, int, HeatKernel, FiniteVolume);
  vtkGetMacro(OperatorType, int);
  void SetOperatorTypeToHeatKernel() { this->SetOperatorType(HeatKernel); }
  void SetOperatorTypeToFiniteVolume() { this->SetOperatorType(FiniteVolume); }
  const char* GetOperatorTypeAsString() const;
  ///@}

  ///@{
  /**
   * HeatKernel only: the kernel width t, in squared coordinate units. 0 (the default) selects
   * KernelWidthFactor times the squared median point spacing.
   */
  vtkSetClampMacro(KernelWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(KernelWidth, double);
  ///@}

  ///@{
  /**
   * HeatKernel only: t in multiples of the squared median spacing when KernelWidth is 0.
   * Default 1, range 0.1-100.
   */
  vtkSetClampMacro(KernelWidthFactor, double, 0.1, 100.0);
  vtkGetMacro(KernelWidthFactor, double);
  ///@}

  ///@{
  /**
   * HeatKernel only: pairs with |p_i - p_j|^2 > 4 t KernelSupport get no weight (the kernel has
   * fallen to exp(-KernelSupport) there). Default 9, range 1-50; larger values add about
   * 12 KernelSupport t / h^2 entries per row.
   */
  vtkSetClampMacro(KernelSupport, double, 1.0, 50.0);
  vtkGetMacro(KernelSupport, double);
  ///@}

protected:
  vtkLaplaceBeltramiOperatorAlgorithm() = default;
  ~vtkLaplaceBeltramiOperatorAlgorithm() override = default;

  int OperatorType = FiniteVolume;
  double KernelWidth = 0.0;
  double KernelWidthFactor = 1.0;
  double KernelSupport = 9.0;

private:
  vtkLaplaceBeltramiOperatorAlgorithm(const vtkLaplaceBeltramiOperatorAlgorithm&) = delete;
  void operator=(const vtkLaplaceBeltramiOperatorAlgorithm&) = delete;
};

#endif
