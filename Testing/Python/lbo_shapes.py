"""Generated point clouds and a small check collector for the Python tests and examples."""
import math

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData


def to_polydata(xyz, **arrays):
    """A vtkPolyData holding the points xyz (n x 3) and the given point arrays."""
    points = vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    for name, values in arrays.items():
        array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=True)
        array.SetName(name)
        cloud.GetPointData().AddArray(array)
    return cloud


def fibonacci_sphere(n, radius=1.0):
    """n near-uniform points of the Fibonacci spiral on a sphere, as an (n, 3) array."""
    i = np.arange(n, dtype=np.float64)
    z = 1.0 - (2.0 * i + 1.0) / n
    r = np.sqrt(1.0 - z * z)
    phi = math.pi * (3.0 - math.sqrt(5.0)) * i
    return radius * np.column_stack((r * np.cos(phi), r * np.sin(phi), z))


def random_torus(n, major=1.0, minor=0.4, seed=0):
    """n i.i.d. points uniform by area on a torus around the z axis, as an (n, 3) array."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(0.0, 2.0 * math.pi, 4 * n)
    v = rng.uniform(0.0, 2.0 * math.pi, 4 * n)
    # Rejection sampling: the area density is proportional to major + minor cos(v).
    keep = rng.uniform(0.0, major + minor, 4 * n) < major + minor * np.cos(v)
    u, v = u[keep][:n], v[keep][:n]
    ring = major + minor * np.cos(v)
    return np.column_stack((ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)))


class Checks:
    """Collects named checks; report() prints the failures and gives the exit status."""

    def __init__(self, name):
        self.name = name
        self.total = 0
        self.failures = []

    def __call__(self, condition, what):
        self.total += 1
        if not condition:
            self.failures.append(what)
            print("FAILED:", what)

    def report(self):
        print("%s: %d of %d checks failed" % (self.name, len(self.failures), self.total))
        return 1 if self.failures else 0
