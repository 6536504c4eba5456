// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkLaplaceBeltramiAlgorithm
 * @brief Superclass of the LaplaceBeltrami filters that build local cells: the neighbourhood
 * and area-element settings they share.
 *
 * Every such filter estimates, when its input lacks them, the unit `Normals` (PCA over the
 * NumberOfNeighbors nearest neighbours) and the local cell of every point in its tangent plane,
 * whose area is the point's `AreaElement`:
 * - AreaMethod AVD: the anisotropic Voronoi cell of Qin et al. (Eqs. 9-12), exactly as the paper
 *   defines it: each
 *   neighbour q is placed in the tangent plane T_p along its projection, at the symmetric distance
 *   (|proj_Tp(q - p)| + |proj_Tq(q - p)|) / 2;
 * - AreaMethod PBMH: the Voronoi cell among the plain orthogonal projections of the neighbours on
 *   T_p (Liu, Prabhakaran, Guo 2012);
 * - AreaMethod Geodesic: the Voronoi cell of the neighbours placed along their projection at the
 *   chord |q - p|, which falls short of the geodesic by s^3 kappa^2 / 24 on a section of
 *   curvature kappa, a third of the deficit of the projections (the paper's O(epsilon^2 / rho^2)
 *   term); negligible on finely sampled smooth shapes, several percent of the area on real scans.
 *   Not the default: it is the more accurate on real scans and at creases with the finite-volume
 *   operator, but slightly less accurate on finely sampled spheres and clearly on noisy ones (the
 *   chord also measures the noise across the surface). README, Accuracy has the figures: the
 *   total-area table, the real-scans table and the paragraph on Geodesic (also on the
 *   alternative arc-length estimate);
 * - AreaMethod Adaptive: Geodesic's chord where a neighbour's offset across the surface is
 *   geometry (coarse sampling of a curved or thin part) and the projection, less the noise that
 *   p's fitted plane keeps, where it is noise: a quadric fitted at 12 and at 20 neighbours tells
 *   the two apart, since noise keeps the residual and a misfit grows with the neighbourhood
 *   (Filters/Core/lboPlacement.h). It is Geodesic on clean data and does not inflate noisy
 *   clouds as the chord does. The default (through FromInput, when the input records no
 *   method): it differs from the paper's placement only in the distance at which a neighbour is
 *   placed, and is the one right on real scans, noisy, thin and creased clouds alike (README,
 *   Accuracy compares them all);
 * - AreaMethod BSW: a third of the area of the triangles around p in the local Delaunay
 *   triangulation of the projected neighbours (Belkin, Sun, Wang 2009), read off the Voronoi cell
 *   (each cell vertex is dual to a Delaunay polygon, shared by its corners), which keeps it
 *   well-posed on regular grids where co-circular neighbours make a triangulated star ambiguous.
 * The cell is the Voronoi cell of p among its placed neighbours, bounded by the disk of radius
 * delta (Radius, or RadiusFactor times the local spacing, default 3) and, at boundary points
 * (p on the convex hull of its neighbours, or its neighbours within delta leaving an angular gap
 * wider than 150 degrees: rims, inner rims, holes; flagged in `BoundaryPoints`), by that hull and
 * the rim line across the gap. Neighbours across a thin part or a gap (their offset along the
 * normal too large for their tangential distance and normal) are not placed, so parallel sheets
 * do not couple and a large Radius does not let the far side of a surface cut cells. The
 * neighbour search widens until it holds every point that could bound the cell, so the cell is
 * exact on any sampling.
 *
 * The local spacing of p is h_p = r_k sqrt(pi / (k + 1/2)), r_k the distance to its k-th nearest
 * neighbour (k = NumberOfNeighbors); unlike the 1-NN distance it is nearly the same on lattices
 * and random clouds of equal density, and it scales with the data, so every default follows the
 * scale: a cloud scaled by s gets areas scaled by s^2.
 *
 * The per-point stages run in parallel with vtkSMPTools; results do not depend on the backend or
 * the thread count, bit for bit.
 *
 * Hard input (shared by every LaplaceBeltrami filter, see Filters/Core/lboMerge.h):
 * - Nothing is lost: every input point and point-data array is in the output unchanged, and the
 *   input's cells as vtkLaplaceBeltramiFilter describes;
 *   the filters add arrays (an input array of the name they write, such as an unusable `Normals`,
 *   is replaced; active normals of another name stay, as a plain array, and `Normals` becomes the
 *   active normals). A filter that writes a family of arrays (`Eigenvector_000`, ...) replaces
 *   the whole family. An empty input gives an empty output and no message.
 * - Inputs: any data set, the output a vtkPolyData (vtkLaplaceBeltramiFilter: a point set keeps
 *   its surface cells, image data and rectilinear grids are taken as their points), also as
 *   blocks of a multiblock; a vtkTable gives an error saying so.
 * - Settings: every floating setting is checked when the filter runs (the clamp macros let NaN
 *   through): NaN gives an error naming the setting. Radius, when set, must lie between a
 *   thousandth of the median spacing and the bounding-box diagonal of the cloud; an infinite
 *   Radius is clamped to the largest double and then refused by that test.
 * - Errors (one message saying what is wrong and what to do; the output stays empty): fewer than
 *   4 points or 4 distinct positions (all points identical), NaN or infinite coordinates, a cloud
 *   whose size (median distance from its median point) is below 1e-60 or above 1e60, or a point
 *   farther than 1e150 from it (products of four lengths would leave double's range; rescale),
 *   all points on one straight line, no point with a two-dimensional neighbourhood, or more
 *   memory than the machine or LAPLACEBELTRAMI_MEMORY_LIMIT allows (estimated before the
 *   neighbour structures are built: about 16 k + 240 bytes per point). An exception from a
 *   library (Spectra, Eigen, CHOLMOD, out of memory) becomes such an error too.
 * - Coincident points (closer than 1e-6 times their local spacing, exact copies included) count
 *   as one point for the neighbour structures; its cell's area is shared equally among them, and
 *   they all take its normal and values, so areas still sum to the surface area (a warning says
 *   how many).
 * - Isolated outliers (a k-th neighbour distance more than 4 + 8/k times the median of their
 *   neighbours', which catches points farther than about 12 spacings from the surface at k = 20)
 *   and points whose neighbours lie on a line through them (filaments, scan lines) are left out of
 *   the operator: they get area element 0 and the values of their nearest remaining point (a
 *   warning says how many). Left in, each would add a spurious near-zero eigenvalue or a zero mass.
 * - Sparse background (scanner noise scattered through the bounding box): points farther from
 *   the principal plane of their neighbours than 0.6 times the neighbours' k-th neighbour
 *   distance (and 5 times their spread across it), or in a sparse three-dimensional scatter, are
 *   detached like outliers (a warning says how many; lboDimension.h). Background points within
 *   about two neighbour radii of the surface stay and add some area (README, Raw scans and bad
 *   input: the row of the random background points).
 * - Not a surface: when a tenth or more of the points have neighbourhoods that look like a curve
 *   (spread across below a tenth of the spread along: circles, helices, a line with tiny noise)
 *   or a volume (spread in three directions: lattices, filled balls), a warning names the share;
 *   the results there are not meaningful. Points whose neighbourhood looks like a strip only a
 *   few points wide count too: the cells there overestimate the area.
 * - NumberOfNeighbors larger than the other points is reduced to them (a warning).
 * - Unusable input `Normals` (not 3 components, not one tuple per point, a zero or non-finite
 *   vector) or `AreaElement` (not 1 component, not one value per point, a negative or non-finite
 *   value, no area for a point, or made with another AreaMethod than the filter's, as recorded in
 *   the input's field data) give a warning and are computed instead.
 * - Several disconnected components give one zero eigenvalue each. A hole narrower than about
 *   two cell radii (2 delta) is partly covered by the cells of its rim: the rim is concave, so its
 *   points are not on the hull of their neighbours (lboCells.h).
 * - Coordinates are centred on their per-axis median first (which, unlike the middle of the
 *   bounding box, one stray far point does not move): offsets cost no precision beyond the
 *   input's own rounding; float32 and float64 points give the same results for the same values.
 * - Cancelling (SetAbortExecute, ParaView's Cancel) stops the parallel stages within one block
 *   of 1024 points and the eigensolve within one solve (it reports progress while it runs);
 *   serial steps such as building the k-d tree or factorizing run to their end. The output is left
 *   empty (or complete, when the work was done).
 *
 * @sa vtkLaplaceBeltramiAreaElements vtkLaplaceBeltramiOperatorAlgorithm
 */
#ifndef vtkLaplaceBeltramiAlgorithm_h
#define vtkLaplaceBeltramiAlgorithm_h

#include "LaplaceBeltramiFiltersModule.h"
#include "vtkLaplaceBeltramiFilter.h"

class LAPLACEBELTRAMIFILTERS_EXPORT vtkLaplaceBeltramiAlgorithm : public vtkLaplaceBeltramiFilter
{
public:
  vtkTypeMacro(vtkLaplaceBeltramiAlgorithm, vtkLaplaceBeltramiFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum AreaMethods
  {
    FromInput = -1,
    AVD = 0,
    PBMH = 1,
    BSW = 2,
    Geodesic = 3,
    Adaptive = 4
  };

  ///@{
  /**
   * The area element: FromInput (-1, default), AVD (0), PBMH (1), BSW (2), Geodesic (3) or
   * Adaptive (4); see the class description. FromInput takes the method the input's area
   * elements were recorded with (field data `AreaMethod`), so that a method chosen upstream
   * flows down a chain, and Adaptive when the input records none: Adaptive is the placement that
   * is right on clean, noisy, thin and creased clouds alike (README, Accuracy).
   * GetAreaMethodInUse() gives the method of the last request.
   */
  vtkSetClampMacro(AreaMethod, int, FromInput, Adaptive);
  vtkGetMacro(AreaMethod, int);
  void SetAreaMethodToFromInput() { this->SetAreaMethod(FromInput); }
  void SetAreaMethodToAVD() { this->SetAreaMethod(AVD); }
  void SetAreaMethodToPBMH() { this->SetAreaMethod(PBMH); }
  void SetAreaMethodToBSW() { this->SetAreaMethod(BSW); }
  void SetAreaMethodToGeodesic() { this->SetAreaMethod(Geodesic); }
  void SetAreaMethodToAdaptive() { this->SetAreaMethod(Adaptive); }
  const char* GetAreaMethodAsString() const { return GetAreaMethodName(this->AreaMethod); }
  int GetAreaMethodInUse() const { return this->AreaMethodInUse; }
  const char* GetAreaMethodInUseAsString() const
  {
    return GetAreaMethodName(this->AreaMethodInUse);
  }
  static const char* GetAreaMethodName(int method);
  ///@}

  ///@{
  /**
   * The bound delta of a cell, in coordinate units: FromInput (-1, the default), 0 for
   * RadiusFactor times the local spacing at each point, or a positive value (a negative value
   * other than -1 is clamped to 0). FromInput takes the Radius recorded in the input's field data
   * (Radius, recorded with the cells) and 0 when none is recorded. GetRadiusInUse() gives the
   * Radius of the last request.
   */
  void SetRadius(double radius);
  vtkGetMacro(Radius, double);
  void SetRadiusToFromInput() { this->SetRadius(FromInput); }
  double GetRadiusMinValue() const { return 0.0; }
  double GetRadiusMaxValue() const { return VTK_DOUBLE_MAX; }
  double GetRadiusInUse() const { return this->RadiusInUse; }
  ///@}

  ///@{
  /**
   * delta in multiples of the local point spacing when Radius is 0, 1-20, or FromInput (-1, the
   * default; other values are clamped to the range): the RadiusFactor recorded in the input's
   * field data (RadiusFactor, recorded with the cells), and 3 when none is recorded (three
   * spacings hold every Voronoi neighbour of a cell on the irregular clouds of the tests).
   * GetRadiusFactorInUse() gives the RadiusFactor of the last request.
   */
  void SetRadiusFactor(double factor);
  vtkGetMacro(RadiusFactor, double);
  void SetRadiusFactorToFromInput() { this->SetRadiusFactor(FromInput); }
  double GetRadiusFactorMinValue() const { return 1.0; }
  double GetRadiusFactorMaxValue() const { return 20.0; }
  double GetRadiusFactorInUse() const { return this->RadiusFactorInUse; }
  ///@}

protected:
  vtkLaplaceBeltramiAlgorithm() = default;
  ~vtkLaplaceBeltramiAlgorithm() override = default;

  void ResolveSettings(vtkFieldData* recorded) override;
  std::string CheckSettings() override;
  void RecordSettings(vtkFieldData* fd, bool cells, double kernelWidth) override;
  void DescribePiece(vtkLaplaceBeltramiPieceSettings& settings) override;

  int AreaMethod = FromInput;
  int AreaMethodInUse = Adaptive;
  double Radius = FromInput;
  double RadiusInUse = 0.0; // the Radius when the input records none
  double RadiusFactor = FromInput;
  double RadiusFactorInUse = 3.0; // the RadiusFactor when the input records none

private:
  vtkLaplaceBeltramiAlgorithm(const vtkLaplaceBeltramiAlgorithm&) = delete;
  void operator=(const vtkLaplaceBeltramiAlgorithm&) = delete;
};

#endif
