"""A ParaView batch pipeline: read a point cloud (PLY or VTP), add normals, area elements and
Laplace-Beltrami eigenvectors, and save screenshots of a few eigenvectors, the area elements and
the spectrum chart.

usage: xvfb-run -a pvbatch Examples/pipeline_pvbatch.py [CLOUD.ply|CLOUD.vtp] [--plugin PATH]
           [--output DIR] [--points N]
Without a cloud it writes and reads OUTPUT/eight.ply: the two-hole torus 'Eight', N points.
"""
import argparse
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "Testing", "Python"))
import lbo_shapes  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import (  # noqa: E402
    ColorBy, CreateView, LoadPlugin, OpenDataFile, OutputPort, SaveScreenshot, Show)
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkIOPLY import vtkPLYWriter  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("cloud", nargs="?", help="a .ply or .vtp point cloud")
parser.add_argument("--plugin", default=os.path.join(
    here, "..", "build", "lib", "paraview-plugins", "LaplaceBeltrami", "LaplaceBeltrami.so"))
parser.add_argument("--output", default="pipeline-output")
parser.add_argument("--points", type=int, default=8000)
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)

if args.cloud is None:
    args.cloud = os.path.join(args.output, "eight.ply")
    writer = vtkPLYWriter()
    writer.SetFileName(args.cloud)
    writer.SetInputData(lbo_shapes.to_polydata(lbo_shapes.eight(args.points)))
    writer.Write()

LoadPlugin(args.plugin, remote=False, ns=globals())
reader = OpenDataFile(args.cloud)  # PLYReader or XMLPolyDataReader, from the extension
normals = LaplaceBeltramiNormals(Input=reader)  # noqa: F821
areas = LaplaceBeltramiAreaElements(Input=normals)  # noqa: F821
eigen = LaplaceBeltramiEigenvectors(Input=areas, NumberOfEigenpairs=12)  # noqa: F821
eigen.UpdatePipeline()

# The points coloured by an array. Eigenvector colour maps are Cool to Warm, centred on 0 by the
# plugin when created; ColorBy rescales to [min, max], so centre them again after it.
view = CreateView("RenderView", ViewSize=[900, 600], OrientationAxesVisibility=0)
display = Show(eigen, view, Representation="Points", PointSize=4, RenderPointsAsSpheres=1)
view.CameraPosition, view.CameraViewUp = [0.0, -4.0, 6.0], [0.0, 0.0, 1.0]
view.ResetCamera()
for name in ["AreaElement"] + ["Eigenvector_%03d" % j for j in (1, 2, 3, 6)]:
    ColorBy(display, ("POINTS", name))
    if name.startswith("Eigenvector"):
        bound = max(abs(v) for v in eigen.PointData[name].GetRange())
        display.LookupTable.RescaleTransferFunction(-bound, bound)
    display.SetScalarBarVisibility(view, True)
    SaveScreenshot(os.path.join(args.output, name + ".png"), view, ImageResolution=[900, 600])
    display.SetScalarBarVisibility(view, False)

# The spectrum (output port 1): the plugin shows it as Eigenvalue against Index.
chart = CreateView("XYChartView", ViewSize=[700, 450], BottomAxisTitle="Index", LeftAxisTitle="Eigenvalue")
Show(OutputPort(eigen, 1), chart)
SaveScreenshot(os.path.join(args.output, "spectrum.png"), chart, ImageResolution=[700, 450])

# The numbers, fetched from the (here built-in) server: total area and the spectrum.
result = servermanager.Fetch(eigen)
area = numpy_support.vtk_to_numpy(result.GetPointData().GetArray("AreaElement"))
values = numpy_support.vtk_to_numpy(result.GetFieldData().GetArray("Eigenvalues"))
print("%s: %d points, surface area %.4f" % (args.cloud, result.GetNumberOfPoints(), area.sum()))
print("eigenvalues: " + " ".join("%.4f" % v for v in values))
print("screenshots in", args.output)
