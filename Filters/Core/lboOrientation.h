// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboOrientation.h
 * @brief Signs of estimated normals from what a scan knows: the sensor's position, or normals
 * the input already carries.
 *
 * Viewpoint (OrientTowardsSensors). A scanner sees only surface that faces it, so the normal of
 * every sample points to the half-space of the sensor that saw it: n_p . (s_p - p) > 0. Taken
 * point by point that rule fails at grazing angles, where the ray from the sensor runs nearly
 * in the tangent plane and the few degrees of a PCA normal's error decide the sign. So the sign
 * of n_p is that of n_p . v_p with
 *   v_p = sum_{q in {p} and its k nearest} n_q (n_q . r_q),  r_q = (s_q - q) / |s_q - q|,
 * each neighbour's unit view direction projected on its own normal line (n_q n_q^T r_q does not
 * depend on the sign of n_q, so the vote needs no orientation to start from). A neighbour votes
 * with the weight |n_q . r_q|, the cosine of its view angle: points seen face-on, whose sign is
 * certain, outvote the grazing ones around them, and the neighbours of a grazing point are seen
 * more face-on on one side of it (the surface turns towards the sensor before it turns away out of
 * sight). On a flat sheet it is the point-wise rule. Per point and parallel; it uses the k-NN
 * graph (k = 20 by default), and nothing beyond a point's neighbours, so a distributed piece's
 * ghosts suffice.
 *
 * Reference (OrientLike): n_p takes the sign of the reference normal at p, where the reference
 * is finite and not perpendicular to n_p; elsewhere n_p is left as it is.
 */
#ifndef lboOrientation_h
#define lboOrientation_h

#include "lboNeighbors.h"

namespace lbo
{
/// Turns each normal towards its sensor as above. `sensors` holds one position (3 x 1) for every
/// point or one per point (3 x N). A point at its sensor's position votes with weight 0.
void OrientTowardsSensors(const Points& points, const KnnGraph& graph, const Points& sensors,
  Normals& normals, const ParallelFor& pfor = SerialFor);

/// Flips normals.col(p) where normals.col(p) . reference.col(p) < 0; returns how many were flipped.
Index OrientLike(const Normals& reference, Normals& normals);
}

#endif
