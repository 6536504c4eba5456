"""The real ParaView GUI under Xvfb: opens a generated cloud (File > Open), applies the three
filters from the Filters menu, colours by another eigenvector with the toolbar, and saves
screenshots (events in TestParaViewGUI.xml.in, state recorded by ParaViewGUIState.py). Then checks
what the GUI did: the spectrum in a line chart of Eigenvalue against Index, the points coloured by
an eigenvector on a Cool to Warm map centred on 0, and screenshots that show both signs.

usage: /usr/bin/python3 TestParaViewGUI.py PLUGIN.so WORKDIR [PARAVIEW]
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402

from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
plugin, workdir = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
paraview = sys.argv[3] if len(sys.argv) > 3 else shutil.which("paraview")
check = lbo_shapes.Checks("TestParaViewGUI")
os.makedirs(workdir, exist_ok=True)
for name in os.listdir(workdir):
    os.remove(os.path.join(workdir, name))

# The input: 3000 points of the Eight, twice as dense on its right handle.
cloud = os.path.join(workdir, "eight_cloud.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(cloud)
writer.SetDataModeToBinary()  # this VTK build cannot read back appended-data files
writer.SetInputData(lbo_shapes.to_polydata(lbo_shapes.eight(3000, seed=2)))
check(writer.Write() == 1, "wrote the cloud")

events = os.path.join(workdir, "events.xml")
with open(os.path.join(here, "TestParaViewGUI.xml.in")) as f:
    text = f.read()
for key, value in (("@CLOUD@", cloud), ("@STATE@", os.path.join(here, "ParaViewGUIState.py")), ("@OUTPUT@", workdir)):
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


applied = load("applied")
check(applied.get("views") == ["RenderView", "XYChartView"],
      "Apply opened a line chart beside the render view: %s" % applied.get("views"))
chart = applied.get("chart", {})
check(chart.get("representation") == "LaplaceBeltramiSpectrumRepresentation", "spectrum representation: %s" % chart)
check(chart.get("UseIndexForXAxis") == 0 and chart.get("XArrayName") == "Index", "X axis is the Index column")
check(chart.get("SeriesVisibility") == ["Eigenvalue", "1", "Index", "0"], "only Eigenvalue is plotted")
rgb = image(os.path.join(workdir, "applied_chart.png"))
check(rgb is not None and len(np.unique(rgb, axis=0)) > 10, "chart screenshot is not blank")
check_render("applied", "Eigenvector_001")      # the filter's active scalars
check_render("recoloured", "Eigenvector_003")   # chosen in the toolbar
sys.exit(check.report())
