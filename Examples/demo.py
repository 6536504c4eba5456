"""The LaplaceBeltrami demo: a generated torus cloud -> normals -> AVD area elements ->
Laplace-Beltrami eigenvectors, written as .vtp files, a CSV of the spectrum and a PNG render.

usage: xvfb-run -a pvbatch Examples/demo.py [--plugin PATH] [--output DIR] [--points N]
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "Testing", "Python"))
import lbo_shapes  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import (  # noqa: E402
    ColorBy, CreateView, GetActiveCamera, GetColorTransferFunction, GetScalarBar, LoadPlugin, SetActiveView, SaveScreenshot, Show,
    XMLPolyDataReader)
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--plugin", default=os.path.join(
    here, "..", "build", "lib", "paraview-plugins", "LaplaceBeltrami", "LaplaceBeltrami.so"))
parser.add_argument("--output", default=os.path.join(here, "..", "demo-output"))
parser.add_argument("--points", type=int, default=12000)
parser.add_argument("--eigenvector", type=int, default=6, help="the eigenvector to render")
args = parser.parse_args()
os.makedirs(args.output, exist_ok=True)


def write(data, name):
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(args.output, name))
    writer.SetDataModeToBinary()  # this VTK build cannot read back appended-data files
    writer.SetInputData(data)
    if writer.Write() != 1:
        sys.exit("could not write " + name)
    return writer.GetFileName()


# The input: i.i.d. points on a torus (major radius 1, minor radius 0.4), as a raw scan would be.
cloud_path = write(lbo_shapes.to_polydata(lbo_shapes.random_torus(args.points, seed=1)), "torus_cloud.vtp")

LoadPlugin(args.plugin, remote=False, ns=globals())
reader = XMLPolyDataReader(FileName=[cloud_path])
normals = LaplaceBeltramiNormals(Input=reader)  # noqa: F821
areas = LaplaceBeltramiAreaElements(Input=normals)  # noqa: F821
eigen = LaplaceBeltramiEigenvectors(Input=areas, NumberOfEigenpairs=20)  # noqa: F821
eigen.UpdatePipeline()

result = servermanager.Fetch(eigen)
result_path = write(result, "torus_eigenvectors.vtp")
values = numpy_support.vtk_to_numpy(result.GetFieldData().GetArray("Eigenvalues"))
area = numpy_support.vtk_to_numpy(result.GetPointData().GetArray("AreaElement"))
exact_area = 4 * math.pi ** 2 * 1.0 * 0.4
with open(os.path.join(args.output, "eigenvalues.csv"), "w", newline="") as f:
    out = csv.writer(f)
    out.writerow(["Index", "Eigenvalue"])
    out.writerows((j, "%.10g" % v) for j, v in enumerate(values))

# Render the chosen eigenvector with a diverging colour map centred on 0.
name = "Eigenvector_%03d" % args.eigenvector
view = CreateView("RenderView")
SetActiveView(view)
view.ViewSize = [1200, 800]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
display = Show(eigen, view)
display.SetRepresentationType("Points")
display.PointSize = 6
display.RenderPointsAsSpheres = 1
ColorBy(display, ("POINTS", name))
lut = GetColorTransferFunction(name)
lut.ApplyPreset("Cool to Warm", True)
bound = float(np.abs(numpy_support.vtk_to_numpy(result.GetPointData().GetArray(name))).max())
lut.RescaleTransferFunction(-bound, bound)
display.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
bar.Title = "%s (eigenvalue %.3f)" % (name, values[args.eigenvector])
bar.ComponentTitle = ""
view.CameraPosition = [2.2, -2.6, 2.4]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
GetActiveCamera().Dolly(1.5)
picture = os.path.join(args.output, "torus_eigenvector.png")
SaveScreenshot(picture, view, ImageResolution=[1200, 800])

print("input cloud:   %s (%d points)" % (cloud_path, args.points))
print("result:        %s" % result_path)
print("picture:       %s (%s)" % (picture, name))
print("total area:    %.5f (torus: %.5f, %+.2f %%)" % (area.sum(), exact_area, 100 * (area.sum() / exact_area - 1)))
print("eigenvalues:   " + " ".join("%.4f" % v for v in values))
