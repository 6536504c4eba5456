// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiDistribute
 * @brief Spreads a point cloud over the MPI ranks for the LaplaceBeltrami filters.
 *
 * A serial reader (PLY, a one-piece .vtp) puts every point on rank 0 of ParaView's MPI engine
 * (pvbatch, pvserver); the LaplaceBeltrami filters then run on that rank alone. This filter
 * partitions the points (with or without vertex cells; the cells of a mesh are dropped) over all
 * ranks of the global controller, balanced for any rank count, with vtkDistributedPointCloudFilter
 * (recursive bisection of the bounding box), so that each rank holds a compact piece. The
 * LaplaceBeltrami filters downstream then compute on the distributed cloud with ghost points
 * (Filters/Parallel/vtkLaplaceBeltramiMPI.h) and give on each rank's points the values of the serial run.
 *
 * Output: a vtkPolyData of the rank's points with one vertex cell each, every point-data array of
 * the input, the field data of the input, and the point array `GlobalPointIds` (the global-id
 * attribute: the point's index in the cloud, rank offset plus local index when the input was
 * already split; kept when the input has a global-id attribute). Coordinates keep their type and
 * value (vtkDistributedPointCloudFilter alone rounds them to float on several ranks); the points
 * of a rank are in ascending global id. On one process the output is the input's points with
 * `GlobalPointIds` and vertex cells.
 *
 * @sa vtkDistributedPointCloudFilter vtkLaplaceBeltramiEigenvectors
 */
#ifndef vtkLaplaceBeltramiDistribute_h
#define vtkLaplaceBeltramiDistribute_h

#include "LaplaceBeltramiFiltersParallelModule.h"
#include "vtkPolyDataAlgorithm.h"

class LAPLACEBELTRAMIFILTERSPARALLEL_EXPORT vtkLaplaceBeltramiDistribute : public vtkPolyDataAlgorithm
{
public:
  static vtkLaplaceBeltramiDistribute* New();
  vtkTypeMacro(vtkLaplaceBeltramiDistribute, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkLaplaceBeltramiDistribute() = default;
  ~vtkLaplaceBeltramiDistribute() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkLaplaceBeltramiDistribute(const vtkLaplaceBeltramiDistribute&) = delete;
  void operator=(const vtkLaplaceBeltramiDistribute&) = delete;
};

#endif
