// SPDX-License-Identifier: BSD-3-Clause
// Correspondence between two scans of one object (lboCorrespondence.h, the defaults, no
// landmarks): two disjoint random sets of 30 000 vertices of the 100k dragon, the second
// rotated, translated and scaled by 1.3, clean and with noise. The bounds are the targets of
// issue 28: the error of a mapped point, taken back to the source frame, against the true
// position, in units of sqrt(source area): mean <= 1 % and 95 % within 3 % clean, mean <= 1.5 %
// with Gaussian noise of 0.25 % sqrt(area) (standard deviation of each coordinate, in the source
// frame) on the target. The spacing is about 0.6 % of sqrt(area), so a perfect map of one random
// sample onto another scores about 0.3 %.
#include "lboTestCorrespondence.h"
#include "lboTestScans.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>
#include <random>

using namespace lbo;

namespace
{
// The target: the points rotated about an oblique axis by 1 rad, scaled by 1.3 and moved.
Points Moved(const Points& p)
{
  const Eigen::Matrix3d r =
    Eigen::AngleAxisd(1.0, Eigen::Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  return ((1.3 * r * p).colwise() + Eigen::Vector3d(0.5, -0.2, 0.3)).eval();
}
}

TEST(RealScans, DragonCorrespondence)
{
  scans::Mesh mesh;
  if (!scans::ReadMesh(scans::Directory() + "/dragon_100k.ply", mesh))
  {
    GTEST_SKIP() << "dragon_100k.ply is not in " << scans::Directory() << " (run .ci/fetch-scans)";
  }
  const Index n = 30000;
  std::vector<Index> order(static_cast<std::size_t>(mesh.P.cols()));
  std::iota(order.begin(), order.end(), Index(0));
  std::mt19937_64 rng(28);
  std::shuffle(order.begin(), order.end(), rng);
  correspondence::Sample source, target;
  source.P.resize(3, n);
  target.Truth.resize(3, n);
  for (Index i = 0; i < n; ++i)
  {
    source.P.col(i) = mesh.P.col(order[i]);
    target.Truth.col(i) = mesh.P.col(order[n + i]);
  }
  source.Truth = source.P;
  target.P = Moved(target.Truth);

  const CorrespondenceOptions options;
  const Index m = options.NumberOfBasesEnd;
  const correspondence::Spectrum a = correspondence::Eigenbasis(source.P, m);
  const double area = std::accumulate(a.Area.begin(), a.Area.end(), 0.0);
  const SpectralShape from{ a.Basis, a.Values, a.Area, source.P };
  const auto match = [&](const correspondence::Sample& to)
  {
    const correspondence::Spectrum b = correspondence::Eigenbasis(to.P, m);
    correspondence::Outcome o;
    o.Result =
      ComputeCorrespondence(from, SpectralShape{ b.Basis, b.Values, b.Area, to.P }, options);
    correspondence::Measure(source, to, area, o);
    return o;
  };

  const correspondence::Outcome clean = match(target);
  ASSERT_TRUE(clean.Result.Outcome.Ok) << clean.Result.Outcome.Message;
  std::printf("dragon 30k -> 30k (moved, scaled 1.3): mean error %.3f %%, 95 %% within %.3f %% "
              "of sqrt(area)\n",
    100.0 * clean.Mean, 100.0 * clean.Percentile95);
  EXPECT_LE(clean.Mean, 0.01);
  EXPECT_LE(clean.Percentile95, 0.03);
  EXPECT_TRUE(clean.Result.Warning.empty()) << clean.Result.Warning;

  correspondence::Sample noisy = target;
  std::normal_distribution<double> g(0.0, 0.0025 * std::sqrt(area));
  Points noise(3, n);
  for (Index i = 0; i < noise.size(); ++i)
  {
    noise.data()[i] = g(rng);
  }
  noisy.P = Moved(target.Truth + noise);
  const correspondence::Outcome o = match(noisy);
  ASSERT_TRUE(o.Result.Outcome.Ok) << o.Result.Outcome.Message;
  std::printf("with noise 0.25 %% sqrt(area): mean error %.3f %%, 95 %% within %.3f %%\n",
    100.0 * o.Mean, 100.0 * o.Percentile95);
  EXPECT_LE(o.Mean, 0.015);
}
