// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiNormals
 * @brief Unit normals of a raw point cloud: PCA, a robust refinement, consistent orientation.
 *
 * For every point p:
 * 1. PCA over p and its NumberOfNeighbors nearest neighbours [Pauly, Gross, Kobbelt 2002], or
 *    over its 8 nearest where the k hold two facing sheets (their planes more than 60 degrees
 *    apart: Filters/Core/lboNormals.h);
 * 2. with RobustIterations > 0 (default 0), an iteratively reweighted plane fit, in the spirit
 *    of the mean-shift refinement the paper cites (section 3.5): neighbours far from p's current
 *    tangent plane (across a crease, outliers) get weights exp(-(r / sigma)^2) with
 *    sigma = RobustScale times the local spacing, until the normal stops moving. Near a crease
 *    it removes most of PCA's error, since the neighbours across the crease lose their weight;
 *    against plain noise it does not help and is slightly worse than PCA (a larger RobustScale
 *    narrows the gap, at some cost at creases). It is off by default because at the crease
 *    itself it picks one face, where the PCA bisector is the better tangent plane for the cells:
 *    on a sharply folded square, cells on refined normals lose more of the area and move the
 *    eigenvalues more than cells on PCA normals. README, Accuracy: the normals table has the
 *    figures. Turn it on for normals in their own right (shading, orientation-sensitive use);
 * 3. Orientation: Consistent (default) propagates the sign along a minimum spanning tree of the
 *    symmetrised 10-NN graph (Hoppe et al. 1992; k-NN when k < 10) from the highest point of each
 *    connected component, turned to +z, so closed surfaces come out outward; each normal is
 *    carried along the circle tangent to its plane and edges between sheets are left out, so the
 *    sign follows the rim of thin parts; Centroid points away from the cloud's centroid;
 *    None keeps the eigensolver's sign; Viewpoint turns each normal towards the sensor that saw
 *    the point, the Viewpoint position, or per point the 3-component array selected with
 *    SetInputArrayToProcess(0, ...) (proxy property SensorArray: scanner positions, which scan
 *    data carries), by a vote of the point's neighbours weighted by how face-on they are seen,
 *    so that points seen at grazing angles follow them (Filters/Core/lboOrientation.h).
 *    Consistent stays the default because most clouds carry no sensor position.
 * With KeepInputNormals on, valid input `Normals` (3 components, finite, non-zero) are passed
 * through (normalised) instead. With it off and Consistent orientation, valid input Normals
 * still give the sign, point by point, to the normals estimated here (instead of the
 * propagation: the input's sign is what the data's producer meant, and one wrong edge of the
 * spanning tree cannot flip a region); Centroid and Viewpoint are explicit choices and keep their
 * rule. Neither is distributed yet: in an MPI run, Viewpoint gives a warning and the pieces
 * orient Consistent, and Consistent propagates without the input's signs.
 *
 * Input: any data set; only the points are used. Output: the input as a vtkPolyData
 * (vtkLaplaceBeltramiFilter) with all its point data, plus the point array `Normals`
 * (3 components, unit, double), which is also set as the active normals.
 * NumberOfNeighbors (k; default FromInput: the k recorded upstream, else 20) is the neighbourhood
 * of the PCA.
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
    NoOrientation = 2,
    TowardsViewpoint = 3
  };

  ///@{
  /**
   * How the sign of the normals is chosen: Consistent (0, default), Centroid (1), None (2) or
   * Viewpoint (3).
   */
  vtkSetClampMacro(Orientation, int, Consistent, TowardsViewpoint);
  vtkGetMacro(Orientation, int);
  void SetOrientationToConsistent() { this->SetOrientation(Consistent); }
  void SetOrientationToCentroid() { this->SetOrientation(Centroid); }
  void SetOrientationToNone() { this->SetOrientation(NoOrientation); }
  void SetOrientationToViewpoint() { this->SetOrientation(TowardsViewpoint); }
  ///@}

  ///@{
  /**
   * The sensor position of the Viewpoint orientation, in the input's coordinates, used when no
   * sensor array is selected. Default (0, 0, 0).
   */
  vtkSetVector3Macro(Viewpoint, double);
  vtkGetVector3Macro(Viewpoint, double);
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
  void DescribePiece(vtkLaplaceBeltramiPieceSettings& settings) override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  int RobustIterations = 0;
  double RobustScale = 0.5;
  int Orientation = Consistent;
  double Viewpoint[3] = { 0.0, 0.0, 0.0 };
  bool KeepInputNormals = false;

private:
  vtkLaplaceBeltramiNormals(const vtkLaplaceBeltramiNormals&) = delete;
  void operator=(const vtkLaplaceBeltramiNormals&) = delete;
};

#endif
