"""The applications of the operator on real scans, as pictures: spectral low-pass and implicit heat
filtering of a noisy scan, geodesic distance isolines, the heat kernel signature and the curve
skeleton (the paper's Fig. 13 multi-scale reconstruction is Examples/fig13.py).

usage: xvfb-run -a pvbatch Examples/applications.py OUTPUT_DIR [--plugin PLUGIN.so]
           [--dragon Testing/Data/scans/dragon_23k.ply] [--bunny Testing/Data/scans/bunny_1k8.ply]

Writes into OUTPUT_DIR:
  applications_denoise.png   the bunny with Gaussian noise of half its spacing; low-pass (200
                             bases) and implicit heat flow, coloured by |Displacement|
  applications_geodesic.png  geodesic distance on the dragon from one point, banded (isolines)
  applications_hks.png       the dragon's heat kernel signature at a small and a middle time
  applications_skeleton.png  the curve skeletons (Laplacian contraction) of the dragon and the
                             bunny over their clouds, coloured by SkeletonNode
"""
import os
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from lbo_images import SCANS, example_arguments, frame_and_save, tile  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import (  # noqa: E402
    ColorBy, CreateView, LoadPlugin, OutputPort, PVTrivialProducer, Show)
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYReader  # noqa: E402

scans = SCANS
parser = example_arguments(__doc__)
parser.add_argument("--dragon", default=os.path.join(scans, "dragon_23k.ply"))
parser.add_argument("--bunny", default=os.path.join(scans, "bunny_1k8.ply"))
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, remote=False, ns=globals())
PANEL = [480, 400]


def read_cloud(path, noise=0.0, seed=1):
    """The vertices of a PLY mesh as a cloud (no cells), with Gaussian noise of `noise` median
    nearest-neighbour spacings in every direction."""
    if not os.path.exists(path):
        sys.exit("missing scan %s: run .ci/fetch-scans" % path)
    reader = vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    xyz = numpy_support.vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).astype(float)
    if noise > 0.0:
        # The spacing from the mesh's mean area per vertex is enough for the noise level.
        extent = np.ptp(xyz, axis=0)
        spacing = np.sqrt(np.prod(np.sort(extent)[1:]) * 2.0 / len(xyz))
        xyz = xyz + np.random.default_rng(seed).normal(0.0, noise * spacing, xyz.shape)
    points = vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(xyz, deep=True))
    cloud = vtkPolyData()
    cloud.SetPoints(points)
    producer = PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(cloud)
    return producer, xyz


def panel(source, name, path, direction, title, component=-1, bands=0, up=(0, 1, 0)):
    """The points of `source` seen from `direction`, coloured by `name` (its magnitude, or one
    component), with `bands` discrete colours when > 0 (isolines)."""
    view = CreateView("RenderView", ViewSize=PANEL, OrientationAxesVisibility=0,
                      UseColorPaletteForBackground=0, Background=[1, 1, 1])
    display = Show(source, view, Representation="Points", PointSize=3, RenderPointsAsSpheres=1,
                   UseSeparateColorMap=1)
    ColorBy(display, ("POINTS", name, "Magnitude" if component < 0 else str(component)))
    lut = display.LookupTable
    lut.ApplyPreset("Viridis (matplotlib)", True)
    if component >= 0:
        lut.VectorMode = "Component"
        lut.VectorComponent = component
    display.RescaleTransferFunctionToDataRange(False, True)
    if bands:
        lut.Discretize = 1
        lut.NumberOfTableValues = bands
    return frame_and_save(view, source, direction, up, title, path, PANEL)


def temp(name):
    return os.path.join(args.output, "_" + name + ".png")


front = (0, 0, 1)

# 1. Denoising: the noisy bunny, low-pass through 200 bases, and the implicit heat flow.
noisy, _ = read_cloud(args.bunny, noise=0.5)
lowpass = LaplaceBeltramiSpectralFilter(Input=noisy, NumberOfBases=200)  # noqa: F821
heat = LaplaceBeltramiSpectralFilter(Input=noisy, Method="Implicit", Transfer="Heat")  # noqa: F821
start = time.time()
lowpass.UpdatePipeline()
heat.UpdatePipeline()
print("denoising: %.1f s" % (time.time() - start))
for f in (lowpass, heat):
    d = numpy_support.vtk_to_numpy(servermanager.Fetch(f).GetPointData().GetArray("Displacement"))
    assert np.all(np.isfinite(d)) and np.abs(d).max() > 0.0
