// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file lboNormals.h
 * @brief Unit normals of a point cloud by principal component analysis.
 *
 * The normal of p is the eigenvector of the smallest eigenvalue of the covariance of p and its
 * k nearest neighbours (about their centroid) [Pauly, Gross, Kobbelt 2002]. PCA leaves the sign
 * free; it is chosen so that the normal points away from the centroid of the whole cloud, which
 * orients closed, star-shaped surfaces outwards and is deterministic otherwise.
 */
#ifndef lboNormals_h
#define lboNormals_h

#include "lboNeighbors.h"

namespace lbo
{
/// PCA normals over the graph's K nearest neighbours of each point (plus the point itself).
Normals PcaNormals(const Points& points, const KnnGraph& graph, const ParallelFor& pfor = SerialFor);
}

#endif
