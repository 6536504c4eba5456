// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiReconstruction
 * @brief Spectral reconstruction of a point cloud (and optionally of a point array) from the
 * first eigenvectors of its Laplace-Beltrami operator (Qin et al., Eq. 18).
 *
 * With h_0 ... h_{m-1} the first m = NumberOfBases eigenvectors, A-orthonormal, a function f on
 * the points is replaced by its A-orthogonal projection sum_k <f, h_k>_A h_k, with
 * <f, g>_A = sum_i A_i f_i g_i. Few bases keep the coarse shape (a low-pass filter of the
 * geometry); all N bases reproduce the input exactly.
 *
 * The eigenvectors are taken from the input arrays `Eigenvector_000` ... and `AreaElement` when
 * the input holds at least NumberOfBases of them (the output of vtkLaplaceBeltramiEigenvectors);
 * otherwise they are computed with this filter's operator settings. They are also computed, with a
 * warning naming both, when the input's field data records another OperatorType or AreaMethod
 * than this filter's. Computed bases are held once (the solver's result, projected in place; a
 * second copy only when coincident points make the input points differ from the distinct ones),
 * never as output arrays, so large NumberOfBases need no upstream vtkLaplaceBeltramiEigenvectors
 * (above 500 they come by spectrum slicing, PairsPerSlice). The selected array follows the rules
 * of vtkLaplaceBeltramiOperator (a numeric point array with one tuple per point, else an error
 * naming the cause).
 *
 * Output: the input's cells and all its point data, with the points replaced by the
 * reconstruction, plus the point array `ReconstructionError` (distance from each reconstructed
 * point to its input point). With an array selected by SetInputArrayToProcess(0, ...), that
 * array is reconstructed too and added as `<name>_Reconstruction`.
 *
 * On a cloud distributed over MPI ranks (Filters/Parallel/vtkLaplaceBeltramiMPI.h) the bases are
 * the input's when every rank's piece holds them, else those of the distributed eigensolve (as in
 * vtkLaplaceBeltramiEigenvectors; needs PETSc/SLEPc in the build); each rank sums the
 * coefficients <f, h_k>_A over its own points, the ranks' sums are added in rank order (the same
 * on every rank), and each rank's output is its own points as in the serial output, to
 * round-off. The number of points of all ranks then bounds NumberOfBases.
 *
 * BoundaryCondition must be Neumann (the default): a Dirichlet basis is 0 on the boundary
 * points, so it cannot rebuild their positions; the filter refuses it with an error.
 *
 * @sa vtkLaplaceBeltramiEigenvectors
 */
#ifndef vtkLaplaceBeltramiReconstruction_h
#define vtkLaplaceBeltramiReconstruction_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiSpectralAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiReconstruction
  : public vtkLaplaceBeltramiSpectralAlgorithm
{
public:
  static vtkLaplaceBeltramiReconstruction* New();
  vtkTypeMacro(vtkLaplaceBeltramiReconstruction, vtkLaplaceBeltramiSpectralAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * How many eigenvectors (the constant mode included) span the reconstruction. Default 50,
   * range 1-10000; more than the number of (distinct) points is reduced to it, with a warning
   * when the bases are computed.
   */
  vtkSetClampMacro(NumberOfBases, int, 1, 10000);
  vtkGetMacro(NumberOfBases, int);
  ///@}

protected:
  vtkLaplaceBeltramiReconstruction() = default;
  ~vtkLaplaceBeltramiReconstruction() override = default;

  const char* GetFailurePrefix() const override { return "Cannot reconstruct"; }
  std::string CheckSettings() override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  int NumberOfBases = 50;

private:
  vtkLaplaceBeltramiReconstruction(const vtkLaplaceBeltramiReconstruction&) = delete;
  void operator=(const vtkLaplaceBeltramiReconstruction&) = delete;
};

#endif
