// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiSharedCloud.h
 * @brief The prepared cloud (distinct points, k-d tree, k-NN graph, spacing, merge map) that a
 * filter leaves with the points it worked on, for the filters downstream of it (private, not
 * wrapped).
 *
 * Every filter passes its input's points through to its output, so the filters of a chain
 * (Normals -> AreaElements -> Operator) all see the same vtkPoints and would each build the same
 * neighbour structures again. PrepareCloud leaves what it built with the points' data array, and
 * a filter downstream takes it instead of building it when it was built for that array, unchanged
 * since (its MTime, number of points and type) and for the filter's NumberOfNeighbors. What is
 * shared is exactly what PrepareCloud builds, deterministically, so a filter that takes it gives
 * the same output, bit for bit, as one that builds its own; a filter that has to change it
 * (detaching degenerate points) first builds its own (OwnCloud). Distributed pieces
 * (InPiece.Depth > 0) neither share nor take.
 *
 * The cells (lboCells.h) computed on the shared structures are shared with them, for the
 * filters downstream that compute cells with the same AreaMethod, Radius and RadiusFactor from
 * the same normals (compared value by value): they are computed with their couplings there, so
 * that AreaElements' cells serve a finite-volume operator downstream (the areas and boundary
 * flags do not depend on the couplings).
 *
 * Memory: one set per array, for at most MaxSharedClouds arrays at a time (the oldest is
 * dropped). A set is released when its array is deleted or modified (observers of its DeleteEvent
 * and ModifiedEvent: nothing is written into the array or its information, so its MTime and the
 * pipeline's view of it stay as they were), or when a filter builds another for it.
 */
#ifndef vtkLaplaceBeltramiSharedCloud_h
#define vtkLaplaceBeltramiSharedCloud_h

#include "vtkLaplaceBeltramiGeometry.h"

class vtkAlgorithm;
class vtkPointSet;

namespace vtkLaplaceBeltramiInternals
{
/// The points arrays whose structures are kept at a time: two, so that a filter with two inputs
/// (a correspondence between two clouds) finds both; a chain needs one.
constexpr int MaxSharedClouds = 2;

/// Fills g's InputPoints, Center, Merged, Cloud and Owner (now `self`) with the structures shared
/// on the input's points for `numberOfNeighbors`; false, changing nothing, when none fit.
bool TakeSharedCloud(vtkAlgorithm* self, vtkPointSet* input, int numberOfNeighbors, Geometry& g);

/// Attaches g's structures (just built by PrepareCloud) to the input's points.
void ShareCloud(vtkPointSet* input, int numberOfNeighbors, const Geometry& g);

/// Whether g's merged cloud is the one shared on the input's points.
bool SharesCloud(vtkPointSet* input, const Geometry& g);

/// The cells shared with g's merged cloud on the input's points, computed with g.Normals and the
/// options' Method, Radius and RadiusFactor (and couplings when the options ask for them; the
/// couplings are left out when they do not); false when there are none.
bool TakeSharedCells(
  vtkPointSet* input, const Geometry& g, const lbo::CellOptions& options, lbo::Cells& cells);

/// Leaves `cells`, computed on g's shared merged cloud with g.Normals and `options`, with it.
void ShareCells(vtkPointSet* input, const Geometry& g, const lbo::CellOptions& options,
  std::shared_ptr<const lbo::Cells> cells);

/// Before a change to g's merged cloud: when it is shared, replaces it with one of its own, built
/// as PrepareCloud built it. False when that was cancelled.
bool OwnCloud(vtkAlgorithm* self, Geometry& g);
}

#endif
