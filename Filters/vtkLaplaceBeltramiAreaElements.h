// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiAreaElements
 * @brief Area element of every point of a raw point cloud from the anisotropic Voronoi
 * diagram (AVD) in its tangent plane.
 *
 * This is the area element of Qin et al., "Laplace-Beltrami Operator on Point Clouds Based on
 * Anisotropic Voronoi Diagram" (section 3, Eqs. 9-12). For each point p:
 * - its neighbours are the union of the ball of radius delta around p and its k nearest
 *   neighbours (k = NumberOfNeighbors);
 * - each neighbour q is placed in the tangent plane T_p along the direction of its orthogonal
 *   projection, at the symmetric distance 1/2 (|proj_Tp(q - p)| + |proj_Tq(q - p)|), an estimate
 *   of the geodesic distance split at the midpoint of p and q;
 * - the area element is the area of the Voronoi cell of p among the placed neighbours, bounded
 *   by the disk of radius delta.
 *
 * The tangent planes come from the input point array `Normals` when it is present and valid
 * (3 components, finite, non-zero); otherwise normals are estimated exactly as
 * vtkLaplaceBeltramiNormals does, with the same NumberOfNeighbors, and added to the output.
 *
 * Defaults that follow the scale of the data: delta defaults to RadiusFactor (3) times the local
 * spacing h_p = r_k sqrt(pi / (k + 1/2)), where r_k is the distance from p to its k-th nearest
 * neighbour. A Voronoi cell reaches about one spacing from p, so only neighbours within about
 * two spacings bound it; three leave room for the elongated cells of random and non-uniform
 * samplings. A cloud scaled by s gets areas scaled by s^2.
 *
 * Output: the input (points, cells and all point data passed through) plus the point array
 * `AreaElement` (double), and `Normals` when they were computed. The sum of `AreaElement` is
 * the estimated surface area (on a uniform unit sphere of 8000 points within 0.1 % of 4 pi).
 *
 * Cost: O(N m) for about m = 30-40 neighbours per point; runs in parallel with vtkSMPTools.
 *
 * @sa vtkLaplaceBeltramiNormals vtkLaplaceBeltramiEigenvectors
 */
#ifndef vtkLaplaceBeltramiAreaElements_h
#define vtkLaplaceBeltramiAreaElements_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkPointSetAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiAreaElements : public vtkPointSetAlgorithm
{
public:
  static vtkLaplaceBeltramiAreaElements* New();
  vtkTypeMacro(vtkLaplaceBeltramiAreaElements, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The number k of nearest neighbours that always take part in a cell (and in the normals, when
   * they are estimated). Default 20, range 3-1000.
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 3, 1000);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

  ///@{
  /**
   * The neighbourhood radius delta, in the units of the point coordinates. 0 (the default)
   * selects delta = RadiusFactor * local spacing at each point. Range 0 and above.
   */
  vtkSetClampMacro(Radius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /**
   * delta in multiples of the local point spacing, used when Radius is 0. Default 3, range 1-20.
   */
  vtkSetClampMacro(RadiusFactor, double, 1.0, 20.0);
  vtkGetMacro(RadiusFactor, double);
  ///@}

protected:
  vtkLaplaceBeltramiAreaElements() = default;
  ~vtkLaplaceBeltramiAreaElements() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfNeighbors = 20;
  double Radius = 0.0;
  double RadiusFactor = 3.0;

private:
  vtkLaplaceBeltramiAreaElements(const vtkLaplaceBeltramiAreaElements&) = delete;
  void operator=(const vtkLaplaceBeltramiAreaElements&) = delete;
};

#endif
