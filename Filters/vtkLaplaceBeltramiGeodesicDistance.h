// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiGeodesicDistance
 * @brief Geodesic distance on a point cloud from source points, by the heat method (Crane,
 * Weischedel, Wardetzky 2013) on the Laplace-Beltrami operator.
 *
 * The sources are the input points where the array selected with SetInputArrayToProcess(0, ...)
 * (proxy property SourceArray) is nonzero in any component; in ParaView a selection turned into
 * such an array works too. Output: the input (points, cells, all point data) plus the point
 * array `GeodesicDistance` (distance to the nearest source), field data `HeatTime`.
 *
 * Discretisation (Filters/Core/lboGeodesic.h), all on the couplings w_pq of the operator
 * S (FiniteVolume by default: the edges of the local Voronoi cells, about 6 neighbours):
 * 1. heat: (A + t S) u = indicator of the sources, t = TimeFactor h^2 (h the median spacing);
 * 2. gradient: per point, the least-squares gradient in its tangent plane over its neighbours
 *    in S, weighted by w_pq (exact for linear functions), of log u where the neighbours are
 *    placed asymmetrically (the fit of u is biased there by its steep decay) and of u on
 *    point-symmetric stencils (a lattice);
 * 3. divergence of X = -grad u / |grad u|: the flux through the cell edge of p and q is
 *    w_pq ((X_p + X_q) / 2) . (q - p), consistent with S (A div grad f = -S f by the midpoint
 *    rule) and antisymmetric, so the fluxes sum to zero;
 * 4. Poisson: S phi = -A div X, shifted by its mean deviation from the chord to the nearest
 *    source on a ring of 3 to 6 sqrt(t) around the sources (where the chord is the geodesic
 *    distance and the heat step's rounding at the sources has settled; points of another sheet,
 *    whose phi exceeds the chord, are left out), clamped at 0.
 * The error falls as h on regular samples and about as h^(2/3) on i.i.d. random ones, on the
 * sphere, the square, the folded square (an isometry) and the cylinder alike (README,
 * Applications: the geodesic-distance tables).
 *
 * Reuse: the two factorizations (A + t S and S) are kept; when only the sources change (another
 * SourceArray, or new values in it with the same points, normals, areas and settings), the filter
 * runs two solves without rebuilding anything. GetNumberOfFactorizations counts the rebuilds.
 *
 * Points of a connected component without a source get meaningless values there.
 *
 * On a cloud distributed over MPI ranks (Filters/Parallel/vtkLaplaceBeltramiMPI.h HeatGeodesics):
 * the owned points' rows of the whole cloud's operator (as for the eigensolve) and two distributed
 * factorizations (PETSc, MUMPS's Cholesky: A + t S, then S + eps A, one alive at a time), t from
 * the whole cloud's median spacing; the gradient and divergence per owned point on the rank's
 * piece, with u and then the field X sent from their owners to the ghosts (the operator's ghost
 * width suffices: both steps read only a point's neighbours in S); the ring's sums of
 * all ranks for the shift. Each rank's output is its own points as in the serial output, to
 * round-off (README, Running in parallel: the Geodesic Distance table). Nothing is kept between
 * runs there (each run factorizes; NumberOfFactorizations counts serial rebuilds only). Without
 * PETSc/SLEPc in the build, an error says that it has no distributed linear solver.
 *
 * @sa vtkLaplaceBeltramiOperator
 */
#ifndef vtkLaplaceBeltramiGeodesicDistance_h
#define vtkLaplaceBeltramiGeodesicDistance_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiOperatorAlgorithm.h"

#include <memory>

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiGeodesicDistance
  : public vtkLaplaceBeltramiOperatorAlgorithm
{
public:
  static vtkLaplaceBeltramiGeodesicDistance* New();
  vtkTypeMacro(vtkLaplaceBeltramiGeodesicDistance, vtkLaplaceBeltramiOperatorAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The heat time t in multiples of the squared median point spacing. Default 1 (Crane et al.:
   * t = h^2), range 0.1-100; larger values smooth the distance near the sources and on noisy
   * clouds.
   */
  vtkSetClampMacro(TimeFactor, double, 0.1, 100.0);
  vtkGetMacro(TimeFactor, double);
  ///@}

  /**
   * How many times this filter has built and factorized the operator (a new cloud or new
   * settings); runs with only new sources do not add to it.
   */
  vtkGetMacro(NumberOfFactorizations, int);

protected:
  vtkLaplaceBeltramiGeodesicDistance();
  ~vtkLaplaceBeltramiGeodesicDistance() override;

  const char* GetFailurePrefix() const override { return "Cannot compute geodesic distances"; }
  std::string CheckSettings() override;
  /// On a distributed cloud the heat method runs distributed in Execute, on every rank.
  int GetPieceReach() const override { return InExecute; }
  bool PreparesGeometry() const override { return false; }
  bool ExecutesOnEmptyInput() const override { return true; }
  int Execute(vtkLaplaceBeltramiRequest& request) override;

  double TimeFactor = 1.0;
  int NumberOfFactorizations = 0;

private:
  vtkLaplaceBeltramiGeodesicDistance(const vtkLaplaceBeltramiGeodesicDistance&) = delete;
  void operator=(const vtkLaplaceBeltramiGeodesicDistance&) = delete;

  struct Cache;
  std::unique_ptr<Cache> Prepared;
};

#endif
