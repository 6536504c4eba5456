// SPDX-License-Identifier: BSD-3-Clause
// Spectral filtering (lboSpectral.h): low-pass denoising, band gain, implicit heat flow.
#include "lboApply.h"
#include "lboCloud.h"
#include "lboEigensolver.h"
#include "lboSpectral.h"
#include "lboTestShapes.h"
#include "lboTestSpectra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>

using namespace lbo;

namespace
{
using Spectrum = shapes::FiniteVolumeSpectrum;

Spectrum FiniteVolumeSpectrum(const Points& p, Index m)
{
  return shapes::FiniteVolumeEigenpairs(p, m);
}

double Rms(const Eigen::VectorXd& v)
{
  return std::sqrt(v.squaredNorm() / static_cast<double>(v.size()));
}
}

// The transfers at their defining points.
TEST(Spectral, TransferFunctions)
{
  TransferOptions o;
  o.Cutoff = 10.0;
  o.TaperWidth = 0.5;
  EXPECT_EQ(Transfer(o, 5.0), 1.0);
  EXPECT_NEAR(Transfer(o, 10.0), 0.5, 1e-15);
  EXPECT_EQ(Transfer(o, 15.0), 0.0);
  o.Type = TransferType::BandGain;
  o.BandLow = 4.0;
  o.BandHigh = 40.0;
  o.Gain = 3.0;
  EXPECT_EQ(Transfer(o, 2.0), 1.0);
  EXPECT_EQ(Transfer(o, 10.0), 3.0);
  EXPECT_EQ(Transfer(o, 60.0), 1.0);
  EXPECT_EQ(TransferBeyondBasis(o), 1.0);
  o.Type = TransferType::Heat;
  o.Time = 0.1;
  EXPECT_NEAR(Transfer(o, 20.0), std::exp(-2.0), 1e-15);
}

// Low-pass denoising of a noisy unit sphere (Fibonacci, 4000 points, Gaussian noise of 20 % of
// the spacing in every direction), 100 bases (l <= 9), the cutoff at the default lambda_99 / 1.5.
// White noise of variance sigma^2 per point spreads its energy evenly over the N modes of the
// A-inner product (areas nearly equal), so what the filter keeps of the radial noise has RMS
// sigma sqrt(sum_k T_k^2 / N); the tangential noise changes the radius only to second order
// (sigma^2 / 2). The kept noise is a sum of nu = sum_k T_k^2 independent modes, so its RMS
// fluctuates by a relative 1 / sqrt(2 nu): the measured reduction factor must lie within three
// of those of sqrt(sum T^2 / N). The radius: T = 1 on l <= 4, so the mean radius is kept up to
// the mean of the noise, 3 sigma / sqrt(N), and the second-order term sigma^2.
TEST(Spectral, LowPassDenoisesSphere)
{
  const Index n = 4000;
  const double fraction = 0.2;
  const double sigma = fraction * std::sqrt(4.0 * M_PI / n);
  const Points p = shapes::NoisySphere(n, fraction, 21);
  const Spectrum s = FiniteVolumeSpectrum(p, 100);
  ASSERT_TRUE(s.Pairs.Outcome.Ok) << s.Pairs.Outcome.Message;
  TransferOptions o;
  o.Type = TransferType::LowPass;
  o.Cutoff = s.Pairs.Values[99] / 1.5;
  const Eigen::MatrixXd x = p.transpose();
  const Eigen::MatrixXd y = SpectralFilter(s.Pairs.Vectors, s.Pairs.Values, s.Cell.Area, x, o);
  double kept = 0.0;
  for (Index k = 0; k < 100; ++k)
  {
    kept += std::pow(Transfer(o, s.Pairs.Values[k]), 2);
  }
  const Eigen::VectorXd before = x.rowwise().norm().array() - 1.0;
  const Eigen::VectorXd radius = y.rowwise().norm();
  const double mean = radius.mean();
  const Eigen::VectorXd after = radius.array() - mean;
  const double expected = std::sqrt(kept / n);
  const double factor = Rms(after) / Rms(before);
  const double spread = 3.0 / std::sqrt(2.0 * kept);
  std::printf("low-pass: radial noise %.3g -> %.3g, factor %.4f (expected %.4f +- %.0f %%), "
              "mean radius %.6f (bound 1 +- %.2g)\n",
    Rms(before), Rms(after), factor, expected, 100.0 * spread,
    mean, 3.0 * sigma / std::sqrt(n) + sigma * sigma);
  EXPECT_NEAR(Rms(before), sigma, 3.0 * sigma / std::sqrt(2.0 * n));
  EXPECT_LT(factor, expected * (1.0 + spread));
  EXPECT_GT(factor, expected * (1.0 - spread));
  EXPECT_LT(std::abs(mean - 1.0), 3.0 * sigma / std::sqrt(n) + sigma * sigma);
}

