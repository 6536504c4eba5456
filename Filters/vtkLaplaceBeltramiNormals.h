// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiNormals
 * @brief Unit normals of a raw point cloud by PCA over the k nearest neighbours.
 *
 * For every point p, the normal is the eigenvector of the smallest eigenvalue of the covariance
 * of p and its NumberOfNeighbors nearest neighbours [Pauly, Gross, Kobbelt 2002]. Its sign is
 * chosen so that it points away from the centroid of the whole cloud (outwards on closed,
 * star-shaped surfaces).
 *
 * Input: any vtkPointSet (a vtkPolyData cloud, a mesh, an unstructured grid). Only the points are
 * used. Output: the input, shallow-copied with all its cells and point data, plus the point array
 * `Normals` (3 components, unit length, double), which is also set as the active normals. A
 * vtkPolyData without cells gets one vertex cell per point so that it renders.
 *
 * Cost: one k-d tree and one k-NN query per point, O(N k log N); the per-point work runs in
 * parallel with vtkSMPTools.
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
#include "vtkPointSetAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiNormals : public vtkPointSetAlgorithm
{
public:
  static vtkLaplaceBeltramiNormals* New();
  vtkTypeMacro(vtkLaplaceBeltramiNormals, vtkPointSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The number k of nearest neighbours of each point used by the PCA. Default 20, range 3-1000.
   */
  vtkSetClampMacro(NumberOfNeighbors, int, 3, 1000);
  vtkGetMacro(NumberOfNeighbors, int);
  ///@}

protected:
  vtkLaplaceBeltramiNormals() = default;
  ~vtkLaplaceBeltramiNormals() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfNeighbors = 20;

private:
  vtkLaplaceBeltramiNormals(const vtkLaplaceBeltramiNormals&) = delete;
  void operator=(const vtkLaplaceBeltramiNormals&) = delete;
};

#endif
