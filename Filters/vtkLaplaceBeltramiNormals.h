// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiNormals
 * @brief Unit normals of a raw point cloud: PCA, a robust refinement, consistent orientation.
 *
 * For every point p:
 * 1. PCA over p and its NumberOfNeighbors nearest neighbours [Pauly, Gross, Kobbelt 2002];
 * 2. with RobustIterations > 0 (default 0), an iteratively reweighted plane fit, in the spirit
 *    of the mean-shift refinement the paper cites (section 3.5): neighbours far from p's current
 *    tangent plane (across a crease, outliers) get weights exp(-(r / sigma)^2) with
 *    sigma = RobustScale times the local spacing, until the normal stops moving. Measured on a
 *    41 x 41 square folded by 70 / 90 / 120 degrees, the worst normal error 1.5 spacings or more
 *    from the crease falls from 7 / 17 / 65 degrees (PCA) to 0.9 / 0.7 / 1.2 degrees. It does
 *    not help against plain noise: on a unit sphere of 8000 points with radial noise of 0.5 % /
 *    1 % of the radius the mean error is 1.58 / 3.88 degrees against 1.54 / 3.11 for PCA (set
 *    RobustScale to 0.75 for 1.55 / 3.31, at some cost at creases). It is off by default because
 *    at the crease itself it picks one face, where the PCA bisector is the better tangent plane
 *    for the cells: on a 101 x 101 square folded by 120 degrees, cells on refined normals lose
 *    1.3 % of the area and move the first ten eigenvalues by 5.0 %, against 0.5 % and 3.2 % on
 *    PCA normals. Turn it on for normals in their own right (shading, orientation-sensitive use);
 * 3. Orientation: Consistent (default) propagates the sign along a minimum spanning tree of the
 *    k-NN graph (Hoppe et al. 1992) from the highest point of each connected component, turned to
 *    +z, so closed surfaces come out outward; Centroid points away from the cloud's centroid;
 *    None keeps the eigensolver's sign.
 * With KeepInputNormals on, valid input `Normals` (3 components, finite, non-zero) are passed
 * through (normalised) instead.
 *
 * Input: any data set; only the points are used. Output: the input as a vtkPolyData
 * (vtkLaplaceBeltramiFilter) with all its point data, plus the point array `Normals`
 * (3 components, unit, double), which is also set as the active normals.
 * NumberOfNeighbors (k, default 20) is the neighbourhood of the PCA.
 * The other LaplaceBeltrami filters estimate missing normals the same way, with the defaults.
 *
 * Cost: one k-d tree and one k-NN query per point, a few 3 x 3 eigenproblems per point in
 * parallel (vtkSMPTools), and a serial O(N k log N) spanning tree for the orientation.
 *
 * Errors: an empty input gives an empty output. Fewer than 4 distinct points, non-finite
 * coordinates or all points on a line give an error and an empty output. Coincident points and
 * isolated outliers are handled as described in vtkLaplaceBeltramiAlgorithm (coincident points
 * and outliers take the normal of their representative, or their nearest other point).
 *
 * @sa vtkLaplaceBeltramiAreaElements vtkLaplaceBeltramiEigenvectors
 */
#ifndef vtkLaplaceBeltramiNormals_h
#define vtkLaplaceBeltramiNormals_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiFilter.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiNormals : public vtkLaplaceBeltramiFilter
{
public:
  static vtkLaplaceBeltramiNormals* New();
  vtkTypeMacro(vtkLaplaceBeltramiNormals, vtkLaplaceBeltramiFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Iterations of the robust refinement after PCA; 0 gives plain PCA. Default 0, range 0-100
   * (20 is plenty: it stops when the normal no longer moves).
   */
  vtkSetClampMacro(RobustIterations, int, 0, 100);
  vtkGetMacro(RobustIterations, int);
  ///@}

  ///@{
  /**
   * Width of the robust weights in local point spacings. Default 0.5, range 0.05-10.
   */
  vtkSetClampMacro(RobustScale, double, 0.05, 10.0);
  vtkGetMacro(RobustScale, double);
  ///@}

  enum Orientations
  {
    Consistent = 0,
    Centroid = 1,
    NoOrientation = 2
  };

  ///@{
  /**
   * How the sign of the normals is chosen: Consistent (0, default), Centroid (1) or None (2).
   */
  vtkSetClampMacro(Orientation, int, Consistent, NoOrientation);
  vtkGetMacro(Orientation, int);
  void SetOrientationToConsistent() { this->SetOrientation(Consistent); }
  void SetOrientationToCentroid() { this->SetOrientation(Centroid); }
  void SetOrientationToNone() { this->SetOrientation(NoOrientation); }
  ///@}

  ///@{
  /**
   * Pass valid input Normals through instead of estimating them. Default off.
   */
  vtkSetMacro(KeepInputNormals, bool);
  vtkGetMacro(KeepInputNormals, bool);
  vtkBooleanMacro(KeepInputNormals, bool);
  ///@}

protected:
  vtkLaplaceBeltramiNormals() = default;
  ~vtkLaplaceBeltramiNormals() override = default;

  /// Any vtkDataSet: point sets, and image data or rectilinear grids as their points (the
  /// output is then a vtkPolyData of the points with their point data); a vtkTable or another
  /// data object gives one error saying what is accepted.
  int GetPieceReach() const override { return ReachNormals; }
  const char* GetFailurePrefix() const override { return "Cannot estimate normals"; }
  std::string CheckSettings() override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  int RobustIterations = 0;
  double RobustScale = 0.5;
  int Orientation = Consistent;
  bool KeepInputNormals = false;

private:
  vtkLaplaceBeltramiNormals(const vtkLaplaceBeltramiNormals&) = delete;
  void operator=(const vtkLaplaceBeltramiNormals&) = delete;
};

#endif