namespace
{
// The Gaussian bump a exp(-theta^2 / 2 s^2) around the north pole.
struct Bump
{
  double A = 0.1, S = 0.3;
  double operator()(double theta) const { return A * std::exp(-theta * theta / (2.0 * S * S)); }
  /// (1/2) int_0^pi bump(theta) w(theta) sin(theta) dtheta, the mean over the unit sphere of
  /// bump times w, by the midpoint rule.
  template <class W>
  double Mean(W w) const
  {
    const int steps = 20000;
    double sum = 0.0;
    for (int k = 0; k < steps; ++k)
    {
      const double t = M_PI * (k + 0.5) / steps;
      sum += 0.5 * (*this)(t) * w(t) * std::sin(t) * M_PI / steps;
    }
    return sum;
  }
};

double Polar(const Eigen::Vector3d& p)
{
  return std::acos(std::clamp(p.z() / p.norm(), -1.0, 1.0));
}

TransferOptions BandAboveFirstModes(double last)
{
  TransferOptions o;
  o.Type = TransferType::BandGain;
  o.Gain = 2.0;
  o.TaperWidth = 0.25;
  o.BandLow = 4.0; // rises over [3, 5], between l = 1 (2) and l = 2 (6) on the unit sphere
  o.BandHigh = last / 1.25; // falls to 1 at the last basis
  return o;
}
}

// Band gain G = 2 on l >= 2 of the bump function f on the unit sphere (Fibonacci, 4000 points,
// 256 bases = l <= 15). With the exact harmonics f' = f + (G - 1) (f - P_{l<=1} f) and
// P_{l<=1} f = c0 + 3 c1 cos(theta), c0 = <f>, c1 = <f cos> (means over the sphere). The bump's
// share beyond the band's upper edge (l >= 12, below exp(-l (l + 1) s^2 / 2) / s^2 < 1e-3 of a)
// is negligible. The discrete l <= 1 modes and the area quadrature are exact to O(h^2) = 0.3 %
// of the projection P_{l<=1} f (Core.FiniteVolume.*: l = 1 eigenvalues within 0.3 % at 8000
// points, twice that at 4000), so the pointwise error must stay within
// (G - 1) (0.006 max |P_{l<=1} f| + 1e-3 a).
TEST(Spectral, BandGainScalesBumpFunction)
{
  const Index n = 4000;
  const Bump bump;
  const Points p = shapes::FibonacciSphere(n);
  const Spectrum sp = FiniteVolumeSpectrum(p, 256);
  ASSERT_TRUE(sp.Pairs.Outcome.Ok) << sp.Pairs.Outcome.Message;
  const TransferOptions o = BandAboveFirstModes(sp.Pairs.Values[255]);
  Eigen::MatrixXd f(n, 1);
  for (Index i = 0; i < n; ++i)
  {
    f(i, 0) = bump(Polar(p.col(i)));
  }
  const Eigen::MatrixXd y = SpectralFilter(sp.Pairs.Vectors, sp.Pairs.Values, sp.Cell.Area, f, o);
  const double c0 = bump.Mean([](double) { return 1.0; });
  const double c1 = bump.Mean([](double t) { return std::cos(t); });
  double worst = 0.0;
  for (Index i = 0; i < n; ++i)
  {
    const double low = c0 + 3.0 * c1 * p(2, i);
    const double predicted = f(i, 0) + (o.Gain - 1.0) * (f(i, 0) - low);
    worst = std::max(worst, std::abs(y(i, 0) - predicted));
  }
  const double tolerance = (o.Gain - 1.0) * (0.006 * (c0 + 3.0 * c1) + 1e-3 * bump.A);
  std::printf("band gain on a function: peak %.4f -> %.4f; largest error %.3g (bound %.3g)\n",
    f(0, 0), y(0, 0), worst, tolerance);
  EXPECT_LT(worst, tolerance);
}

