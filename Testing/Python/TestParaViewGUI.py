"""The real ParaView GUI under Xvfb, as a user meets it: opens a real scanned cloud (the 23k-point
Stanford dragon as a PLY file without faces, File > Open), applies Laplace-Beltrami Eigenvectors
from the Filters menu, colours by another eigenvector with the toolbar, applies the Operator to the
result, then opens a multiblock dataset of two clouds and applies Eigenvectors to it, and to a 3-point cloud (events in
TestParaViewGUI.xml.in, state recorded by ParaViewGUIState.py). Then checks what the GUI did:

- ParaView printed no error or warning (ParaViewMessages.py), e.g. none from the proxy XML;
- the cloud is drawn as spheres (Points, RenderPointsAsSpheres) two median nearest-neighbour
  distances wide in pixels, the camera was reset to it, and the screenshot shows it coloured in
  both signs, covering its silhouette and not darkened on its far side;
- the spectrum is a line chart of Eigenvalue against Index with axis titles, one series per block;
- the points are coloured by an eigenvector on a Cool to Warm map centred on 0;
- the Operator starts with no array selected and colours its output by MeanCurvature, on the
  robust symmetric range it records; Geodesic Distance made on it starts with no source array;
- on bad input (3 points) the filter's one error is printed and no empty chart opens.

usage: /usr/bin/python3 TestParaViewGUI.py PLUGIN.so WORKDIR SCAN.ply [PARAVIEW]
"""
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402
import ParaViewMessages  # noqa: E402

from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkCommonCore import vtkIdList  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet, vtkStaticPointLocator  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
plugin, workdir, scan = (os.path.abspath(a) for a in sys.argv[1:4])
paraview = sys.argv[4] if len(sys.argv) > 4 else shutil.which("paraview")
check = lbo_shapes.Checks("TestParaViewGUI")
shutil.rmtree(workdir, ignore_errors=True)
os.makedirs(workdir)

# The input a scanner gives: the vertices of the dragon scan alone, as an ASCII PLY cloud.
with open(scan) as f:
    lines = f.read().split("\n")
end = lines.index("end_header")
count = int(next(line for line in lines[:end] if line.startswith("element vertex")).split()[2])
xyz = np.array([[float(v) for v in line.split()[:3]] for line in lines[end + 1:end + 1 + count]])
cloud = os.path.join(workdir, "dragon_cloud.ply")
with open(cloud, "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n" % count)
    f.write("\n".join(lines[end + 1:end + 1 + count]) + "\n")

# A multiblock dataset of two clouds without cells: 2000 points of the Eight, 1500 of a sphere.
blocks = vtkMultiBlockDataSet()
blocks.SetBlock(0, lbo_shapes.to_polydata(lbo_shapes.eight(2000, seed=3)))
blocks.SetBlock(1, lbo_shapes.to_polydata(lbo_shapes.fibonacci_sphere(1500)))
multiblock = os.path.join(workdir, "two_clouds.vtm")
writer = vtkXMLMultiBlockDataWriter()
writer.SetFileName(multiblock)
writer.SetDataModeToBinary()  # this VTK build cannot read back appended-data files
writer.SetInputData(blocks)
check(writer.Write() == 1, "wrote the multiblock dataset")

# Bad input: three points, fewer than a tangent plane needs.
tiny = os.path.join(workdir, "three_points.ply")
with open(tiny, "w") as f:
    f.write("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")

events = os.path.join(workdir, "events.xml")
with open(os.path.join(here, "TestParaViewGUI.xml.in")) as f:
    text = f.read()
for key, value in (("@CLOUD@", cloud), ("@MULTIBLOCK@", multiblock), ("@TINY@", tiny),
                   ("@STATE@", os.path.join(here, "ParaViewGUIState.py")), ("@OUTPUT@", workdir)):
    text = text.replace(key, value)
with open(events, "w") as f:
    f.write(text)

# --dr: no user settings, so the test sees ParaView's defaults. The plugin is loaded at startup as
# with Tools > Manage Plugins > Auto Load. --exit ends the GUI after the events; the timeout is
# below the ctest TIMEOUT so that a hung GUI is killed here, with its Xvfb.
retry = os.path.join(here, "..", "xvfb-run-retry")  # repeats only when Xvfb failed to come up
command = [retry, "141", paraview, "--dr",
           "--plugin-search-paths=" + os.path.dirname(plugin), "--plugins=LaplaceBeltrami",
           "--test-script=" + events, "--exit"]
