// SPDX-License-Identifier: BSD-3-Clause
#include "lboCorrespondence.h"

#include "lboSignatures.h"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace lbo
{
std::vector<Index> NearestRows(
  const Eigen::MatrixXd& queries, const Eigen::MatrixXd& points, const ParallelFor& pfor)
{
  const Index nq = queries.rows(), np = points.rows();
  std::vector<Index> nearest(static_cast<std::size_t>(nq), -1);
  if (np == 0 || nq == 0)
  {
    return nearest;
  }
  // |q - p|^2 = |q|^2 - 2 q.p + |p|^2; |q|^2 does not change the argmin over p.
  const Eigen::MatrixXd pt = points.transpose();
  const Eigen::VectorXd p2 = points.rowwise().squaredNorm();
  constexpr Index block = 128;
  const Index blocks = (nq + block - 1) / block;
  pfor(blocks,
    [&](Index b0, Index b1)
    {
      Eigen::MatrixXd g;
      for (Index b = b0; b < b1; ++b)
      {
        const Index first = b * block, rows = std::min(block, nq - first);
        g.noalias() = queries.middleRows(first, rows) * pt;
        for (Index r = 0; r < rows; ++r)
        {
          Index best = 0;
          double bestValue = std::numeric_limits<double>::infinity();
          for (Index j = 0; j < np; ++j)
          {
            const double v = p2[j] - 2.0 * g(r, j);
            if (v < bestValue)
            {
              bestValue = v;
              best = j;
            }
          }
          nearest[first + r] = best;
        }
      }
    });
  return nearest;
}

std::vector<Index> FarthestPointSubsample(const Points& points, Index count)
{
  const Index n = points.cols();
  std::vector<Index> chosen;
  if (count <= 0 || count >= n)
  {
    chosen.resize(static_cast<std::size_t>(n));
    std::iota(chosen.begin(), chosen.end(), Index(0));
    return chosen;
  }
  Eigen::VectorXd distance = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
  Index next = 0;
  for (Index c = 0; c < count; ++c)
  {
    chosen.push_back(next);
    const Eigen::Vector3d p = points.col(next);
    Index farthest = 0;
    for (Index i = 0; i < n; ++i)
    {
      distance[i] = std::min(distance[i], (points.col(i) - p).squaredNorm());
      if (distance[i] > distance[farthest])
      {
        farthest = i;
      }
    }
    next = farthest;
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

namespace
{
constexpr double LandmarkValue = 0.1;

// A shape normalised to unit total area (file comment), its first m pairs.
struct Normalised
{
  Eigen::MatrixXd Basis;
  Eigen::VectorXd Values;
  Eigen::VectorXd Area;
};

Normalised Normalise(const SpectralShape& shape, Index m)
{
  const Eigen::Map<const Eigen::VectorXd> a(shape.Area.data(), static_cast<Index>(shape.Area.size()));
  const double total = a.sum();
  return { shape.Basis.leftCols(m) * std::sqrt(total), shape.Values.head(m) * total, a / total };
}

// Every column scaled to unit A-norm (a zero column stays zero).
void NormaliseColumns(Eigen::MatrixXd& f, const Eigen::VectorXd& area)
{
  for (Index j = 0; j < f.cols(); ++j)
  {
    const double norm = std::sqrt(f.col(j).cwiseAbs2().dot(area));
    if (norm > 0.0)
    {
      f.col(j) /= norm;
    }
  }
}

// The descriptors of one shape (file comment, step 1); the energies and times are the source's.
Eigen::MatrixXd Descriptors(const Normalised& s, const CorrespondenceOptions& options,
  const Eigen::VectorXd& energies, double sigma, const Eigen::VectorXd& times,
  const Eigen::VectorXd& landmarkTimes, const std::vector<Index>& landmarks)
{
  std::vector<Eigen::MatrixXd> parts;
  if (options.Descriptors != DescriptorType::Heat)
  {
    parts.push_back(WaveKernelSignature(s.Basis, s.Values, energies, sigma));
  }
  if (options.Descriptors != DescriptorType::Wave)
  {
    parts.push_back(HeatKernelSignature(s.Basis, s.Values, times));
  }
  for (const Index l : landmarks)
  {
    // k_t(x, l) = sum_k exp(-lambda_k t) h_k(x) h_k(l).
    Eigen::MatrixXd weights(s.Values.size(), landmarkTimes.size());
    for (Index j = 0; j < landmarkTimes.size(); ++j)
    {
      weights.col(j) = (-landmarkTimes[j] * s.Values.cwiseMax(0.0)).array().exp() *
        s.Basis.row(l).transpose().array();
    }
    parts.push_back(s.Basis * weights);
  }
  Index columns = 0;
  for (const auto& p : parts)
  {
    columns += p.cols();
  }
  Eigen::MatrixXd f(s.Basis.rows(), columns);
  Index c = 0;
  for (const auto& p : parts)
  {
    f.middleCols(c, p.cols()) = p;
    c += p.cols();
  }
  NormaliseColumns(f, s.Area);
  return f;
}

// The orthogonal matrix nearest c (Frobenius): U V^T of its SVD.
Eigen::MatrixXd PolarFactor(const Eigen::MatrixXd& c)
{
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(c, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

// Step 2 of the file comment.
Eigen::MatrixXd DescriptorMap(const Eigen::MatrixXd& ds, const Eigen::MatrixXd& dt,
  const Eigen::VectorXd& ls, const Eigen::VectorXd& lt, const CorrespondenceOptions& options)
{
  const Index k = ds.rows();
  const Eigen::MatrixXd gram = dt * dt.transpose();
  const Eigen::MatrixXd cross = dt * ds.transpose(); // column i: the right side of row i
  // A ridge far below the terms keeps a rank-deficient gram solvable.
  const double ridge = 1e-12 * std::max(gram.trace(), 1.0);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(k, k);
  Eigen::MatrixXd o = Eigen::MatrixXd::Zero(k, k);
  for (Index pass = 0; pass <= options.OrthogonalityIterations; ++pass)
  {
    const double beta = pass == 0 ? 0.0 : options.OrthogonalityWeight;
    for (Index i = 0; i < k; ++i)
    {
      Eigen::MatrixXd m = gram;
      for (Index j = 0; j < k; ++j)
      {
        const double d = ls[i] - lt[j];
        m(j, j) += options.CommutativityWeight * d * d + beta + ridge;
      }
      const Eigen::VectorXd rhs = cross.col(i) + beta * o.row(i).transpose();
      c.row(i) = m.ldlt().solve(rhs).transpose();
    }
    o = PolarFactor(c);
  }
  return c;
}

Status Check(const SpectralShape& s, const char* which, Index end)
{
  const Index n = s.Basis.rows();
  std::ostringstream why;
  if (n < 1 || static_cast<Index>(s.Area.size()) != n || s.Coordinates.cols() != n ||
    s.Values.size() != s.Basis.cols())
  {
    why << "the " << which << "'s eigenbasis (" << n << " x " << s.Basis.cols()
        << "), eigenvalues (" << s.Values.size() << "), area elements (" << s.Area.size()
        << ") and points (" << s.Coordinates.cols() << ") do not agree in size";
    return Status::Failure(why.str());
  }
  if (s.Basis.cols() < end)
  {
    why << "the " << which << " has " << s.Basis.cols() << " eigenpairs, fewer than the "
        << end << " bases the map ends with";
    return Status::Failure(why.str());
  }
  // Zero is allowed: the filters give the points they leave out of the operator (outliers) area
  // 0 and the eigenvector values of their nearest point.
  if (!(*std::min_element(s.Area.begin(), s.Area.end()) >= 0.0) ||
    !(std::accumulate(s.Area.begin(), s.Area.end(), 0.0) > 0.0))
  {
    why << "the " << which << " has negative area elements, or no area";
    return Status::Failure(why.str());
  }
  return Status::Success();
}

// The symmetry diagnosis of the file comment, into the result. `landmarks` (L x k) holds the
// source's normalised eigenfunctions at its landmarks: a landmark tells the sign of mode i where
// that mode is not near zero, at least LandmarkValue (RMS 1 at unit area).
void Diagnose(const Eigen::MatrixXd& ds, const Eigen::MatrixXd& dt, const Eigen::VectorXd& ls,
  const Eigen::MatrixXd& landmarks, const CorrespondenceOptions& options,
  CorrespondenceResult& result)
{
  const Index first = std::max<Index>(1, FirstNonConstantMode(ls));
  const Index k = ds.rows();
  const auto weak = [&](const Eigen::MatrixXd& d, Index i)
  {
    double largest = 0.0;
    for (Index j = first; j < k; ++j)
    {
      largest = std::max(largest, d.row(j).norm());
    }
    return d.row(i).norm() < options.AmbiguityThreshold * largest;
  };
  const auto marked = [&](Index i)
  { return landmarks.rows() > 0 && landmarks.col(i).cwiseAbs().maxCoeff() >= LandmarkValue; };
  for (Index i = first; i < k; ++i)
  {
    if ((weak(ds, i) || weak(dt, i)) && !marked(i))
    {
      result.AmbiguousModes.push_back(i);
    }
    if (i + 1 < k && ls[i + 1] - ls[i] < options.RepeatedGap * ls[i + 1] &&
      !(marked(i) && marked(i + 1)))
    {
      ++result.RepeatedEigenvalues;
    }
  }
  if (!result.AmbiguousModes.empty() || result.RepeatedEigenvalues > 0)
  {
    std::ostringstream w;
    w << "the shapes look intrinsically symmetric: ";
    if (!result.AmbiguousModes.empty())
    {
      w << result.AmbiguousModes.size() << " of the first " << k
        << " eigenfunctions are invisible to the descriptors (an odd function of a symmetry)";
    }
    if (result.RepeatedEigenvalues > 0)
    {
      w << (result.AmbiguousModes.empty() ? "" : " and ") << result.RepeatedEigenvalues
        << " eigenvalue pairs are nearly repeated";
    }
    w << ", so the map may be mirrored or rotated by the symmetry; give landmark pairs";
    result.Warning = w.str();
  }
}
}

CorrespondenceResult ComputeCorrespondence(
  const SpectralShape& source, const SpectralShape& target, const CorrespondenceOptions& options)
{
  CorrespondenceResult result;
  const Index k0 = options.NumberOfBasesStart, k1 = options.NumberOfBasesEnd;
  if (k0 < 2 || k1 < k0 || options.ZoomOutStep < 1 || options.NumberOfDescriptors < 1)
  {
    result.Outcome = Status::Failure("the bases must grow from at least 2 (NumberOfBasesStart) "
                                     "to at least as many (NumberOfBasesEnd) in steps of at "
                                     "least 1, with at least one descriptor");
    return result;
  }
  for (const auto& check : { Check(source, "source", k1), Check(target, "target", k1) })
  {
    if (!check.Ok)
    {
      result.Outcome = check;
      return result;
    }
  }
  std::vector<Index> sourceLandmarks, targetLandmarks;
  for (const auto& l : options.Landmarks)
  {
    if (l.first < 0 || l.first >= source.Basis.rows() || l.second < 0 ||
      l.second >= target.Basis.rows())
    {
      result.Outcome = Status::Failure("a landmark pair names a point the shapes do not have");
      return result;
    }
    sourceLandmarks.push_back(l.first);
    targetLandmarks.push_back(l.second);
  }
  const auto cancelled = [&](double done)
  {
    if (options.Progress)
    {
      options.Progress(done);
    }
    if (options.Abort && options.Abort())
    {
      result.Outcome = Status::Failure("cancelled");
      return true;
    }
    return false;
  };

  // Both shapes at unit area, over the eigenpairs both have.
  const Index m = std::min(source.Basis.cols(), target.Basis.cols());
  const Normalised s = Normalise(source, m), t = Normalise(target, m);
  double sigma = 0.0;
  const Eigen::VectorXd energies = DefaultWaveEnergies(s.Values, options.NumberOfDescriptors, sigma);
  const Eigen::VectorXd times = DefaultHeatTimes(s.Values, options.NumberOfDescriptors);
  const Eigen::VectorXd landmarkTimes = DefaultHeatTimes(s.Values, options.LandmarkTimes);
  if (energies.size() == 0 || times.size() == 0)
  {
    result.Outcome = Status::Failure("the source has fewer than two non-constant eigenpairs");
    return result;
  }
  const Eigen::MatrixXd fs =
    Descriptors(s, options, energies, sigma, times, landmarkTimes, sourceLandmarks);
  if (cancelled(0.1))
  {
    return result;
  }
  const Eigen::MatrixXd ft =
    Descriptors(t, options, energies, sigma, times, landmarkTimes, targetLandmarks);
  if (cancelled(0.2))
  {
    return result;
  }
  const Eigen::MatrixXd ds = s.Basis.leftCols(k0).transpose() * s.Area.asDiagonal() * fs;
  const Eigen::MatrixXd dt = t.Basis.leftCols(k0).transpose() * t.Area.asDiagonal() * ft;
  const double scale = s.Values[k0 - 1];
  Eigen::MatrixXd c =
    DescriptorMap(ds, dt, s.Values.head(k0) / scale, t.Values.head(k0) / scale, options);
  // The symmetry is diagnosed on the signatures alone (the landmark columns follow them).
  const Index signatures = options.Descriptors == DescriptorType::WaveAndHeat
    ? 2 * options.NumberOfDescriptors
    : options.NumberOfDescriptors;
  Eigen::MatrixXd atLandmarks(static_cast<Index>(sourceLandmarks.size()), k0);
  for (std::size_t l = 0; l < sourceLandmarks.size(); ++l)
  {
    atLandmarks.row(static_cast<Index>(l)) = s.Basis.row(sourceLandmarks[l]).head(k0);
  }
  Diagnose(ds.leftCols(signatures), dt.leftCols(signatures), s.Values.head(k0) / scale,
    atLandmarks, options, result);

  // ZoomOut on the subsamples.
  const std::vector<Index> ss = FarthestPointSubsample(source.Coordinates, options.SubsampleSize);
  const std::vector<Index> st = FarthestPointSubsample(target.Coordinates, options.SubsampleSize);
  Eigen::MatrixXd phiS(static_cast<Index>(ss.size()), k1), phiT(static_cast<Index>(st.size()), k1);
  for (std::size_t i = 0; i < ss.size(); ++i)
  {
    phiS.row(static_cast<Index>(i)) = s.Basis.row(ss[i]).head(k1);
  }
  for (std::size_t i = 0; i < st.size(); ++i)
  {
    phiT.row(static_cast<Index>(i)) = t.Basis.row(st[i]).head(k1);
  }
  for (Index k = k0; k < k1;)
  {
    const std::vector<Index> map =
      NearestRows(phiS.leftCols(k) * c, phiT.leftCols(k), options.Schedule);
    const Index next = std::min(k + options.ZoomOutStep, k1);
    Eigen::MatrixXd pulled(phiS.rows(), next);
    for (Index i = 0; i < phiS.rows(); ++i)
    {
      pulled.row(i) = phiT.row(map[i]).head(next);
    }
    // The farthest points are spread about evenly, each standing for about the same area: plain
    // least squares.
    const auto x = phiS.leftCols(next);
    c = (x.transpose() * x).ldlt().solve(x.transpose() * pulled);
    k = next;
    if (cancelled(0.2 + 0.5 * static_cast<double>(k - k0) / static_cast<double>(k1 - k0)))
    {
      return result;
    }
  }
  result.Map = NearestRows(s.Basis.leftCols(k1) * c, t.Basis.leftCols(k1), options.Schedule);
  result.FunctionalMap = c;
  if (cancelled(1.0))
  {
    result.Map.clear();
  }
  return result;
}
}
