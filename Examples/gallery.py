"""The LaplaceBeltrami gallery: writes PNG pictures of eigenvectors and spectra into a folder.

usage: xvfb-run -a pvbatch Examples/gallery.py OUTPUT_DIR [--plugin PATH] [--points N] [--grid N]

  sphere_eigenvectors.png       eigenvectors 1-8 of a Fibonacci sphere (l = 1: 1-3, l = 2: 4-8)
  folded_square_<METHOD>.png    one per AreaMethod: the square folded by 0, 30, 70, 120 degrees,
                                coloured by Eigenvector_003 (Neumann mode cos(pi x) cos(pi y))
  spectrum.png                  eigenvalue against index: sphere and square (with the exact
                                values), and the Eight
  eight_eigenvectors.png        eigenvectors 1-4 of the Eight (two-hole torus, right handle twice
                                as dense)
  eight_reconstruction.png      the Eight rebuilt from its first 10, 50 and 200 eigenvectors
                                (Eq. 18), coloured by the distance to the input points
"""
import argparse
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "Testing", "Python"))
sys.path.insert(0, here)
import lbo_shapes  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import (  # noqa: E402
    ColorBy, CreateView, Delete, LoadPlugin, PVTrivialProducer, SaveScreenshot, Show, Text)
from vtkmodules.util import numpy_support  # noqa: E402
from lbo_images import tile  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("output")
parser.add_argument("--plugin", default=os.path.join(
    here, "..", "build", "lib", "paraview-plugins", "LaplaceBeltrami", "LaplaceBeltrami.so"))
parser.add_argument("--points", type=int, default=8000, help="points of the sphere and the Eight")
parser.add_argument("--grid", type=int, default=101, help="the folded square is a grid of N x N")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, remote=False, ns=globals())
PANEL = [480, 400]


def eigenvectors(xyz, count, **settings):
    """The eigenvector filter on a cloud given as an (n, 3) array, updated."""
    cloud = PVTrivialProducer()
    cloud.GetClientSideObject().SetOutput(lbo_shapes.to_polydata(xyz))
    eigen = LaplaceBeltramiEigenvectors(Input=cloud, NumberOfEigenpairs=count, **settings)  # noqa: F821
    eigen.UpdatePipeline()
    return eigen


def spectrum(eigen):
    table = servermanager.Fetch(eigen, idx=1)
    return numpy_support.vtk_to_numpy(table.GetColumnByName("Eigenvalue"))


def panel(eigen, name, path, direction, title="", zoom=1.4, flip=False, centred=True, bound=None):
    """Saves the points of `eigen` seen from `direction` (towards the centre), coloured by point
    array `name` on a Cool to Warm map centred on 0, reversed when `flip` (an eigenvector's sign
    is arbitrary)."""
    view = CreateView("RenderView", ViewSize=PANEL, OrientationAxesVisibility=0,
                      UseColorPaletteForBackground=0, Background=[1, 1, 1])
    display = Show(eigen, view, Representation="Points", PointSize=5, RenderPointsAsSpheres=1,
                   UseSeparateColorMap=1)
    ColorBy(display, ("POINTS", name))
    bound = bound or max(abs(v) for v in eigen.PointData[name].GetRange())
    display.LookupTable.ApplyPreset("Cool to Warm" if centred else "Viridis (matplotlib)", True)
    display.LookupTable.RescaleTransferFunction(-bound if centred else 0.0, bound)
    if flip:
        display.LookupTable.InvertTransferFunction()
    bounds = eigen.GetDataInformation().GetBounds()
    centre = np.array([bounds[0] + bounds[1], bounds[2] + bounds[3], bounds[4] + bounds[5]]) / 2
    view.CameraFocalPoint = centre
    view.CameraPosition = centre + direction
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    view.GetActiveCamera().Dolly(zoom)
    if title:
        Show(Text(Text=title), view, FontSize=22, Color=[0.1, 0.1, 0.1], WindowLocation="Upper Center")
    SaveScreenshot(path, view, ImageResolution=PANEL)
    Delete(view)
    return path


def value_at(eigen, name, index):
    return numpy_support.vtk_to_numpy(servermanager.Fetch(eigen).GetPointData().GetArray(name))[index]


def temp(name):
    return os.path.join(args.output, "_" + name + ".png")