start = time.time()
gui = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)
try:
    log, _ = gui.communicate(timeout=240)
except subprocess.TimeoutExpired:
    os.killpg(gui.pid, signal.SIGKILL)
    log, _ = gui.communicate()
    check(False, "paraview finished within 240 s")
print(log)
print("paraview ran %.1f s" % (time.time() - start))
check(gui.returncode == 0, "paraview played every event and exited with 0 (got %s)" % gui.returncode)


def load(stage):
    try:
        with open(os.path.join(workdir, stage + ".json")) as f:
            state = json.load(f)
    except (OSError, ValueError) as error:
        check(False, "%s state recorded: %s" % (stage, error))
        return {}
    check("error" not in state, "%s state recorded without error: %s" % (stage, state.get("error")))
    return state


def image(path):
    """The RGB pixels of a PNG as an (n, 3) int array, or None."""
    if not os.path.exists(path):
        return None
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = reader.GetOutput().GetPointData().GetScalars()
    return numpy_support.vtk_to_numpy(pixels)[:, :3].astype(int)


def check_render(stage, array):
    state = load(stage).get("render", {})
    check(state.get("visible") == 1, "%s: the eigenvectors are shown in the render view" % stage)
    check(state.get("association") == "POINTS" and state.get("array") == array,
          "%s: points coloured by %s: %s" % (stage, array, state))
    lo, hi = state.get("lut_range") or (0.0, 0.0)
    data = state.get("data_range") or (1.0, -1.0)
    bound = max(abs(data[0]), abs(data[1]))
    check(hi > 0 and abs(lo + hi) <= 1e-9 * hi, "%s: colour map centred on 0: [%g, %g]" % (stage, lo, hi))
    check(bound > 0 and abs(hi - bound) <= 1e-9 * bound,
          "%s: colour map range is the largest |value| %g" % (stage, bound))
    cool, warm = np.array((0.231, 0.299, 0.754)), np.array((0.706, 0.016, 0.150))
    ends = np.array(state.get("lut_ends") or np.zeros((2, 3)))
    check(np.abs(ends - (cool, warm)).max() < 0.01, "%s: Cool to Warm colour map: ends %s" % (stage, ends.tolist()))

    # The picture: points in warm and cool colours (ParaViewGUIState.py hides the scalar bar and
    # the orientation axes while saving it, so only the points can supply them).
    rgb = image(os.path.join(workdir, stage + "_render.png"))
    check(rgb is not None, "%s: render view screenshot saved" % stage)
    if rgb is None:
        return
    # Colour-mapped pixels are saturated (the background's channels differ by < 30, points lit from
    # behind are dark). A zero-mean eigenvector on a map centred on 0 has both signs on sizeable
    # parts of the surface, so each hue holds well over a fifth of them.
    colours = np.unique(rgb, axis=0)
    mapped = rgb.max(axis=1) - rgb.min(axis=1) > 60
    warm = mapped & (rgb[:, 0] > rgb[:, 2])
    cool = mapped & (rgb[:, 2] > rgb[:, 0])
    print("%s: %d colours, %.2f %% of the pixels colour-mapped: %d warm, %d cool" % (
        stage, len(colours), 100.0 * mapped.mean(), warm.sum(), cool.sum()))
    check(len(colours) > 50 and mapped.mean() > 0.005, "%s: screenshot shows colour-mapped points" % stage)
    check(warm.sum() > 0.2 * mapped.sum(), "%s: warm (positive) points visible" % stage)
    check(cool.sum() > 0.2 * mapped.sum(), "%s: cool (negative) points visible" % stage)
    # No black back side: points lit from behind (their Normals facing away) are darker than 60 in
    # every channel; the sphere impostors are lit from the front everywhere. And the points cover
    # the silhouette instead of leaving 1-pixel dots: 15 % of the picture for the dragon as spheres
    # against 6 % for Surface mode's dots (measured once), so at least 10 %.
    background = np.median(rgb[:600], axis=0)  # the top rows, above the cloud
    foreground = np.abs(rgb - background).max(axis=1) > 25
    dark = foreground & (rgb.max(axis=1) < 60)
    print("%s: %.1f %% foreground, %.2f %% of it dark" % (stage, 100.0 * foreground.mean(),
                                                         100.0 * dark.sum() / max(1, foreground.sum())))
    check(dark.sum() < 0.01 * foreground.sum(), "%s: no black (back-lit) points" % stage)
    check(foreground.mean() > 0.10, "%s: the points cover the cloud's silhouette" % stage)