// The same gain on the geometry of the unit sphere with that bump (r = 1 + bump): the height of
// the bump over its antipode (radial components, a linear measure) becomes H' = H + (G - 1) (H -
// H_low), H_low the height of the shape rebuilt from the modes below the band (the first four,
// lboApply's Reconstruct). The bumped surface's own l <= 1 modes hold much more of the bump than
// the sphere's harmonics would (H_low / H about 0.58 here against 2 <f cos> / a = 0.09 on the
// sphere), so the exaggeration acts on the part of the bump in the band. Beyond the band: the
// coordinates b n of the bump reach one degree above b, so the share from l >= 11 on, exp(-11 12
// s^2 / 2), below 3e-3 of H.
TEST(Spectral, BandGainScalesBump)
{
  const Index n = 4000;
  const Bump bump;
  Points p = shapes::FibonacciSphere(n);
  for (Index i = 0; i < n; ++i)
  {
    p.col(i) *= 1.0 + bump(Polar(p.col(i)));
  }
  const Spectrum sp = FiniteVolumeSpectrum(p, 256);
  ASSERT_TRUE(sp.Pairs.Outcome.Ok) << sp.Pairs.Outcome.Message;
  const TransferOptions o = BandAboveFirstModes(sp.Pairs.Values[255]);
  ASSERT_EQ(Transfer(o, sp.Pairs.Values[3]), 1.0);
  ASSERT_EQ(Transfer(o, sp.Pairs.Values[4]), o.Gain);
  const Eigen::MatrixXd x = p.transpose();
  const Eigen::MatrixXd y = SpectralFilter(sp.Pairs.Vectors, sp.Pairs.Values, sp.Cell.Area, x, o);
  const Eigen::MatrixXd low = Reconstruct(sp.Pairs.Vectors.leftCols(4), sp.Cell.Area, x);
  const auto height = [&](const Eigen::MatrixXd& q)
  {
    double top = 0.0, bottom = 0.0;
    int ntop = 0, nbottom = 0;
    for (Index i = 0; i < n; ++i)
    {
      const double theta = Polar(p.col(i));
      if (theta < 0.1)
      {
        top += q.row(i).dot(p.col(i).normalized().transpose());
        ++ntop;
      }
      else if (theta > M_PI - 0.1)
      {
        bottom += q.row(i).dot(p.col(i).normalized().transpose());
        ++nbottom;
      }
    }
    return top / ntop - bottom / nbottom;
  };
  const double h = height(x), hLow = height(low), after = height(y);
  const double predicted = h + (o.Gain - 1.0) * (h - hLow);
  std::printf("band gain on the bump: height %.5f -> %.5f (predicted %.5f, low modes %.5f)\n", h,
    after, predicted, hLow);
  EXPECT_NEAR(after, predicted, 3e-3 * h);
  EXPECT_GT(after, 1.3 * h);
}

// The implicit heat flow is the rational transfer (1 + t lambda / m)^-m on every eigenvector
// (to solver precision), and 0 <= (1 + x / m)^-m - exp(-x) <= exp(-x) (exp(x^2 / 2m) - 1): so it
// matches the spectral heat flow exp(-t lambda) on the low modes within that bound.
TEST(Spectral, ImplicitHeatFlowMatchesSpectralOnLowModes)
{
  const Index n = 3000;
  const Points p = shapes::RandomSphere(n, 22);
  const Spectrum s = FiniteVolumeSpectrum(p, 36);
  ASSERT_TRUE(s.Pairs.Outcome.Ok) << s.Pairs.Outcome.Message;
  Eigen::MatrixXd f(n, 2);
  for (Index i = 0; i < n; ++i)
  {
    f.row(i) << p(0, i) + p(1, i) * p(2, i), std::exp(p(2, i));
  }
  const double t = 0.02;
  const Eigen::Map<const Eigen::VectorXd> area(s.Cell.Area.data(), n);
  const Eigen::MatrixXd c = s.Pairs.Vectors.transpose() * area.asDiagonal() * f;
  for (const int steps : { 1, 4, 16 })
  {
    Eigen::MatrixXd g = f;
    ASSERT_TRUE(ImplicitHeatFlow(s.Stiffness, s.Cell.Area, t, steps, g).Ok);
    const Eigen::MatrixXd d = s.Pairs.Vectors.transpose() * area.asDiagonal() * g;
    double worstRational = 0.0, worstHeat = 0.0, bound = 0.0;
    for (Index k = 0; k < 36; ++k)
    {
      const double x = t * s.Pairs.Values[k];
      const double rational = std::pow(1.0 + x / steps, -steps);
      const double limit = std::exp(-x) * (std::exp(x * x / (2.0 * steps)) - 1.0);
      for (Index j = 0; j < 2; ++j)
      {
        worstRational = std::max(worstRational, std::abs(d(k, j) - rational * c(k, j)));
        const double e = std::abs(d(k, j) - std::exp(-x) * c(k, j));
        EXPECT_LE(e, limit * std::abs(c(k, j)) + 1e-9) << "mode " << k << ", " << steps << " steps";
        worstHeat = std::max(worstHeat, e / c.cwiseAbs().maxCoeff());
        bound = std::max(bound, limit);
      }
    }
    std::printf("implicit heat, %2d steps: coefficient vs (1+tl/m)^-m %.2g, vs exp(-tl) %.3g "
                "(bound %.3g)\n",
      steps, worstRational, worstHeat, bound);
    EXPECT_LT(worstRational, 1e-9 * c.cwiseAbs().maxCoeff());
  }
}

