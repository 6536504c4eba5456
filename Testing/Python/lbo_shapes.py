"""Generated point clouds, a small check collector and the helpers the numpy tests share, for the
Python tests and examples."""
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


def random_disk_with_rim(n, seed=0):
    """n i.i.d. points uniform in the unit disk (z = 0), then a rim of points evenly spaced on the
    unit circle at their mean spacing sqrt(pi / n), as an (n + rim, 3) array."""
    rng = np.random.default_rng(seed)
    r, phi = np.sqrt(rng.uniform(0.0, 1.0, n)), rng.uniform(0.0, 2.0 * math.pi, n)
    rim = int(round(2.0 * math.pi / math.sqrt(math.pi / n)))
    t = 2.0 * math.pi * np.arange(rim) / rim
    return np.vstack([np.column_stack((r * np.cos(phi), r * np.sin(phi), np.zeros(n))),
                      np.column_stack((np.cos(t), np.sin(t), np.zeros(rim)))])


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


def folded_square(n=101, angle=0.0):
    """An n x n grid of the unit square folded along its middle line x = 1/2 by `angle` degrees
    (0: flat), as an (n*n, 3) array; the half x > 1/2 is rotated about that line."""
    u, v = np.meshgrid(np.linspace(0.0, 1.0, n), np.linspace(0.0, 1.0, n), indexing="ij")
    u, v = u.ravel(), v.ravel()
    t = math.radians(angle)
    right = u > 0.5
    x = np.where(right, 0.5 + (u - 0.5) * math.cos(t), u)
    z = np.where(right, (u - 0.5) * math.sin(t), 0.0)
    return np.column_stack((x, v, z))


# The 'Eight': two tori (major radius 1, minor radius 0.4) around the z axis through (-1.15, 0, 0)
# and (1.15, 0, 0), joined by a smooth union of their signed distances with blend width 0.3.
EIGHT_CENTRES = (-1.15, 1.15)
EIGHT_MAJOR, EIGHT_MINOR, EIGHT_BLEND = 1.0, 0.4, 0.3


def eight_function(xyz):
    """The implicit function of the Eight and its gradient at the points xyz (n x 3): negative
    inside, zero on the surface, close to the signed distance near it."""
    x, y, z = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    d, grad = [], []
    for c in EIGHT_CENTRES:
        rho = np.hypot(x - c, y)                 # distance from the torus axis
        q = np.hypot(rho - EIGHT_MAJOR, z)       # distance from the core circle
        d.append(q - EIGHT_MINOR)
        with np.errstate(divide="ignore", invalid="ignore"):  # no gradient on the axis and core
            radial = (rho - EIGHT_MAJOR) / (q * rho)
            grad.append(np.column_stack(((x - c) * radial, y * radial, z / q)))
    # Smooth union min(d0, d1) ~ (d0 + d1 - sqrt((d0 - d1)^2 + blend^2)) / 2, smooth everywhere.
    s = np.sqrt((d[0] - d[1]) ** 2 + EIGHT_BLEND ** 2)
    w0 = 0.5 * (1.0 - (d[0] - d[1]) / s)
    return 0.5 * (d[0] + d[1] - s), w0[:, None] * grad[0] + (1.0 - w0)[:, None] * grad[1]


def eight(n, density_ratio=2.0, seed=0):
    """n random points on the Eight, the two-hole torus of the paper's 'Eight' model, as an (n, 3)
    array. The right handle (x > 0) is sampled density_ratio times as densely as the left one,
    with a smooth change of density across the middle (x = 0).

    Candidates are drawn uniformly by area on both tori, those inside the other torus dropped,
    and projected on the surface by Newton steps along the gradient; thinning with probability
    proportional to the wanted density then gives the non-uniform sampling."""
    rng = np.random.default_rng(seed)
    points = np.empty((0, 3))
    while len(points) < n:
        m = 4 * n
        candidates = np.vstack([random_torus(m // 2, EIGHT_MAJOR, EIGHT_MINOR, rng.integers(2**32))
                                + (c, 0.0, 0.0) for c in EIGHT_CENTRES])
        # Drop the candidates inside the other torus: that part of each torus is not on the union.
        f, _ = eight_function(candidates)
        outside = f > -0.5 * EIGHT_BLEND
        candidates = candidates[outside]
        for _ in range(8):
            f, g = eight_function(candidates)
            candidates -= (f / np.einsum("ij,ij->i", g, g))[:, None] * g
        f, _ = eight_function(candidates)
        keep = np.abs(f) < 1e-10
        density = 1.0 + (density_ratio - 1.0) / (1.0 + np.exp(-candidates[:, 0] / 0.2))
        keep &= rng.uniform(0.0, density_ratio, len(candidates)) < density
        points = np.vstack((points, candidates[keep]))
    return points[rng.permutation(len(points))[:n]]


def run(algorithm, cloud):
    """The filter run directly on the cloud (a vtkPolyData); returns its output."""
    algorithm.SetInputData(cloud)
    algorithm.Update()
    return algorithm.GetOutput()


def point(output, name):
    """A point array of a filter's output as numpy."""
    return numpy_support.vtk_to_numpy(output.GetPointData().GetArray(name))


def field(output, name):
    """A field array of a filter's output as numpy."""
    return numpy_support.vtk_to_numpy(output.GetFieldData().GetArray(name))


def same(a, b):
    """Bit for bit: the numpy functions run the same filters on the same values."""
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b)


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