# ParaView said nothing unexpected. Qt's XDG_RUNTIME_DIR note comes from Xvfb's environment; the
# 3-point cloud gives the filter's error and the pipeline's note that the filter failed.
expected = [r"tangent plane needs at least 4", r"Algorithm vtkLaplaceBeltramiEigenvectors.*returned failure"]
bad = ParaViewMessages.unexpected(log, allowed=[r"^QStandardPaths: XDG_RUNTIME_DIR not set"] + expected)
check(not bad, "ParaView printed no unexpected error or warning: %s" % bad)
check(len(ParaViewMessages.unexpected(log, allowed=expected[1:])) - len(bad) >= 1,
      "the 3-point cloud's error was printed")


def median_spacing(points):
    """Median distance from every point to its nearest other point."""
    cloud = lbo_shapes.to_polydata(points)
    locator = vtkStaticPointLocator()
    locator.SetDataSet(cloud)
    locator.BuildLocator()
    ids = vtkIdList()
    distances = []
    for i in range(len(points)):
        locator.FindClosestNPoints(2, points[i], ids)
        j = ids.GetId(0) if ids.GetId(0) != i else ids.GetId(1)
        distances.append(np.linalg.norm(points[j] - points[i]))
    return float(np.median(distances))


def check_cloud(stage, state, blocks):
    """A cloud shown as lit spheres about two spacings wide, the camera on it."""
    render = state.get("render", {})
    check(render.get("representation") == "Points" and render.get("RenderPointsAsSpheres") == 1,
          "%s: the cloud is drawn as spheres: %s" % (stage, render))
    # The camera was reset to the output: its focal point is the centre of the bounds, and the
    # bounding sphere just fits the view angle (ParaView's ResetCamera), to within 10 %.
    bounds = np.array(state.get("bounds") or [0, 0, 0, 0, 0, 0]).reshape(3, 2)
    centre, radius = bounds.mean(axis=1), 0.5 * np.linalg.norm(bounds[:, 1] - bounds[:, 0])
    focal = np.array(render.get("camera_focal_point") or [np.inf] * 3)
    distance = np.linalg.norm(np.array(render.get("camera_position") or [np.inf] * 3) - focal)
    fit = radius / math.sin(math.radians(0.5 * render.get("camera_view_angle", 30.0)))
    check(np.linalg.norm(focal - centre) < 0.01 * radius, "%s: camera looks at the cloud's centre %s: %s"
          % (stage, centre, focal))
    check(abs(distance / fit - 1) < 0.1, "%s: camera distance %g fits the cloud (%g)" % (stage, distance, fit))
    # Point size: twice the median nearest-neighbour distance in pixels at that distance, in 2-10.
    h = max(median_spacing(points) for points in blocks)  # the widest spacing of the blocks
    height = render.get("ViewSize", [0, 1])[1]
    pixels = h * height / (2 * distance * math.tan(math.radians(0.5 * render.get("camera_view_angle", 30.0))))
    if not math.isfinite(pixels):
        check(False, "%s: camera and view size recorded" % stage)
        return
    expected = min(10, max(2, round(2 * pixels)))
    check(abs(render.get("PointSize", 0) - expected) <= 1, "%s: point size %s px, twice the spacing %g = %g px"
          % (stage, render.get("PointSize"), h, pixels))


applied = load("applied")
check(applied.get("views") == ["RenderView", "XYChartView"],
      "Apply opened a line chart beside the render view: %s" % applied.get("views"))