// The split for distributed runs: ApplyTransfer of the whole cloud's ProjectionCoefficients is
// SpectralFilter bit for bit, and on two disjoint row blocks (a rank's owned points) with the
// sum of the blocks' coefficients it gives those rows of SpectralFilter to round-off: the sums
// of N = 1000 terms differ only in their order, by at most 2 N u times the sum of the terms'
// magnitudes (each at most max_i A_i |h_k(i)| |f_i|), then m = 16 terms more.
TEST(Spectral, CoefficientsSplitOverRowBlocks)
{
  const Points p = shapes::FibonacciSphere(1000);
  const Spectrum s = FiniteVolumeSpectrum(p, 16);
  ASSERT_TRUE(s.Pairs.Outcome.Ok) << s.Pairs.Outcome.Message;
  const Eigen::MatrixXd f = p.transpose();
  const Eigen::MatrixXd& h = s.Pairs.Vectors;
  const std::vector<double>& area = s.Cell.Area;
  for (const TransferType type : { TransferType::LowPass, TransferType::BandGain,
         TransferType::Heat })
  {
    TransferOptions o;
    o.Type = type;
    o.Cutoff = s.Pairs.Values[15] / 1.5;
    o.BandLow = s.Pairs.Values[4] / 1.5;
    o.BandHigh = s.Pairs.Values[15] / 1.5;
    o.Time = 0.05;
    const Eigen::MatrixXd whole = SpectralFilter(h, s.Pairs.Values, area, f, o);
    const Eigen::MatrixXd c = ProjectionCoefficients(h, area, f);
    const Eigen::MatrixXd again = ApplyTransfer(h, s.Pairs.Values, c, f, o);
    EXPECT_TRUE((again.array() == whole.array()).all());

    const Index split = 377, n = f.rows();
    const std::vector<double> a0(area.begin(), area.begin() + split);
    const std::vector<double> a1(area.begin() + split, area.end());
    const Eigen::MatrixXd c0 = ProjectionCoefficients(h.topRows(split), a0, f.topRows(split));
    const Eigen::MatrixXd c1 =
      ProjectionCoefficients(h.bottomRows(n - split), a1, f.bottomRows(n - split));
    const Eigen::MatrixXd sum = c0 + c1;
    const Eigen::MatrixXd top =
      ApplyTransfer(h.topRows(split), s.Pairs.Values, sum, f.topRows(split), o);
    const Eigen::MatrixXd bottom =
      ApplyTransfer(h.bottomRows(n - split), s.Pairs.Values, sum, f.bottomRows(n - split), o);
    double terms = 0.0;
    for (Index i = 0; i < n; ++i)
    {
      terms = std::max(terms, area[i] * h.row(i).cwiseAbs().maxCoeff() * f.row(i).norm());
    }
    // |T_k - T_inf| <= 1 here; each c_k moves by at most 2 n u n terms, and the m-term sums
    // of the rows may round apart by m u hmax max |c| in each run.
    const double u = 0.5 * std::numeric_limits<double>::epsilon();
    const double hmax = h.cwiseAbs().maxCoeff(), m = 16.0;
    const double bound = m * hmax * (2.0 * n * u * n * terms + 2.0 * u * c.cwiseAbs().maxCoeff());
    EXPECT_LE((top - whole.topRows(split)).cwiseAbs().maxCoeff(), bound);
    EXPECT_LE((bottom - whole.bottomRows(n - split)).cwiseAbs().maxCoeff(), bound);
    // Without the other block's sum the rows are not the filter's.
    const Eigen::MatrixXd alone =
      ApplyTransfer(h.topRows(split), s.Pairs.Values, c0, f.topRows(split), o);
    EXPECT_GT((alone - whole.topRows(split)).cwiseAbs().maxCoeff(), 1e-3);
  }
}
