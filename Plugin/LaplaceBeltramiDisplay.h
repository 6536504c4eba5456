// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file LaplaceBeltramiDisplay.h
 * @brief How ParaView first shows the outputs of the Laplace-Beltrami filters.
 *
 * ParaView 5.11's proxy XML can give a filter a fixed representation type, but not one that
 * depends on the data, and it chooses the colouring, camera and chart series from generic rules
 * that suit the filters' outputs badly: a cloud (points without 2-D cells) is drawn as 1-pixel
 * dots in Surface mode, lit by its `Normals` (so the half facing away is black), the camera is not
 * reset when the input showed nothing, the Operator output stays coloured by the input's
 * `Eigenvector_001`, and a multiblock spectrum plots nothing but `Eigenvalue` of the first block.
 *
 * LaplaceBeltramiDisplayInitialize(), run when the plugin loads (paraview_add_plugin
 * INITIALIZERS), watches every view's `Representations`. When a representation of a
 * LaplaceBeltrami filter's output first enters a view (on Apply in the GUI, on Show() in Python),
 * it sets, once:
 *
 * - in a render view, for an output without 2-D cells (no polygons or strips; for an
 *   unstructured grid no cell of dimension 2 or 3; for a composite dataset in every block):
 *   the *Points* representation drawn as spheres (`RenderPointsAsSpheres`) with a `PointSize`
 *   of twice the median nearest-neighbour distance (of up to 1000 sampled points) in pixels of
 *   the view as first shown, clamped to 2-10 pixels: the dots overlap to a closed surface, and
 *   the sphere impostors are lit by their own normals, not by `Normals`, so no side is black.
 *   This needs the data on the client, i.e. the builtin session (a client-server session keeps
 *   Surface). For close-ups, Point Gaussian with `GaussianRadius` about 0.6 spacings scales
 *   with the zoom;
 * - in a render view, a camera reset to the output's bounds when nothing else visible in the view
 *   has cells (the input cloud, shown before, drew nothing; ParaView resets only empty views);
 * - colouring by what the filter computed: `MeanCurvature` (else `<array>_Laplacian`) for the
 *   Operator, `ReconstructionError` for the Reconstruction, rescaled to its range;
 * - in a line chart of the spectrum (LaplaceBeltramiSpectrumRepresentation): the axis titles
 *   Index and Eigenvalue when the view has none, and one visible series per block
 *   (`Eigenvalue`, or `Eigenvalue (<block>)` for composite input) with the `Index` columns
 *   hidden, also for blocks that appear later.
 *
 * After an error the spectrum is empty: then Apply opens no chart for it (the filter's
 * `<View port="1">` hint reads "None" until the spectrum has rows again).
 *
 * Nothing is changed while a state file loads, nor for representations restored from one (they
 * carry the annotation `LaplaceBeltrami.Display`), nor after the user changed the representation:
 * every step runs once per representation, when it enters a view.
 */
#ifndef LaplaceBeltramiDisplay_h
#define LaplaceBeltramiDisplay_h

/// Registers the observers; does nothing on processes without a proxy manager (servers).
void LaplaceBeltramiDisplayInitialize();

#endif