chart = applied.get("chart", {})
check(chart.get("representation") == "LaplaceBeltramiSpectrumRepresentation", "spectrum representation: %s" % chart)
check(chart.get("UseIndexForXAxis") == 0 and chart.get("XArrayName") == "Index", "X axis is the Index column")
check(chart.get("SeriesVisibility") == ["Eigenvalue", "1", "Index", "0"], "only Eigenvalue is plotted")
rgb = image(os.path.join(workdir, "applied_chart.png"))
check(rgb is not None and len(np.unique(rgb, axis=0)) > 10, "chart screenshot is not blank")
check(chart.get("BottomAxisTitle") == "Index" and chart.get("LeftAxisTitle") == "Eigenvalue",
      "chart axis titles: %s, %s" % (chart.get("BottomAxisTitle"), chart.get("LeftAxisTitle")))
check_cloud("applied", applied, [xyz])
# The panel keeps NumberOfNeighbors at FromInput (-1, outside the slider's 3-1000), and the filter
# used (and recorded) k = 20 on the scan, which records none.
check(applied.get("NumberOfNeighbors") == -1 and applied.get("recorded_neighbors") == [20.0, 20.0],
      "Eigenvectors: NumberOfNeighbors FromInput, k = 20 used: %s, %s"
      % (applied.get("NumberOfNeighbors"), applied.get("recorded_neighbors")))
check_render("applied", "Eigenvector_001")      # the filter's active scalars
check_render("recoloured", "Eigenvector_003")   # chosen in the toolbar

# The Operator: no array selected by default (not the active Eigenvector_003), coloured by the
# mean curvature it computed, on the range of its data.
operator = load("operator")
check((operator.get("SelectInputArray") or ["?"])[-1] == "None",
      "Operator starts with no array: %s" % operator.get("SelectInputArray"))
# Geodesic Distance made in the GUI on the Operator's output (the input is the active source,
# whose active scalars are an eigenvector): its SourceArray starts at None too.
geodesic = load("geodesic")
check((geodesic.get("SourceArray") or ["?"])[-1] == "None",
      "Geodesic Distance starts with no source array: %s" % geodesic.get("SourceArray"))
render = operator.get("render", {})
check(render.get("array") == "MeanCurvature", "Operator output coloured by MeanCurvature: %s" % render.get("array"))
data = render.get("data_range") or [1, -1]
lut = render.get("lut_range") or [0, 0]
robust = render.get("recorded_range") or [0, 0]
# The robust symmetric range the filter records ([-m, m], m the 98th percentile of |H|), no wider
# than the data: a scan's few extreme points do not leave the rest white.
check(data[0] < data[1] and 0 < robust[1] == -robust[0] <= max(abs(data[0]), abs(data[1])) and
      np.allclose(lut, robust, rtol=1e-6, atol=1e-12 * abs(data[1])),
      "MeanCurvature colour map on its recorded range %s (data %s): %s" % (robust, data, lut))

# The multiblock spectrum: one visible Eigenvalue series per block, the Index columns hidden.
multiblock = load("multiblock")
chart = multiblock.get("chart", {})
pairs = dict(zip(chart.get("SeriesVisibility", [])[0::2], chart.get("SeriesVisibility", [])[1::2]))
series = chart.get("series", [])
shown = sorted(name for name in series if pairs.get(name) == "1")
print("multiblock series %s, visible %s" % (series, shown))
check(len(shown) == 2 and all(name.startswith("Eigenvalue (") for name in shown),
      "both blocks' Eigenvalue series plotted: %s" % shown)
check(all(pairs.get(name) == "0" for name in series if name.startswith("Index")), "Index series hidden")
check(set(series) <= set(pairs), "every series has a visibility: %s" % series)
# The dragon is still shown, so the camera stays (as ParaView keeps it for a non-empty view).
check(multiblock.get("render", {}).get("representation") == "Points" and
      multiblock.get("render", {}).get("RenderPointsAsSpheres") == 1, "multiblock clouds drawn as spheres")

# Bad input: the error, an empty output, and no new (empty) chart: the two charts of before.
failed = load("failed")
check(failed.get("points") == 0, "3-point cloud: empty output")
check(failed.get("views", []).count("XYChartView") == 2 and "chart" not in failed,
      "no chart opened for the empty spectrum: %s" % failed.get("views"))
sys.exit(check.report())