tile([panel(lowpass, "Displacement", temp("l"), front, "low-pass, 200 bases: |Displacement|"),
      panel(heat, "Displacement", temp("h"), front, "implicit heat flow: |Displacement|")],
     2, os.path.join(args.output, "applications_denoise.png"))

# 2. Geodesic distance on the dragon from its highest point, in 16 bands.
dragon, xyz = read_cloud(args.dragon)
source = vtkDoubleArray()
source.SetName("Source")
values = np.zeros(len(xyz))
values[int(np.argmax(xyz[:, 1]))] = 1.0
dragon_data = dragon.GetClientSideObject().GetOutputDataObject(0)
dragon_data.GetPointData().AddArray(numpy_support.numpy_to_vtk(values, deep=True))
dragon_data.GetPointData().GetArray(0).SetName("Source")
dragon.MarkModified(dragon)
geodesic = LaplaceBeltramiGeodesicDistance(Input=dragon, SourceArray=["POINTS", "Source"])  # noqa: F821
start = time.time()
geodesic.UpdatePipeline()
print("geodesic distance on %d points: %.1f s" % (len(xyz), time.time() - start))
phi = numpy_support.vtk_to_numpy(servermanager.Fetch(geodesic).GetPointData().GetArray("GeodesicDistance"))
assert np.all(np.isfinite(phi)) and phi.min() == 0.0 and phi.max() > 0.0
tile([panel(geodesic, "GeodesicDistance", temp("g"), front, "geodesic distance (heat method)", bands=16)],
     1, os.path.join(args.output, "applications_geodesic.png"))

# 3. The heat kernel signature at a small and a middle time.
signatures = LaplaceBeltramiSignatures(Input=dragon, NumberOfEigenpairs=200, NumberOfTimes=8)  # noqa: F821
start = time.time()
signatures.UpdatePipeline()
print("signatures (200 eigenpairs): %.1f s" % (time.time() - start))
times = numpy_support.vtk_to_numpy(servermanager.Fetch(signatures).GetFieldData().GetArray("HeatKernelTimes"))
tile([panel(signatures, "HeatKernelSignature", temp("k%d" % c), front, "HKS, t = %.2g" % times[c], component=c)
      for c in (0, 4)], 2, os.path.join(args.output, "applications_hks.png"))

# 4. Curve skeletons over their clouds: the lines of port 1 over the points, coloured by node.
def skeleton_panel(source, path, direction, title):
    view = CreateView("RenderView", ViewSize=PANEL, OrientationAxesVisibility=0,
                      UseColorPaletteForBackground=0, Background=[1, 1, 1])
    cloud = Show(source, view, Representation="Points", PointSize=2, Opacity=0.35,
                 UseSeparateColorMap=1)
    ColorBy(cloud, ("POINTS", "SkeletonNode"))
    cloud.LookupTable.ApplyPreset("Rainbow Uniform", True)
    cloud.RescaleTransferFunctionToDataRange(False, True)
    lines = Show(OutputPort(source, 1), view, Representation="Wireframe", LineWidth=5,
                 RenderLinesAsTubes=1, AmbientColor=[0.1, 0.1, 0.1], DiffuseColor=[0.1, 0.1, 0.1])
    lines.ColorArrayName = ["POINTS", ""]
    return frame_and_save(view, source, direction, (0, 1, 0), title, path, PANEL)


# Both at the filter's defaults.
paths = []
for name, cloud in (("dragon", dragon), ("bunny", read_cloud(args.bunny)[0])):
    skeleton = LaplaceBeltramiSkeleton(Input=cloud)  # noqa: F821
    start = time.time()
    skeleton.UpdatePipeline()
    lines = servermanager.Fetch(skeleton, idx=1)
    field = lines.GetFieldData()
    counts = tuple(int(field.GetArray(a).GetValue(0))
                   for a in ("NumberOfLoops", "NumberOfBranches", "NumberOfJunctions"))
    print("skeleton of the %s: %.1f s, %d nodes, %d loops, %d branches, %d junctions"
          % ((name, time.time() - start, lines.GetNumberOfPoints()) + counts))
    assert lines.GetNumberOfPoints() > 1 and lines.GetNumberOfLines() > 0
    paths.append(skeleton_panel(skeleton, temp("s" + name), front,
                                "%s: %d nodes, %d branches" % (name, lines.GetNumberOfPoints(), counts[1])))
tile(paths, 2, os.path.join(args.output, "applications_skeleton.png"))
