"""Two samplings of one scan put in correspondence, and a field carried across (pvbatch).

usage: xvfb-run -a pvbatch Examples/correspondence.py OUTPUT_DIR [--plugin PLUGIN.so]
           [--scan Testing/Data/scans/dragon_100k.ply] [--points 30000]

Takes two disjoint random sets of --points vertices of the scan; the second (the target) is
rotated, moved, scaled by 1.3 and given Gaussian noise of 0.25 % of sqrt(area), and carries the
height of its clean points (y of the scan's frame) as the point array Height. The Laplace-Beltrami
Correspondence proxy maps the source onto it at its defaults and transfers Height. Prints the time
and the error of the map (the distance of each mapped point, taken back to the source frame, to
the source point, in units of sqrt(source area)), and writes into OUTPUT_DIR:
  correspondence.png   the target (moved, scaled, noisy) coloured by Height, and the source
                       coloured by Height_Transferred
"""
import os
import sys
import time

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
from lbo_images import SCANS, example_arguments, frame_and_save, tile  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import ColorBy, CreateView, LoadPlugin, PVTrivialProducer, Show  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYReader  # noqa: E402

parser = example_arguments(__doc__)
parser.add_argument("--scan", default=os.path.join(SCANS, "dragon_100k.ply"))
parser.add_argument("--points", type=int, default=30000)
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)
LoadPlugin(args.plugin, remote=False, ns=globals())
PANEL = [480, 400]

if not os.path.exists(args.scan):
    sys.exit("missing scan %s: run .ci/fetch-scans" % args.scan)
reader = vtkPLYReader()
reader.SetFileName(args.scan)
reader.Update()
xyz = numpy_support.vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).astype(float)
if 2 * args.points > len(xyz):
    sys.exit("the scan has %d vertices, fewer than two sets of %d" % (len(xyz), args.points))
rng = np.random.default_rng(28)
order = rng.permutation(len(xyz))
source_xyz, target_clean = xyz[order[:args.points]], xyz[order[args.points:2 * args.points]]


def producer(points, **arrays):
    """A pipeline source holding the points (one vertex cell each, so that they render) and point
    arrays."""
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    cloud = vtkPolyData()
    cloud.SetPoints(vtk_points)
    vertices = vtkCellArray()
    vertices.SetData(numpy_support.numpy_to_vtkIdTypeArray(np.arange(len(points) + 1), deep=True),
                     numpy_support.numpy_to_vtkIdTypeArray(np.arange(len(points)), deep=True))
    cloud.SetVerts(vertices)
    for name, values in arrays.items():
        array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values), deep=True)
        array.SetName(name)
        cloud.GetPointData().AddArray(array)
    result = PVTrivialProducer()
    result.GetClientSideObject().SetOutput(cloud)
    return result


# The target: noise of 0.25 % sqrt(area) on the clean points (the area is the source's
# AreaElement sum, also the unit of the errors), then rotated by 1 rad about (1, 2, 3), scaled by
# 1.3 and moved.
source = producer(source_xyz)
areas = LaplaceBeltramiAreaElements(Input=source)  # noqa: F821
areas.UpdatePipeline()
area = numpy_support.vtk_to_numpy(servermanager.Fetch(areas).GetPointData().GetArray("AreaElement")).sum()
axis = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
rotation = np.eye(3) + np.sin(1.0) * k + (1.0 - np.cos(1.0)) * k @ k
noisy = target_clean + rng.normal(0.0, 0.0025 * np.sqrt(area), target_clean.shape)
target = producer(1.3 * noisy @ rotation.T + np.array([0.5, -0.2, 0.3]), Height=target_clean[:, 1])

corr = LaplaceBeltramiCorrespondence(Input=source, Target=target, TransferArrays=["Height"])  # noqa: F821
start = time.time()
corr.UpdatePipeline()
seconds = time.time() - start
out = servermanager.Fetch(corr)
ids = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("CorrespondingPointId"))
error = np.linalg.norm(target_clean[ids] - source_xyz, axis=1) / np.sqrt(area)
height = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("Height_Transferred"))
assert np.array_equal(height, target_clean[ids, 1])
print("correspondence of %d -> %d points (eigenbases included): %.1f s; mean error %.3f %%, "
      "95 %% within %.3f %% of sqrt(area)" % (len(source_xyz), len(target_clean), seconds,
                                              100.0 * error.mean(), 100.0 * np.percentile(error, 95)))


def panel(proxy, name, path, direction, up, title):
    view = CreateView("RenderView", ViewSize=PANEL, OrientationAxesVisibility=0,
                      UseColorPaletteForBackground=0, Background=[1, 1, 1])
    display = Show(proxy, view, Representation="Points", PointSize=2, RenderPointsAsSpheres=1,
                   UseSeparateColorMap=1)
    ColorBy(display, ("POINTS", name))
    display.LookupTable.ApplyPreset("Viridis (matplotlib)", True)
    display.LookupTable.RescaleTransferFunction(float(target_clean[:, 1].min()), float(target_clean[:, 1].max()))
    return frame_and_save(view, proxy, direction, up, title, path, PANEL)


# Each seen from the same side of the dragon: the target's view direction and up turned with it.
front, up = np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0])
tile([panel(target, "Height", os.path.join(args.output, "_t.png"), rotation @ front, rotation @ up,
            "target (moved, x1.3, noisy): Height"),
      panel(corr, "Height_Transferred", os.path.join(args.output, "_s.png"), front, up,
            "source: Height carried over")],
     2, os.path.join(args.output, "correspondence.png"))
