// SPDX-License-Identifier: BSD-3-Clause
#include "lboNormals.h"

#include <Eigen/Eigenvalues>

namespace lbo
{
Normals PcaNormals(const Points& points, const KnnGraph& graph, const ParallelFor& pfor)
{
  const Index n = points.cols();
  Normals normals(3, n);
  const Eigen::Vector3d center = n > 0 ? Eigen::Vector3d(points.rowwise().mean()) : Eigen::Vector3d::Zero();
  pfor(n, [&](Index begin, Index end) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    for (Index i = begin; i < end; ++i)
    {
      const Index* row = graph.Row(i);
      Eigen::Vector3d mean = points.col(i);
      for (Index j = 0; j < graph.K; ++j)
      {
        mean += points.col(row[j]);
      }
      mean /= static_cast<double>(graph.K + 1);
      Eigen::Vector3d d = points.col(i) - mean;
      Eigen::Matrix3d cov = d * d.transpose();
      for (Index j = 0; j < graph.K; ++j)
      {
        d = points.col(row[j]) - mean;
        cov.noalias() += d * d.transpose();
      }
      solver.compute(cov);
      Eigen::Vector3d normal = solver.eigenvectors().col(0);
      if (normal.dot(points.col(i) - center) < 0.0)
      {
        normal = -normal;
      }
      normals.col(i) = normal;
    }
  });
  return normals;
}
}
