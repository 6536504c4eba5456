// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiSpectralFilter
 * @brief Spectral filtering of a point cloud's geometry (and optionally of a point array): a
 * transfer function of the Laplace-Beltrami eigenvalue applied to the eigenbasis coefficients.
 *
 * With h_0 ... h_{m-1} the first m = NumberOfBases eigenvectors (A-orthonormal, eigenvalues
 * lambda_k) and c_k = <f, h_k>_A, the coordinates f (and a selected array) become
 *   f' = sum_k T(lambda_k) c_k h_k + T_inf (f - sum_k c_k h_k)
 * (Filters/Core/lboSpectral.h), with the Transfer:
 * - LowPass (default): T = 1 below Cutoff (1 - TaperWidth), 0 above Cutoff (1 + TaperWidth), a
 *   raised cosine between; T_inf = 0. Removes noise and detail finer than the cutoff's scale
 *   without the ringing of a hard cut (the plain truncation of vtkLaplaceBeltramiReconstruction).
 * - BandGain: T = 1 + (Gain - 1) B(lambda), B the smooth box over [BandLow, BandHigh] with edges
 *   of relative half-width TaperWidth; T_inf = 1. Gain > 1 enhances or exaggerates the features
 *   of that scale, Gain < 1 attenuates them.
 * - Heat: T = exp(-Time lambda), heat diffusion (the shape after the mean-curvature-like flow of
 *   df/dt = Delta f for Time); T_inf = 0.
 * Defaults that follow the spectrum: Cutoff 0 selects lambda_{m-1} / (1 + TaperWidth) (the taper
 * ends at the last basis); BandLow 0 selects lambda_4 / (1 + TaperWidth) (the full gain from the
 * first mode above the l = 1 modes, which on a sphere are the rigid translations); BandHigh 0
 * selects lambda_{m-1} / (1 + TaperWidth); Time 0 selects 10 h^2 (h the median point spacing:
 * the heat smooths over about sqrt(4 Time) = 6 spacings). Eigenvalues scale as 1/s^2 when the
 * cloud is scaled by s, so give Cutoff, BandLow, BandHigh in squared inverse length and Time in
 * squared length.
 *
 * Method Spectral (default) takes the eigenpairs from the input (`Eigenvector_000`...,
 * `AreaElement`, field data `Eigenvalues`, as written by vtkLaplaceBeltramiEigenvectors) when it
 * has NumberOfBases of them, else computes them with this filter's operator settings. Method
 * Implicit needs no eigenpairs, for clouds too large for enough of them: Transfer Heat only, as
 * ImplicitSteps backward-Euler steps (A + (Time / steps) S) f_{j+1} = A f_j with one sparse
 * Cholesky factorization; its transfer is (1 + Time lambda / steps)^-steps, within
 * exp(-x) (exp(x^2 / (2 steps)) - 1) of exp(-x), x = Time lambda. Other transfers with the
 * Implicit method are an error, and so is BoundaryCondition Dirichlet (the implicit flow is that
 * of the Neumann operator); Method Spectral honours it through the Dirichlet eigenbasis. Then
 * LowPass and Heat give 0 on the boundary points (the Dirichlet problem's heat flow: meant for
 * functions; filtering the positions would pull the boundary to the origin), while BandGain,
 * which keeps what the basis does not hold, leaves the boundary as it was.
 *
 * Output: the input's cells and all its point data, the points replaced by the filtered ones,
 * the point array `Displacement` (filtered minus input point, 3 components), for a selected
 * array (SetInputArrayToProcess(0, ...)) also `<name>_Filtered`, and field data
 * `TransferFunction` (T(lambda_k) of every basis; Spectral method) and `FilterEigenvalues`
 * (lambda_k), or `HeatTime` (Implicit). A transfer that has not fallen below 1e-3 at the last
 * basis (LowPass, Heat) or a band that ends beyond it (BandGain) gives a warning: the
 * truncation then cuts the series hard.
 *
 * Cost: the eigenpairs (see vtkLaplaceBeltramiEigenvectors), then O(N m) per component; the
 * implicit method is one factorization and `steps` solves.
 *
 * On a cloud distributed over MPI ranks (Filters/Parallel/vtkLaplaceBeltramiMPI.h), Method
 * Spectral: the bases are the input's when every rank's piece holds them, else those of the
 * distributed eigensolve (as in vtkLaplaceBeltramiEigenvectors; needs PETSc/SLEPc in the build);
 * each rank sums the coefficients <f, h_k>_A over its own points and the ranks' sums are added in
 * rank order (the same on every rank); the eigenvalues and the median spacing behind the defaults
 * of Cutoff, BandLow, BandHigh and Time are the whole cloud's; so each rank's output is its own
 * points as in the serial output, to round-off (within a degenerate eigenvalue the eigensolve's
 * basis may differ, which changes nothing where the transfer is equal on the eigenspace). The
 * number of points of all ranks bounds NumberOfBases. Method Implicit: the owned points' rows of
 * the whole cloud's operator (as for the eigensolve) go into one distributed factorization of
 * A + (Time / steps) S (PETSc, MUMPS's Cholesky; Filters/Parallel/vtkLaplaceBeltramiMPI.h), used
 * for every step and component, with the default Time from the whole cloud's median spacing;
 * each rank's output is its own points as in the serial output, to round-off (README, Running in
 * parallel: the tables of the Spectral Filter and of its Implicit method).
 * Without PETSc/SLEPc in the build, an error says that it has no distributed linear solver.
 *
 * @sa vtkLaplaceBeltramiReconstruction vtkLaplaceBeltramiEigenvectors
 */
