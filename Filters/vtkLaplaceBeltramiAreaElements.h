// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiAreaElements
 * @brief Area element of every point of a raw point cloud from its local anisotropic Voronoi cell
 * in the tangent plane.
 *
 * This is the area element of Qin et al., "Laplace-Beltrami Operator on Point Clouds Based on
 * Anisotropic Voronoi Diagram" (section 3, Eqs. 9-12), with the neighbours placed by default at
 * the Adaptive distance (the paper's own with AreaMethod AVD), or with AreaMethod PBMH that of Liu
 * et al. 2012; see vtkLaplaceBeltramiAlgorithm for the cell construction and its defaults.
 *
 * The tangent planes come from the input point array `Normals` when it is present and valid
 * (3 components, finite, non-zero); otherwise normals are estimated as vtkLaplaceBeltramiNormals
 * does, with the same NumberOfNeighbors, and added to the output.
 *
 * Output: the input (points, cells and all point data passed through) plus the point arrays
 * `AreaElement` (double; an input array of that name is replaced) and `BoundaryPoints`
 * (unsigned char, 1 where the point lies on the convex hull of its neighbours), `Normals` when
 * they were computed, and the field data `AreaMethod` (a string), `Radius` and
 * `NumberOfNeighbors` (the settings in use, which downstream filters take by default). The sum
 * of `AreaElement` is the estimated surface area (Eq. 17): exact on a flat grid, close on smooth
 * sampled surfaces (README, Accuracy: the total-area table, one row per AreaMethod).
 *
 * Cost: O(N m) for about m = 30-40 neighbours per point; runs in parallel with vtkSMPTools.
 *
 * @sa vtkLaplaceBeltramiNormals vtkLaplaceBeltramiEigenvectors vtkLaplaceBeltramiAlgorithm
 */
#ifndef vtkLaplaceBeltramiAreaElements_h
#define vtkLaplaceBeltramiAreaElements_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiAreaElements : public vtkLaplaceBeltramiAlgorithm
{
public:
  static vtkLaplaceBeltramiAreaElements* New();
  vtkTypeMacro(vtkLaplaceBeltramiAreaElements, vtkLaplaceBeltramiAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkLaplaceBeltramiAreaElements() = default;
  ~vtkLaplaceBeltramiAreaElements() override = default;

  int GetPieceReach() const override { return ReachCells; }
  const char* GetFailurePrefix() const override { return "Cannot compute area elements"; }
  int Execute(vtkLaplaceBeltramiRequest& request) override;

private:
  vtkLaplaceBeltramiAreaElements(const vtkLaplaceBeltramiAreaElements&) = delete;
  void operator=(const vtkLaplaceBeltramiAreaElements&) = delete;
};

#endif
