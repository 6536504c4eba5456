// SPDX-License-Identifier: BSD-3-Clause
#include "lboOrientation.h"

namespace lbo
{
void OrientTowardsSensors(const Points& points, const KnnGraph& graph, const Points& sensors,
  Normals& normals, const ParallelFor& pfor)
{
  const Index n = points.cols();
  const bool perPoint = sensors.cols() == n && n > 1;
  // Each point's own term n_q (n_q . r_q), once, then the votes over the neighbourhoods.
  Points own(3, n);
  pfor(n, [&](Index begin, Index end) {
    for (Index q = begin; q < end; ++q)
    {
      const Eigen::Vector3d ray = sensors.col(perPoint ? q : 0) - points.col(q);
      const double length = ray.norm();
      own.col(q) = length > 0.0 ? Eigen::Vector3d(normals.col(q) * normals.col(q).dot(ray / length))
                                : Eigen::Vector3d::Zero();
    }
  });
  pfor(n, [&](Index begin, Index end) {
    for (Index p = begin; p < end; ++p)
    {
      Eigen::Vector3d vote = own.col(p);
      const Index* row = graph.Row(p);
      for (Index e = 0; e < graph.K; ++e)
      {
        vote += own.col(row[e]);
      }
      if (normals.col(p).dot(vote) < 0.0)
      {
        normals.col(p) = -normals.col(p);
      }
    }
  });
}

Index OrientLike(const Normals& reference, Normals& normals)
{
  Index flipped = 0;
  for (Index p = 0; p < normals.cols(); ++p)
  {
    if (normals.col(p).dot(reference.col(p)) < 0.0)
    {
      normals.col(p) = -normals.col(p);
      ++flipped;
    }
  }
  return flipped;
}
}