#ifndef vtkLaplaceBeltramiSpectralFilter_h
#define vtkLaplaceBeltramiSpectralFilter_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiSpectralFilter
  : public vtkLaplaceBeltramiSpectralAlgorithm
{
public:
  static vtkLaplaceBeltramiSpectralFilter* New();
  vtkTypeMacro(vtkLaplaceBeltramiSpectralFilter, vtkLaplaceBeltramiSpectralAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    Spectral = 0,
    Implicit = 1
  };
  enum Transfers
  {
    LowPass = 0,
    BandGain = 1,
    Heat = 2
  };

  ///@{
  /**
   * Spectral (0, default: the transfer on the eigenbasis) or Implicit (1: the heat flow by sparse
   * solves, no eigenpairs; Transfer Heat only).
   */
  vtkSetClampMacro(Method, int, Spectral, Implicit);
  vtkGetMacro(Method, int);
  void SetMethodToSpectral() { this->SetMethod(Spectral); }
  void SetMethodToImplicit() { this->SetMethod(Implicit); }
  const char* GetMethodAsString() const;
  ///@}

  ///@{
  /**
   * The transfer function: LowPass (0, default), BandGain (1) or Heat (2).
   */
  vtkSetClampMacro(Transfer, int, LowPass, Heat);
  vtkGetMacro(Transfer, int);
  void SetTransferToLowPass() { this->SetTransfer(LowPass); }
  void SetTransferToBandGain() { this->SetTransfer(BandGain); }
  void SetTransferToHeat() { this->SetTransfer(Heat); }
  const char* GetTransferAsString() const;
  ///@}

  ///@{
  /**
   * Spectral method: how many eigenvectors (the constant mode included) form the basis. Default
   * 100, range 1-10000; more than the distinct points is reduced to them.
   */
  vtkSetClampMacro(NumberOfBases, int, 1, 10000);
  vtkGetMacro(NumberOfBases, int);
  ///@}

  ///@{
  /**
   * LowPass: the eigenvalue lambda_c where T = 1/2. Default 0 (lambda_{m-1} / (1 + TaperWidth)),
   * range 0 and above.
   */
  vtkSetClampMacro(Cutoff, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Cutoff, double);
  ///@}

  ///@{
  /**
   * The relative half-width w of every smooth edge of LowPass and BandGain: an edge at lambda_0
   * runs from lambda_0 (1 - w) to lambda_0 (1 + w). Default 0.5, range 0 (a hard cut) to 0.95.
   */
  vtkSetClampMacro(TaperWidth, double, 0.0, 0.95);
  vtkGetMacro(TaperWidth, double);
  ///@}

  ///@{
  /**
   * BandGain: the lower eigenvalue of the band. Default 0 (lambda_4 / (1 + TaperWidth)), range 0
   * and above.
   */
  vtkSetClampMacro(BandLow, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BandLow, double);
  ///@}

  ///@{
  /**
   * BandGain: the upper eigenvalue of the band. Default 0 (lambda_{m-1} / (1 + TaperWidth)),
   * range 0 and above; it must exceed BandLow.
   */
  vtkSetClampMacro(BandHigh, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(BandHigh, double);
  ///@}

  ///@{
  /**
   * BandGain: the gain G of the band. Default 2 (features of the band twice as strong), range
   * 0-100.
   */
  vtkSetClampMacro(Gain, double, 0.0, 100.0);
  vtkGetMacro(Gain, double);
  ///@}

  ///@{
  /**
   * Heat: the diffusion time t, in squared coordinate units. Default 0 (10 h^2, h the median
   * point spacing), range 0 and above.
   */
  vtkSetClampMacro(Time, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /**
   * Implicit method: the number of backward-Euler steps the heat flow is split into (one
   * factorization for all). Default 1, range 1-1000; more steps follow exp(-t lambda) more
   * closely.
   */
  vtkSetClampMacro(ImplicitSteps, int, 1, 1000);
  vtkGetMacro(ImplicitSteps, int);
  ///@}

protected:
  vtkLaplaceBeltramiSpectralFilter() = default;
  ~vtkLaplaceBeltramiSpectralFilter() override = default;

  const char* GetFailurePrefix() const override { return "Cannot filter"; }
  std::string CheckSettings() override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  int Method = Spectral;
  int Transfer = LowPass;
  int NumberOfBases = 100;
  double Cutoff = 0.0;
  double TaperWidth = 0.5;
  double BandLow = 0.0;
  double BandHigh = 0.0;
  double Gain = 2.0;
  double Time = 0.0;
  int ImplicitSteps = 1;

private:
  int ExecuteSpectral(vtkLaplaceBeltramiRequest& request);
  int ExecuteImplicit(vtkLaplaceBeltramiRequest& request);

  vtkLaplaceBeltramiSpectralFilter(const vtkLaplaceBeltramiSpectralFilter&) = delete;
  void operator=(const vtkLaplaceBeltramiSpectralFilter&) = delete;
};

#endif
