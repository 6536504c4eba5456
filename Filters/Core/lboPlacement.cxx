// SPDX-License-Identifier: BSD-3-Clause
#include "lboPlacement.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace lbo
{
void TangentBasis(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& w)
{
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = n.cross(axis).normalized();
  w = n.cross(u);
}

namespace
{
using Row6 = Eigen::Matrix<double, 6, 1>;


// Least-squares quadric fits z = c . (1, x, y, x^2, xy, y^2) in p's tangent frame, in units of
// the spacing h, over a growing set of points: Add() takes one point, Variance() gives the
// residual variance RSS / (n - 6) of the points added so far (0 with fewer than 9, which leave
// too few degrees of freedom). RSS = z.z - (A^T z)^T (A^T A)^-1 (A^T z) is the last pivot of the
// Cholesky factorization of the bordered normal matrix [A^T A, A^T z; z^T A, z.z]. The points
// enter only through the moments sum x^a y^b (a + b <= 4) and sum z x^a y^b (a + b <= 2),
// which also give the tangential second moments S.
class QuadricFit
{
public:
  void Add(const Eigen::Vector3d& local)
  {
    const double x = local.x(), y = local.y(), z = local.z();
    const double xx = x * x, xy = x * y, yy = y * y;
    const double m[15] = { 1.0, x, y, xx, xy, yy, xx * x, xx * y, x * yy, yy * y, xx * xx,
      xx * xy, xx * yy, xy * yy, yy * yy };
    for (int k = 0; k < 15; ++k)
    {
      this->M[k] += m[k];
    }
    const double r[6] = { z, z * x, z * y, z * xx, z * xy, z * yy };
    for (int k = 0; k < 6; ++k)
    {
      this->AtZ[k] += r[k];
    }
    this->ZtZ += z * z;
    ++this->Count;
  }

  /// The residual variance; `coefficients`, when given, receives c (0 where Variance is 0 for
  /// a singular fit or too few points).
  double Variance(Row6* coefficients = nullptr) const
  {
    if (coefficients)
    {
      coefficients->setZero();
    }
    if (this->Count < 9)
    {
      return 0.0;
    }
    // Moments by powers (a, b) of x and y: M index of x^a y^b.
    const auto at = [this](int a, int b) {
      const int degree = a + b;
      return this->M[degree * (degree + 1) / 2 + b];
    };
    static constexpr int Powers[6][2] = { { 0, 0 }, { 1, 0 }, { 0, 1 }, { 2, 0 }, { 1, 1 }, { 0, 2 } };
    // The bordered matrix's lower triangle, factorized in place (L[i][j], j <= i).
    double l[7][7];
    for (int i = 0; i < 6; ++i)
    {
      for (int j = 0; j <= i; ++j)
      {
        l[i][j] = at(Powers[i][0] + Powers[j][0], Powers[i][1] + Powers[j][1]);
      }
      l[6][i] = this->AtZ[i];
    }
    l[6][6] = this->ZtZ;
    for (int j = 0; j < 7; ++j)
    {
      double pivot = l[j][j];
      for (int k = 0; k < j; ++k)
      {
        pivot -= l[j][k] * l[j][k];
      }
      if (j == 6)
      {
        if (coefficients)
        {
          // L^T c = the border row (the forward-solved A^T z).
          for (int i = 5; i >= 0; --i)
          {
            double sum = l[6][i];
            for (int r = i + 1; r < 6; ++r)
            {
              sum -= l[r][i] * (*coefficients)[r];
            }
            (*coefficients)[i] = sum / l[i][i];
          }
        }
        return std::max(0.0, pivot / static_cast<double>(this->Count - 6));
      }
      // A (near-)singular fit: the points do not determine a quadric (collinear, or on a conic).
      if (!(pivot > 1e-12 * l[j][j]))
      {
        return 0.0;
      }
      const double root = std::sqrt(pivot);
      l[j][j] = root;
      for (int i = j + 1; i < 7; ++i)
      {
        double sum = l[i][j];
        for (int k = 0; k < j; ++k)
        {
          sum -= l[i][k] * l[j][k];
        }
        l[i][j] = sum / root;
      }
    }
    return 0.0;
  }

  /// S^-1, the inverse of the tangential second moments of the points about their centroid
  /// (0 when they are collinear).
  Eigen::Matrix2d SlopeInverse() const
  {
    if (this->Count < 3)
    {
      return Eigen::Matrix2d::Zero();
    }
    const double count = this->M[0];
    const Eigen::Vector2d mean(this->M[1] / count, this->M[2] / count);
    Eigen::Matrix2d s;
    s << this->M[3], this->M[4], this->M[4], this->M[5];
    s -= count * (mean * mean.transpose());
    return s.determinant() > 1e-12 * s.squaredNorm() ? Eigen::Matrix2d(s.inverse())
                                                     : Eigen::Matrix2d::Zero();
  }

private:
  double M[15] = {};
  double AtZ[6] = {};
  double ZtZ = 0.0;
  int Count = 0;
};

// 0 below `low`, 1 above `high`, a smooth step between.
double Step(double x, double low, double high)
{
  const double t = std::min(1.0, std::max(0.0, (x - low) / (high - low)));
  return t * t * (3.0 - 2.0 * t);
}
}

PlacementNoise AnalyzeNoise(const Points& points, const KnnGraph& graph, const Normals& normals,
  const std::vector<double>& tolerance, const std::vector<double>& spacing, const ParallelFor& pfor)
{
  const Index n = points.cols();
  PlacementNoise noise;
  noise.Points.resize(static_cast<std::size_t>(n));
  noise.Neighbors.resize(static_cast<std::size_t>(n));
  noise.Forms.assign(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  std::vector<double> small(static_cast<std::size_t>(n), 0.0);
  const Index k = std::min<Index>(graph.K, NoiseFitNeighbors);
  pfor(n, [&](Index begin, Index end) {
    Eigen::Vector3d u, w;
    for (Index i = begin; i < end; ++i)
    {
      const Eigen::Vector3d p = points.col(i);
      const Eigen::Vector3d np = normals.col(i);
      const double h = spacing[i];
      if (!(h > 0.0))
      {
        continue;
      }
      TangentBasis(np, u, w);
      const double inverse = 1.0 / h;
      // p, then its same-sheet neighbours by distance: the small fit ends after the nearest
      // NoiseSmallNeighbors, the large one goes on.
      QuadricFit fit, smallFit;
      fit.Add(Eigen::Vector3d::Zero());
      const Index* row = graph.Row(i);
      for (Index e = 0; e < k; ++e)
      {
        if (e == NoiseSmallNeighbors)
        {
          smallFit = fit;
        }
        const Eigen::Vector3d v = points.col(row[e]) - p;
        const double offset = v.dot(np);
        // An offset within the noise allowance passes OnSameSheet whatever the normals.
        if (std::abs(offset) <= tolerance[i] || OnSameSheet(v, np, normals.col(row[e]), tolerance[i]))
        {
          fit.Add(Eigen::Vector3d(v.dot(u), v.dot(w), offset) * inverse);
        }
      }
      if (k <= NoiseSmallNeighbors)
      {
        smallFit = fit;
      }
      Row6 c;
      const double large = fit.Variance(&c);
      // A residual below a thousandth of the spacing is no noise the cells could feel (the chord
      // would gain 2e-6 of its length): the point counts as geometry, and its small fit is not
      // needed.
      small[i] = large > CleanResidual * CleanResidual ? smallFit.Variance() * h * h : 0.0;
      PointNoise& mine = noise.Points[i];
      mine.Variance = large * h * h;
      const Eigen::Matrix2d slope = fit.SlopeInverse() / (h * h);
      mine.Sxx = slope(0, 0);
      mine.Sxy = slope(0, 1);
      mine.Syy = slope(1, 1);
      mine.Turn2 = mine.Variance * (mine.Sxx + mine.Syy);
      // z = c3 x^2 + c4 x y + c5 y^2 in units of h: the second fundamental form over h.
      noise.Forms[i] = Eigen::Vector3d(c[3], c[4], c[5]) * inverse;
    }
  });
  // Pooled over p and its graph neighbours: one fit has 3 to 15 degrees of freedom.
  pfor(n, [&](Index begin, Index end) {
    for (Index i = begin; i < end; ++i)
    {
      PointNoise& mine = noise.Points[i];
      double a = small[i], b = mine.Variance;
      const Index* row = graph.Row(i);
      for (Index e = 0; e < graph.K; ++e)
      {
        a += small[row[e]];
        b += noise.Points[row[e]].Variance;
      }
      mine.Ratio = b > 0.0 ? a / b : 0.0;
      mine.Resolution =
        spacing[i] > 0.0 ? std::sqrt(b / static_cast<double>(graph.K + 1)) / spacing[i] : 0.0;
      NeighborNoise& compact = noise.Neighbors[i];
      compact.Geometry = static_cast<float>(1.0 - Step(mine.Ratio, NoiseRatioLow, NoiseRatioHigh));
      compact.Unresolved =
        static_cast<float>(Step(mine.Resolution, NoiseResolutionLow, NoiseResolutionHigh));
      compact.Turn2 = static_cast<float>(mine.Turn2);
    }
  });
  return noise;
}

double AdaptiveDistanceSlow(const PlacementNoise& noise, Index p, const Eigen::Vector3d& v,
  const Eigen::Vector3d& np, const Eigen::Vector3d& nq, const Eigen::Vector2d& tangential,
  double w, double turn2)
{
  // So is a turn of the normals (signs ignored) beyond what the noise does to them:
  // min |n_q -+ n_p|^2 = 2 (1 - |n_p . n_q|), against NormalTurnLow..High standard deviations.
  const double turn2Ratio = 2.0 * (1.0 - std::min(1.0, std::abs(np.dot(nq)))) / turn2;
  if (turn2Ratio >= NormalTurnHigh * NormalTurnHigh)
  {
    return v.norm();
  }
  if (turn2Ratio > NormalTurnLow * NormalTurnLow)
  {
    w = std::max(w, Step(std::sqrt(turn2Ratio), NormalTurnLow, NormalTurnHigh));
  }
  const double dp2 = tangential.squaredNorm();
  const double z = v.dot(np);
  const double x = tangential.x(), y = tangential.y();
  const PointNoise& a = noise.Points[p];
  const double leverage = a.Sxx * x * x + 2.0 * a.Sxy * x * y + a.Syy * y * y;
  const double d2 = dp2 + w * z * z - (1.0 - w) * a.Variance * leverage;
  // The leverage correction is small (sigma^2 L << d_p^2); the floor only guards degenerate fits.
  return std::sqrt(std::max(d2, 0.25 * dp2));
}
}
