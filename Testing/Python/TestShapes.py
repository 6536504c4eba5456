"""The generated test clouds: the Eight (two-hole torus with non-uniform density) and the folded
square, checked against their definitions and, for the Eight, against an independent mesh."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402

import laplacebeltrami as lb  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D, vtkMassProperties  # noqa: E402

check = lbo_shapes.Checks("TestShapes")


def mesh_area(h):
    """Area of the Eight's zero set meshed by flying edges on a grid of spacing h."""
    low, high = np.array([-2.7, -1.55, -0.7]), np.array([2.7, 1.55, 0.7])
    dims = np.ceil((high - low) / h).astype(int) + 1
    z, y, x = np.meshgrid(*[low[i] + h * np.arange(dims[i]) for i in (2, 1, 0)], indexing="ij")
    f, _ = lbo_shapes.eight_function(np.column_stack((x.ravel(), y.ravel(), z.ravel())))
    grid = vtkImageData()
    grid.SetDimensions(*dims)
    grid.SetOrigin(*low)
    grid.SetSpacing(h, h, h)
    grid.GetPointData().SetScalars(numpy_support.numpy_to_vtk(f, deep=True))
    contour = vtkFlyingEdges3D()
    contour.SetInputData(grid)
    contour.SetValue(0, 0.0)
    mass = vtkMassProperties()
    mass.SetInputConnection(contour.GetOutputPort())
    mass.Update()
    return mass.GetSurfaceArea()


# The Eight: on its surface, within its bounds, reproducible, twice as dense on the right.
n = 4000
xyz = lbo_shapes.eight(n, seed=0)
f, _ = lbo_shapes.eight_function(xyz)
check(xyz.shape == (n, 3) and np.abs(f).max() < 1e-10, "the Eight: %d points on the zero set" % n)
check(np.array_equal(xyz, lbo_shapes.eight(n, seed=0)), "the Eight is reproducible")
check(np.abs(xyz[:, 0]).max() < 1.15 + 1.0 + 0.4 + 0.01 and np.abs(xyz[:, 2]).max() < 0.6, "the Eight's extent")
right, left = xyz[:, 0] > 0.6, xyz[:, 0] < -0.6
# The handles are mirror images, so the counts beyond |x| = 0.6 have the ratio of the densities
# there, 1.86-2 (the density changes smoothly across x = 0); binomial counts of about 1300 and 650
# give a standard deviation of 0.1 for the ratio: 4 of them either side.
ratio = right.sum() / left.sum()
check(1.5 < ratio < 2.4, "right handle twice as dense: count ratio %.2f" % ratio)

# Its AVD area elements: half as large where the cloud is twice as dense, and a total equal to the
# area of an independent mesh of the same implicit surface. The mesh areas at spacing 0.05 and
# 0.025 differ by 0.04 %, so the mesh is exact to that; the AVD total of 4000 i.i.d. points is
# 1.2-1.4 % low (seeds 0-2) and its error shrinks 4x at 4x the points (curvature, O(h^2)): 2.5 %.
areas = lb.vtkLaplaceBeltramiAreaElements()
areas.SetInputData(lbo_shapes.to_polydata(xyz))
areas.Update()
area = numpy_support.vtk_to_numpy(areas.GetOutput().GetPointData().GetArray("AreaElement"))
mesh = mesh_area(0.025)
check(abs(mesh_area(0.05) / mesh - 1) < 0.002, "the mesh area %.4f has converged" % mesh)
check(abs(area.sum() / mesh - 1) < 0.025, "AVD total area %.4f within 2.5 %% of the mesh's %.4f" % (area.sum(), mesh))
share = area[right].mean() / area[left].mean()
check(0.4 < share < 0.6, "area elements on the dense handle are half as large: %.2f" % share)

# The folded square: an n x n grid, the fold an isometry, the halves at the given angle.
for angle in (0.0, 30.0, 70.0, 120.0):
    grid = lbo_shapes.folded_square(101, angle)
    check(grid.shape == (101 * 101, 3), "folded square %g: 101 x 101 points" % angle)
    rows = grid.reshape(101, 101, 3)
    steps = np.linalg.norm(np.diff(rows, axis=0), axis=2)   # spacing along x, 1/100 in the flat square
    check(np.abs(steps - 0.01).max() < 1e-12, "folded square %g: the fold keeps lengths" % angle)
    tangent = rows[-1, 0] - rows[50, 0]                      # the right half's direction from the fold
    check(abs(math.degrees(math.atan2(tangent[2], tangent[0])) - angle) < 1e-9, "folded square %g: angle" % angle)

sys.exit(check.report())
