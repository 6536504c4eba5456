// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiSkeleton
 * @brief The curve skeleton of a point cloud by Laplacian contraction (Cao et al. 2010, "Point
 * cloud skeletons via Laplacian-based contraction") on the Laplace-Beltrami operator.
 *
 * 1. Contraction (Filters/Core/lboSkeleton.h): the points X are moved by iterated implicit
 *    least-squares steps [W_L S; W_H] X' = [0; W_H X], i.e. (W_L^2 S^T S + W_H^2) X' = W_H^2 X,
 *    one sparse Cholesky factorization per step, with S the stiffness of the filter's OperatorType
 *    (finite volume by default: the cotangent-like weights of the local Voronoi cells). The
 *    contraction weight starts at W_L0 = ContractionWeight D / sqrt(mean AreaElement) (D the
 *    bounding-box diagonal) and grows by ContractionGrowth per step; the attraction weight of
 *    each point is AttractionWeight sqrt(a^0 / a^t), a^t / a^0 the shrink of its neighbourhood's
 *    area (from the covariance of the offsets to its neighbours in S). Once a point's
 *    neighbourhood is thin (the square root of the ratio of the covariance's second to first
 *    eigenvalue below 0.1: it lies on a curve), its attraction weight grows by ContractionGrowth
 *    per step from then on, like W_L, so parts that collapsed early (a scan's thin limbs, the
 *    bunny's ears) keep their length while the thick parts still contract. The rule is a ratio of
 *    lengths, free of the scale and the sampling density, so the defaults suit raw scans. S is
 *    built once from the input surface and not rebuilt from the contracted points (they no
 *    longer form a surface); the re-weighting is carried by the attraction weights. It stops
 *    when the area ratio falls below AreaRatio, after MaximumIterations steps, when a step
 *    shrinks the area ratio by less than 5 % after an earlier one shrank it more (converged), or
 *    when a step stalls (the surface has collapsed onto a curve and the step would only shorten
 *    it: it is undone).
 * 2. Curve: the contracted points are covered by balls of radius SampleRadiusFactor h (h the
 *    median point spacing), chosen by farthest-point sampling; every point joins its nearest
 *    centre. Nodes whose clusters hold neighbours in S (adjacent on the input surface) are joined,
 *    and the graph is simplified to a curve: edges on triangles collapsed (the shortest first),
 *    then cycles shorter than LoopLength times the radius collapsed. A node sits at the mean of
 *    its cluster's contracted points.
 *
 * Output port 0: the input (points, cells, all point data passed through) plus the point arrays
 * `ContractedPoints` (3 components, the contracted position of every point) and `SkeletonNode`
 * (the index of its skeleton node on port 1), and field data `ContractionIterations`,
 * `AreaRatio` (after the last step kept) and the recorded settings. Output port 1: a vtkPolyData
 * of the nodes with one line cell per edge, point data `NodeDegree` and `NumberOfPoints` (of the
 * cloud in the node's cluster), and field data `NumberOfLoops` (E - V + C), `NumberOfBranches`
 * (the paths between nodes of degree other than 2) and `NumberOfJunctions` (nodes of degree >= 3).
 * Coincident input points share their distinct point's results; detached outliers take those
 * of the distinct point they were merged with.
 *
 * At the defaults a torus gives one loop, a capsule one branch and a Y of three capsules three
 * branches at one junction, with the nodes within a derived bound of the true curve
 * (Testing/Core/lboTestSkeleton.cxx); on real scans the bunny keeps both ears as branches and
 * the dragon's nodes span most of its length (Testing/Scans/lboTestScanSkeleton.cxx). README,
 * Applications: the skeleton tables have the figures.
 *
 * Cost: per contraction step one sparse Cholesky factorization of S^T S (about 40 entries per row
 * for the finite-volume operator; the heat kernel's S^2 is much denser), typically 3-8 steps; the
 * cover is O(N K) for K nodes.
 *
 * @sa vtkLaplaceBeltramiOperatorAlgorithm vtkLaplaceBeltramiSpectralFilter
 */
#ifndef vtkLaplaceBeltramiSkeleton_h
#define vtkLaplaceBeltramiSkeleton_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiSkeleton
  : public vtkLaplaceBeltramiOperatorAlgorithm
{
public:
  static vtkLaplaceBeltramiSkeleton* New();
  vtkTypeMacro(vtkLaplaceBeltramiSkeleton, vtkLaplaceBeltramiOperatorAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The initial contraction weight W_L0 in units of D / sqrt(mean AreaElement) (D the bounding-box
   * diagonal). Default 0.2 (Cao et al.'s 1 / (5 sqrt(mean area)) on a cloud of unit size), range
   * 0.001-100; larger values contract faster and coarser.
   */
  vtkSetClampMacro(ContractionWeight, double, 0.001, 100.0);
  vtkGetMacro(ContractionWeight, double);
  ///@}

  ///@{
  /**
   * The factor s_L by which W_L grows per step. Default 3, range 1.1-10.
   */
  vtkSetClampMacro(ContractionGrowth, double, 1.1, 10.0);
  vtkGetMacro(ContractionGrowth, double);
  ///@}

  ///@{
  /**
   * The initial attraction weight W_H0 (against W_L0). Default 1, range 0.01-100; larger values
   * hold the points nearer their positions.
   */
  vtkSetClampMacro(AttractionWeight, double, 0.01, 100.0);
  vtkGetMacro(AttractionWeight, double);
  ///@}

  ///@{
  /**
   * The contraction stops when the area ratio (the area-weighted mean shrink of the points'
   * neighbourhoods) falls below this. Default 0.01, range 1e-6 - 0.5.
   */
  vtkSetClampMacro(AreaRatio, double, 1e-6, 0.5);
  vtkGetMacro(AreaRatio, double);
  ///@}

  ///@{
  /**
   * The most contraction steps. Default 20, range 1-100.
   */
  vtkSetClampMacro(MaximumIterations, int, 1, 100);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * The radius of the balls that sample the contracted points into nodes, in multiples of the
   * median point spacing. Default 3, range 0.5-100; larger values give fewer, farther nodes.
   */
  vtkSetClampMacro(SampleRadiusFactor, double, 0.5, 100.0);
  vtkGetMacro(SampleRadiusFactor, double);
  ///@}

  ///@{
  /**
   * Cycles of the node graph shorter than LoopLength sample radii are collapsed (0 keeps every
   * cycle that is not a triangle). Default 8, range 0-1000; a true loop of the shape must be
   * longer than this.
   */
  vtkSetClampMacro(LoopLength, double, 0.0, 1000.0);
  vtkGetMacro(LoopLength, double);
  ///@}

protected:
  vtkLaplaceBeltramiSkeleton();
  ~vtkLaplaceBeltramiSkeleton() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  const char* GetFailurePrefix() const override { return "Cannot extract the skeleton"; }
  /// The contraction and the skeleton's searches run over the whole cloud: not distributed.
  int GetPieceReach() const override { return NotDistributed; }
  std::string CheckSettings() override;
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  double ContractionWeight = 0.2;
  double ContractionGrowth = 3.0;
  double AttractionWeight = 1.0;
  double AreaRatio = 0.01;
  int MaximumIterations = 20;
  double SampleRadiusFactor = 3.0;
  double LoopLength = 8.0;

private:
  vtkLaplaceBeltramiSkeleton(const vtkLaplaceBeltramiSkeleton&) = delete;
  void operator=(const vtkLaplaceBeltramiSkeleton&) = delete;
};

#endif
