// SPDX-License-Identifier: BSD-3-Clause
// Normal signs from the scanner (lboOrientation.h): one-sided scans of a bumpy height field from
// low sensors, a fifth of the points seen within 10 degrees of their tangent plane, against the
// surface's true normals; and the sign taken from reference normals.
#include "lboCloud.h"
#include "lboOrientation.h"
#include "lboTestOrientationScan.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace lbo;

namespace
{
// PCA normals (the sign left free) of the scan, turned towards their sensors.
double FlippedTowards(const shapes::Scan& scan, const Points& sensors)
{
  const Cloud cloud(scan.P, 20);
  NormalOptions options;
  options.Orientation = NormalOrientation::None;
  Normals normals = cloud.ComputeNormals(options);
  OrientTowardsSensors(scan.P, cloud.GetGraph(), sensors, normals);
  return shapes::FlippedFraction(normals, scan.True);
}
}

// Issue 25's target: at most 0.5 % of the normals flipped against the true ones. The scan has
// range noise of about a third of the spacing (0.003 at a spacing near 0.009), which tilts the
// PCA normals by about 3 degrees on average: the normal of a point seen within that angle of
// its tangent plane is a coin toss for the point-wise rule.
TEST(Orientation, ViewpointOneSidedBumpyScan)
{
  const Eigen::Vector3d sensor(-1.0, 0.5, 0.3);
  const shapes::Scan scan = shapes::BumpyScan(30000, { sensor }, 0.003, 5);
  ASSERT_GT(scan.Grazing, 0.1); // the case the vote is for
  const double flipped = FlippedTowards(scan, sensor);
  std::printf("%td points, %.1f %% grazing: %.3f %% flipped\n", scan.P.cols(),
    100.0 * scan.Grazing, 100.0 * flipped);
  EXPECT_LE(flipped, 0.005);
}

// Two scan positions on opposite sides, each point with the sensor that saw it (a per-point
// array, as scanner data carries): the same bound. One fixed viewpoint for all would be on the
// wrong side for the other scan's grazing points.
TEST(Orientation, PerPointSensors)
{
  const shapes::Scan scan = shapes::BumpyScan(
    30000, { Eigen::Vector3d(-1.0, 0.3, 0.3), Eigen::Vector3d(2.0, 0.7, 0.25) }, 0.003, 5);
  const double flipped = FlippedTowards(scan, scan.Sensors);
  std::printf("%td points, two sensors: %.3f %% flipped\n", scan.P.cols(), 100.0 * flipped);
  EXPECT_LE(flipped, 0.005);
}

// The sign of the reference where it is defined, point by point; a NaN or perpendicular
// reference leaves the normal.
TEST(Orientation, FollowsReference)
{
  Normals normals(3, 4), reference(3, 4);
  normals << 0.0, 0.0, 0.0, 0.0, //
    0.0, 0.0, 0.0, 1.0,          //
    1.0, 1.0, 1.0, 0.0;
  reference << 0.0, 0.0, 1.0, std::nan(""), //
    0.0, 0.0, 0.0, 0.0,                      //
    -1.0, 0.5, 0.0, 0.0;
  EXPECT_EQ(OrientLike(reference, normals), 1);
  EXPECT_DOUBLE_EQ(normals(2, 0), -1.0);
  EXPECT_DOUBLE_EQ(normals(2, 1), 1.0);
  EXPECT_DOUBLE_EQ(normals(2, 2), 1.0);
  EXPECT_DOUBLE_EQ(normals(1, 3), 1.0);
}
