// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiOperatorAlgorithm
 * @brief Superclass of the LaplaceBeltrami filters that assemble the operator: the choice of
 * discretisation and its settings.
 *
 * Both operators are assembled in symmetric form S h = lambda A h, -Delta = A^-1 S, with
 * A = diag(AreaElement) and S a graph Laplacian (S 1 = 0, S symmetric positive semi-definite):
 * - OperatorType FiniteVolume (the default, through FromInput): on the local cells (see
 *   vtkLaplaceBeltramiAlgorithm), (Delta f)(p) = (1 / A_p) sum_j (l_pj / d_pj)(f_j - f_p), with
 *   l_pj the length of the cell edge on the bisector of neighbour j and d_pj its placed distance,
 *   symmetrised by the mean
 *   w_pj = (l_pj / d_pj + l_jp / d_jp) / 2; about 7 entries per row. Edges on a cell's bound
 *   carry no flux (Neumann boundary). On the unit sphere its eigenvalues are the closest to
 *   l(l+1) of the operators here, on uniform, random and non-uniform samplings (README,
 *   Accuracy: the first table).
 * - OperatorType HeatKernel: the paper's operator (Qin et al., Eq. 5),
 *   w_ij = c A_i A_j exp(-|p_i - p_j|^2 / 4t), c = 1 / (4 pi t^2) corrected for the cut-off of
 *   the kernel at |p_i - p_j|^2 = 4 t KernelSupport; about 110 entries per row at the defaults.
 *   t defaults to KernelWidthFactor times the squared median spacing (factor 1): the kernel's
 *   smoothing lowers eigenvalues by about lambda t / 3, the quadrature error of irregular
 *   samplings grows as t shrinks, and 1 balances the two (README, Accuracy: the table of the
 *   heat kernel's width). Two refinements make it hold on irregular clouds
 *   (Filters/Core/lboHeatKernel.h has the derivations):
 *   AdaptiveKernelWidth gives every point its own t from its local spacing (smoothed over the
 *   kernel radius; pair width the harmonic mean), and NormalizeKernel takes c per point from the
 *   samples so that every row is exact on quadratics. Both are on by default because they make
 *   the spectrum markedly more accurate on random and non-uniform samplings and leave it and
 *   Delta f as they were on uniform ones (README, Accuracy: the first table, the columns "the
 *   paper's t and c" and "HeatKernel + AVD"). Both off give the paper's operator exactly.
 *   CreaseAwareDistance (off by default) measures pairs along a two-segment path through the
 *   surface near their midpoint instead of the straight line: on folded squares it cuts the
 *   Delta f error along the crease and the spectrum's drift from the flat square, but on smooth
 *   and noisy surfaces it is slightly worse (the nearest sample's normal jitters the path), so it
 *   is left to the user (README, Accuracy: the first table, the column "crease-aware").
 *
 * The finite-volume operator is the default because its spectrum is several times more accurate
 * than the heat kernel's on spheres, tori and real scans and as accurate on sharp folds, and it
 * is far sparser (about 7 entries per row against 110); the heat kernel stays available as the
 * paper's method, and is the more accurate pointwise next to sharp creases (README, Accuracy).
 *
 * Memory: before anything is assembled, the memory of the operator (and of the eigensolve, for
 * the eigenvector filters) is estimated (Filters/Core/lboMemory.h: the eigenvectors twice,
 * 2 N nev doubles, plus the output arrays; the block solver's Krylov basis and two blocks,
 * N (max(2 nev, nev + 64) + 16) doubles, with spectrum slicing that of one slice; Spectra's
 * N max(2 nev + 1, nev + 20); the operator and its sparse factorization);
 * a request that needs more than the machine's physical memory, or than the environment variable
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
    FromInput = -1,
    HeatKernel = 0,
    FiniteVolume = 1
  };

  ///@{
  /**
   * The discretisation: FromInput (-1, default), HeatKernel (0, the paper's Eq. 5) or
   * FiniteVolume (1). FromInput takes the type the input's arrays were recorded with (field data
   * `OperatorType`), so that a choice made upstream flows down a chain, and FiniteVolume when the
   * input records none: it is the more accurate of the two on every cloud README measures.
   * GetOperatorTypeInUse() gives the type of the last request.
   */
  vtkSetClampMacro(OperatorType, int, FromInput, FiniteVolume);
  vtkGetMacro(OperatorType, int);
  void SetOperatorTypeToFromInput() { this->SetOperatorType(FromInput); }
  void SetOperatorTypeToHeatKernel() { this->SetOperatorType(HeatKernel); }
  void SetOperatorTypeToFiniteVolume() { this->SetOperatorType(FiniteVolume); }
  const char* GetOperatorTypeAsString() const { return GetOperatorTypeName(this->OperatorType); }
  int GetOperatorTypeInUse() const { return this->OperatorTypeInUse; }
  const char* GetOperatorTypeInUseAsString() const
  {
    return GetOperatorTypeName(this->OperatorTypeInUse);
  }
  static const char* GetOperatorTypeName(int type);
  ///@}

  ///@{
  /**
   * HeatKernel only: the kernel width t, in squared coordinate units, the same for every point.
   * 0 (the default) selects KernelWidthFactor times the squared point spacing: per point with
   * AdaptiveKernelWidth, else the median one. The field data array KernelWidth of the output
   * holds the t used (the median one with AdaptiveKernelWidth). A t set here must lie between
   * h^2 / 100 (h the median spacing; below it no neighbour gets a weight above exp(-25)) and
   * 100 D^2 (D the bounding-box diagonal; above it every pair weighs alike): otherwise, and for
   * NaN, the filter stops with an error naming KernelWidth.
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

  ///@{
  /**
   * HeatKernel only, when KernelWidth is 0: one kernel width per point, KernelWidthFactor times
   * its squared local spacing (smoothed over the kernel radius), instead of one for the whole
   * cloud. Default on; off gives the paper's single t.
   */
  vtkSetMacro(AdaptiveKernelWidth, vtkTypeBool);
  vtkGetMacro(AdaptiveKernelWidth, vtkTypeBool);
  vtkBooleanMacro(AdaptiveKernelWidth, vtkTypeBool);
  ///@}

  ///@{
  /**
   * HeatKernel only: the kernel's constant c per point from the samples, so that the operator is
   * exact on quadratic functions at every point (kept within 15 % of the analytic value, which
   * is used at boundaries). Default on; off gives the paper's analytic c.
   */
  vtkSetMacro(NormalizeKernel, vtkTypeBool);
  vtkGetMacro(NormalizeKernel, vtkTypeBool);
  vtkBooleanMacro(NormalizeKernel, vtkTypeBool);
  ///@}

  ///@{
  /**
   * HeatKernel only: the distance of a pair is the length of the path through the midpoint
   * projected on the tangent plane of the sample nearest to it, which follows the surface
   * across sharp creases where the straight line cuts them. Uses the normals (the input's
   * "Normals" or estimated ones) and one extra neighbour query per pair. Default off: it helps
   * at sharp creases and costs a little accuracy on smooth and noisy surfaces (see the class
   * description).
   */
  vtkSetMacro(CreaseAwareDistance, vtkTypeBool);
  vtkGetMacro(CreaseAwareDistance, vtkTypeBool);
  vtkBooleanMacro(CreaseAwareDistance, vtkTypeBool);
  ///@}

protected:
  vtkLaplaceBeltramiOperatorAlgorithm() = default;
  ~vtkLaplaceBeltramiOperatorAlgorithm() override = default;

  std::string CheckSettings() override;
  void ResolveSettings(vtkFieldData* recorded) override;
  void RecordSettings(vtkFieldData* fd, bool cells, double kernelWidth) override;

  int OperatorType = FromInput;
  int OperatorTypeInUse = FiniteVolume;
  double KernelWidth = 0.0;
  double KernelWidthFactor = 1.0;
  double KernelSupport = 9.0;
  vtkTypeBool AdaptiveKernelWidth = 1;
  vtkTypeBool NormalizeKernel = 1;
  vtkTypeBool CreaseAwareDistance = 0;

private:
  vtkLaplaceBeltramiOperatorAlgorithm(const vtkLaplaceBeltramiOperatorAlgorithm&) = delete;
  void operator=(const vtkLaplaceBeltramiOperatorAlgorithm&) = delete;
};

#endif
