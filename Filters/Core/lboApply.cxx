// SPDX-License-Identifier: BSD-3-Clause
#include "lboApply.h"

#include <cmath>

namespace lbo
{
Eigen::MatrixXd ApplyLaplacian(const SparseMatrix& stiffness, const std::vector<double>& area,
  const Eigen::MatrixXd& f)
{
  const Eigen::Map<const Eigen::VectorXd> a(area.data(), static_cast<Index>(area.size()));
  return -(a.cwiseInverse().asDiagonal() * (stiffness * f));
}

Eigen::MatrixXd GaussianSmooth(const NeighborSearch& search, const std::vector<double>& area,
  double t, double support, const Eigen::MatrixXd& g, const ParallelFor& pfor)
{
  const Points& points = search.GetPoints();
  const Index n = points.cols();
  const double cutoff2 = 4.0 * t * support;
  Eigen::MatrixXd out(g.rows(), g.cols());
  pfor(n, [&](Index begin, Index end) {
    std::vector<Index> ids;
    std::vector<double> d2;
    Eigen::RowVectorXd sum(g.cols());
    for (Index i = begin; i < end; ++i)
    {
      search.WithinRadius2(points.col(i), cutoff2, ids, d2);
      sum.setZero();
      double weight = 0.0;
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        const double w = area[ids[k]] * std::exp(-d2[k] / (4.0 * t));
        sum += w * g.row(ids[k]);
        weight += w;
      }
      out.row(i) = sum / weight;
    }
  });
  return out;
}

Eigen::MatrixXd ProjectionCoefficients(const Eigen::MatrixXd& basis,
  const std::vector<double>& area, const Eigen::MatrixXd& f)
{
  const Eigen::Map<const Eigen::VectorXd> a(area.data(), static_cast<Index>(area.size()));
  return basis.transpose() * (a.asDiagonal() * f);
}

Eigen::MatrixXd Reconstruct(const Eigen::MatrixXd& basis, const std::vector<double>& area,
  const Eigen::MatrixXd& f)
{
  return basis * ProjectionCoefficients(basis, area, f);
}
}
