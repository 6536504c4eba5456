// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiOperator
 * @brief Applies the Laplace-Beltrami operator of a point cloud to a point array, and to the
 * coordinates for the mean curvature.
 *
 * Assembles the operator chosen by OperatorType (see vtkLaplaceBeltramiOperatorAlgorithm) and
 * computes Delta f = -A^-1 S f for the point array selected with SetInputArrayToProcess(0, ...)
 * (any number of components; each is processed on its own), adding `<name>_Laplacian`.
 *
 * Pointwise finite volume: the plain finite-volume Delta f is exact only where the tangential
 * Hessian of f is isotropic, and on irregular cells its pointwise error does not vanish as the
 * cloud is refined (it averages out, which is why its spectrum converges). With Smoothing on (the
 * default) the finite-volume result is averaged once with an area-weighted, row-normalised
 * Gaussian of width t_s = SmoothingWidthFactor * h^2 (h the median spacing), which makes it
 * convergent: on random clouds it removes most of the pointwise error, at the price of a
 * smoothing bias of about lambda t_s, small next to it; that is why it is on by default (README,
 * Accuracy: the first table, the rows on Delta x, Delta x^2 and Smoothing). Smoothing is not
 * applied to the heat kernel, which is smooth already.
 *
 * With ComputeMeanCurvature on (default) the operator is also applied to the coordinates:
 * Delta x = -2 H n, so the filter adds `MeanCurvatureNormal` (-Delta x / 2, 3 components) and
 * `MeanCurvature` (H = -Delta x . n / 2, signed by the normals: 1 on the unit sphere with outward
 * normals), and the field data `MeanCurvatureColorRange`, [-m, m] with m the 98th percentile of
 * |H| over the points with area: the plugin first colours the output on it, because on a scan a
 * few extreme points (rims, noise) would set the full range and leave the rest white. On a
 * distributed cloud each rank records its own piece's range.
 *
 * Normals and area elements come from the input `Normals` and `AreaElement` when present, else
 * they are computed and added, as in vtkLaplaceBeltramiEigenvectors. All input arrays pass
 * through.
 *
 * The selected array must be a numeric point array with one tuple per point: a cell array, a
 * string array, a name the input does not have, or an array of another length gives one error
 * naming the cause (with the names of the point arrays there are). Selecting by attribute (the
 * default: the active scalars) selects nothing when the input has no such attribute.
 *
 * @sa vtkLaplaceBeltramiEigenvectors vtkLaplaceBeltramiOperatorAlgorithm
 */
#ifndef vtkLaplaceBeltramiOperator_h
#define vtkLaplaceBeltramiOperator_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiOperator
  : public vtkLaplaceBeltramiOperatorAlgorithm
{
public:
  static vtkLaplaceBeltramiOperator* New();
  vtkTypeMacro(vtkLaplaceBeltramiOperator, vtkLaplaceBeltramiOperatorAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Also apply the operator to the coordinates and add MeanCurvature and MeanCurvatureNormal.
   * Default on.
   */
  vtkSetMacro(ComputeMeanCurvature, bool);
  vtkGetMacro(ComputeMeanCurvature, bool);
  vtkBooleanMacro(ComputeMeanCurvature, bool);
  ///@}

  ///@{
  /**
   * FiniteVolume only: average the result once with a Gaussian of width
   * SmoothingWidthFactor * h^2 (the pointwise mode). Default on.
   */
  vtkSetMacro(Smoothing, bool);
  vtkGetMacro(Smoothing, bool);
  vtkBooleanMacro(Smoothing, bool);
  ///@}

  ///@{
  /**
   * The smoothing width t_s in multiples of the squared median spacing. Default 1, range 0.1-10:
   * wider removes more of the cell-to-cell error on irregular clouds and adds more bias; 1 is the
   * best on random clouds and costs little on uniform ones (README, Accuracy: the first table,
   * the row on SmoothingWidthFactor).
   */
  vtkSetClampMacro(SmoothingWidthFactor, double, 0.1, 10.0);
  vtkGetMacro(SmoothingWidthFactor, double);
  ///@}

  ///@{
  /**
   * Also add the stiffness matrix S in compressed-row form as field data: `StiffnessRowOffsets`
   * (M + 1 ids), `StiffnessColumns` (ids) and `StiffnessValues` (doubles), and per row the input
   * point it stands for, `StiffnessPointIds` (ids), and its mass, `StiffnessMass` (doubles). S is
   * symmetric and -Delta = A^-1 S with A = diag(StiffnessMass), so for example in SciPy
   * `scipy.sparse.csr_matrix((values, columns, offsets))` rebuilds it, acting on f at the points
   * `f[StiffnessPointIds]`. The rows are the distinct points: M = N and StiffnessMass =
   * AreaElement unless points coincide (a group of coincident points is one row, whose mass is
   * the sum of their AreaElement) or outliers were detached (no row; AreaElement 0).
   * `StiffnessFirstRow` and `StiffnessGlobalRows` (one id each) say where these rows sit in the
   * whole cloud's S: 0 and M here; on a cloud distributed over MPI ranks each rank exports its
   * own rows (the groups whose point of lowest global id it owns), their columns in the global
   * numbering and StiffnessPointIds as global ids, so the ranks' rows together are the serial S
   * (the MPI test checks them entry by entry). Default off.
   */
  vtkSetMacro(ExportOperator, bool);
  vtkGetMacro(ExportOperator, bool);
  vtkBooleanMacro(ExportOperator, bool);
  ///@}

protected:
  vtkLaplaceBeltramiOperator();
  ~vtkLaplaceBeltramiOperator() override = default;

  int GetPieceReach() const override { return ReachOperator; }
  const char* GetFailurePrefix() const override { return "Cannot apply the operator"; }
  std::string CheckSettings() override;
  void DescribePiece(vtkLaplaceBeltramiPieceSettings& settings) override;
  std::string CheckInput(vtkLaplaceBeltramiRequest& request) override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  bool ComputeMeanCurvature = true;
  bool Smoothing = true;
  double SmoothingWidthFactor = 1.0;
  bool ExportOperator = false;

private:
  vtkLaplaceBeltramiOperator(const vtkLaplaceBeltramiOperator&) = delete;
  void operator=(const vtkLaplaceBeltramiOperator&) = delete;
};

#endif