# Eigenvectors 1-8 of the sphere: the three l = 1 modes, then five l = 2 modes.
sphere = eigenvectors(lbo_shapes.fibonacci_sphere(args.points), 9)
tile([panel(sphere, "Eigenvector_%03d" % j, temp("sphere%d" % j), (2.5, -4.0, 2.0), "Eigenvector %d" % j, 1.2)
      for j in range(1, 9)], 4, os.path.join(args.output, "sphere_eigenvectors.png"))

# The folded square, for every AreaMethod the plugin offers. Folding is an isometry, so an intrinsic
# operator gives the same eigenvector at every angle. Each panel looks into the fold (along the
# mean of the two halves' normals, from the front) and shows the mode positive at the corner (0, 0).
square_values = None
for method in sphere.GetProperty("AreaMethod").Available:  # AVD, PBMH, and any added later
    paths = []
    for angle in (0, 30, 70, 120):
        square = eigenvectors(lbo_shapes.folded_square(args.grid, angle), 6, AreaMethod=method)
        if angle == 0 and square_values is None:
            square_values = spectrum(square)
        half = math.radians(angle) / 2
        direction = 3.0 * np.array((-math.sin(half), -1.0, math.cos(half) + 0.3))
        paths.append(panel(square, "Eigenvector_003", temp("square%d" % angle), direction,
                           "%s, %d degrees" % (method, angle), 0.95, value_at(square, "Eigenvector_003", 0) < 0))
    tile(paths, 4, os.path.join(args.output, "folded_square_%s.png" % method))

# The Eight: a real-looking genus-2 shape sampled non-uniformly.
eight = eigenvectors(lbo_shapes.eight(args.points), 13)
tile([panel(eight, "Eigenvector_%03d" % j, temp("eight%d" % j), (0.0, -3.0, 6.0), "Eigenvector %d" % j)
      for j in range(1, 5)], 2, os.path.join(args.output, "eight_eigenvectors.png"))

# Spectral reconstruction of the Eight (the paper's Fig. 13): coarse shape from few bases.
bases = min(200, args.points)
basis = eigenvectors(lbo_shapes.eight(args.points), bases)
rebuilt = [LaplaceBeltramiReconstruction(Input=basis, NumberOfBases=b) for b in (10, 50, bases)]  # noqa: F821
worst = max(abs(v) for v in rebuilt[0].PointData["ReconstructionError"].GetRange())  # one scale for all
tile([panel(r, "ReconstructionError", temp("rebuilt%d" % r.NumberOfBases), (0.0, -3.0, 6.0),
            "%d bases" % r.NumberOfBases, centred=False, bound=worst) for r in rebuilt],
     3, os.path.join(args.output, "eight_reconstruction.png"))

# The spectra, with the exact values of the sphere, l(l+1), and of the square, pi^2 (p^2 + q^2).
sphere_exact = [l * (l + 1) for l in range(3) for _ in range(2 * l + 1)]
square_exact = sorted(math.pi ** 2 * (p * p + q * q) for p in range(3) for q in range(3))[:len(square_values)]
figure, plots = plt.subplots(1, 3, figsize=(12, 4), dpi=100)
for axes, values, exact, title in (
        (plots[0], spectrum(sphere), sphere_exact, "unit sphere, %d points" % args.points),
        (plots[1], square_values, square_exact, "unit square, %d x %d grid" % (args.grid, args.grid)),
        (plots[2], spectrum(eight), None, "the Eight, %d points" % args.points)):
    if exact:
        axes.plot(exact, "k_", markersize=16, label="exact")
    axes.plot(values, "o", label="LaplaceBeltramiEigenvectors")
    axes.set(title=title, xlabel="Index", ylabel="Eigenvalue")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8, loc="lower right")
figure.tight_layout()
figure.savefig(os.path.join(args.output, "spectrum.png"))
print("wrote", os.path.join(args.output, "spectrum.png"))

written = set(name for name in os.listdir(args.output) if os.path.getsize(os.path.join(args.output, name)) > 0)
expected = {"sphere_eigenvectors.png", "spectrum.png", "eight_eigenvectors.png", "eight_reconstruction.png"}
expected |= {"folded_square_%s.png" % m for m in sphere.GetProperty("AreaMethod").Available}
sys.exit("missing: %s" % sorted(expected - written) if expected - written else 0)
