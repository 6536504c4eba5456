// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiSignatures
 * @brief Spectral point signatures of a point cloud: heat kernel signature, wave kernel
 * signature and global point signature, as multi-component point arrays.
 *
 * From the first NumberOfEigenpairs eigenpairs (h_k A-orthonormal, lambda_k ascending) of the
 * Laplace-Beltrami operator (Filters/Core/lboSignatures.h has the formulas):
 * - `HeatKernelSignature` (NumberOfTimes components): HKS(x, t) = sum_k exp(-lambda_k t) h_k(x)^2
 *   (Sun, Ovsjanikov, Guibas 2009), at NumberOfTimes times log-spaced from MinimumTime to
 *   MaximumTime, by default from 4 ln 10 / lambda_{m-1} to 4 ln 10 / lambda_1. Small t see the
 *   curvature (on a surface HKS = 1/(4 pi t) + K/(12 pi) + O(t)), large t the global shape;
 *   small t need many eigenpairs (the truncation drops about exp(-lambda_m t) / (4 pi t)).
 * - `WaveKernelSignature` (NumberOfEnergies components): WKS(x, e) = sum_k h_k(x)^2 g_e(lambda_k) /
 *   sum_k g_e(lambda_k), g_e = exp(-(e - ln lambda)^2 / 2 sigma^2) (Aubry, Schlickewei, Cremers
 *   2011), at energies evenly spaced over [ln lambda_1 + 2 sigma, ln lambda_{m-1} - 2 sigma],
 *   sigma = 7 (ln lambda_{m-1} - ln lambda_1) / NumberOfEnergies.
 * - `GlobalPointSignature` (NumberOfGPSComponents components): h_k(x) / sqrt(lambda_k),
 *   k = 1, 2, ... (Rustamov 2007); the signs and the bases of repeated eigenvalues are the
 *   eigensolver's.
 * Constant modes (lambda_k <= 1e-8 lambda_{m-1}; one per connected component) are skipped by
 * the default times, WKS and GPS; HKS sums every mode. Field data: `HeatKernelTimes`,
 * `WaveKernelEnergies`, `WaveKernelSigma`.
 *
 * Scale law (checked by the tests): a cloud scaled by s has eigenvalues lambda / s^2 and
 * eigenvectors h / s, so HKS_s(x, s^2 t) = HKS(x, t) / s^2,
 * WKS_s(x, e - 2 ln s) = WKS(x, e) / s^2, GPS_s = GPS. The default times (times s^2) and
 * energies (minus 2 ln s) follow the spectrum, so the default arrays scale by 1/s^2 (HKS, WKS)
 * and 1 (GPS); multiply HKS and WKS by the total area (sum of AreaElement) for scale-invariant
 * values. Rigid motions leave everything unchanged, and isometric deformations (bending without
 * stretching) to within the operator's accuracy.
 *
 * The eigenpairs come from the input (`Eigenvector_000`..., `AreaElement` and field data
 * `Eigenvalues`, as vtkLaplaceBeltramiEigenvectors writes them) when it has NumberOfEigenpairs of
 * them, else they are computed with this filter's operator settings.
 *
 * Output: the input (points, cells, all point data) plus the three arrays.
 *
 * On a cloud distributed over MPI ranks (Filters/Parallel/vtkLaplaceBeltramiMPI.h) the eigenpairs
 * are the input's when every rank's piece holds them, else those of the distributed eigensolve
 * (as in vtkLaplaceBeltramiEigenvectors; needs PETSc/SLEPc in the build); the eigenvalues (and
 * so the default times and energies) are the whole cloud's on every rank, and the signatures are
 * per point, so each rank's output is its own points as in the serial output, to round-off.
 * Within a degenerate eigenvalue the distributed eigensolve may pick another basis of the
 * eigenspace, which changes GPS components (as any eigensolver's choice does) but not HKS or WKS
 * where their weights are equal on the eigenspace. The number of points of all ranks bounds
 * NumberOfEigenpairs.
 *
 * @sa vtkLaplaceBeltramiEigenvectors
 */
#ifndef vtkLaplaceBeltramiSignatures_h
#define vtkLaplaceBeltramiSignatures_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiSignatures
  : public vtkLaplaceBeltramiSpectralAlgorithm
{
public:
  static vtkLaplaceBeltramiSignatures* New();
  vtkTypeMacro(vtkLaplaceBeltramiSignatures, vtkLaplaceBeltramiSpectralAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How many eigenpairs (the constant mode included) the signatures sum. Default 100, range
   * 2-10000; more than the distinct points is reduced to them.
   */
  vtkSetClampMacro(NumberOfEigenpairs, int, 2, 10000);
  vtkGetMacro(NumberOfEigenpairs, int);
  ///@}

  ///@{
  /**
   * The number of heat kernel times. Default 16, range 1-1000.
   */
  vtkSetClampMacro(NumberOfTimes, int, 1, 1000);
  vtkGetMacro(NumberOfTimes, int);
  ///@}

  ///@{
  /**
   * The smallest heat kernel time, in squared coordinate units. Default 0 (4 ln 10 / lambda_{m-1}:
   * the last mode has decayed to 1e-4), range 0 and above.
   */
  vtkSetClampMacro(MinimumTime, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumTime, double);
  ///@}

  ///@{
  /**
   * The largest heat kernel time. Default 0 (4 ln 10 / lambda_1), range 0 and above; the
   * NumberOfTimes times are log-spaced from MinimumTime to MaximumTime (one time: their geometric
   * mean).
   */
  vtkSetClampMacro(MaximumTime, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumTime, double);
  ///@}

  ///@{
  /**
   * The number of wave kernel energies. Default 100 (Aubry et al.), range 1-1000.
   */
  vtkSetClampMacro(NumberOfEnergies, int, 1, 1000);
  vtkGetMacro(NumberOfEnergies, int);
  ///@}

  ///@{
  /**
   * The number of global point signature components. Default 20, range 1-10000 (at most the
   * non-constant eigenpairs).
   */
  vtkSetClampMacro(NumberOfGPSComponents, int, 1, 10000);
  vtkGetMacro(NumberOfGPSComponents, int);
  ///@}

protected:
  vtkLaplaceBeltramiSignatures() = default;
  ~vtkLaplaceBeltramiSignatures() override = default;

  const char* GetFailurePrefix() const override { return "Cannot compute signatures"; }
  std::string CheckSettings() override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  int NumberOfEigenpairs = 100;
  int NumberOfTimes = 16;
  double MinimumTime = 0.0;
  double MaximumTime = 0.0;
  int NumberOfEnergies = 100;
  int NumberOfGPSComponents = 20;

private:
  vtkLaplaceBeltramiSignatures(const vtkLaplaceBeltramiSignatures&) = delete;
  void operator=(const vtkLaplaceBeltramiSignatures&) = delete;
};

#endif
