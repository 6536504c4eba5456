"""Run inside the ParaView GUI (its Python shell) by TestParaViewGUI.xml: records what the GUI
made of the pipeline as JSON and saves screenshots of its views, for TestParaViewGUI.py to check.

Expects the global OUTPUT, a path prefix: writes OUTPUT.json, OUTPUT_render.png, OUTPUT_chart.png.
"""
import json
import traceback

from paraview.simple import FindSource, GetActiveView, GetLayout, GetViews, SaveScreenshot, SetActiveView


def port_of(representation):
    return representation.GetProperty("Input").GetOutputPortForConnection(0)


state = {}
try:
    eigen = FindSource("LaplaceBeltramiEigenvectors1")
    state["active_view"] = GetActiveView().GetXMLName()
    state["views"] = sorted(view.GetXMLName() for view in GetViews())
    for view in GetViews():
        for rep in view.Representations:
            if rep.GetProperty("Input") is None or rep.Input is None or rep.Input.SMProxy is not eigen.SMProxy:
                continue
            if view.GetXMLName() == "XYChartView" and port_of(rep) == 1:
                state["chart"] = {"representation": rep.GetXMLName(), "UseIndexForXAxis": rep.UseIndexForXAxis,
                                  "XArrayName": rep.GetProperty("XArrayName").GetElement(0),
                                  "SeriesVisibility": list(rep.SeriesVisibility)}
                SaveScreenshot(OUTPUT + "_chart.png", view, ImageResolution=[600, 400])  # noqa: F821
            if view.GetXMLName() == "RenderView" and port_of(rep) == 0:
                association, name = rep.ColorArrayName
                points = list(rep.LookupTable.RGBPoints) if rep.LookupTable else []
                state["render"] = {"visible": rep.Visibility, "association": association, "array": name,
                                   "lut_range": [points[0], points[-4]] if points else None,
                                   "lut_ends": [points[1:4], points[-3:]] if points else None,
                                   "data_range": list(eigen.PointData[name].GetRange()) if name else None}
                state["render"]["scalar_bar"] = rep.IsScalarBarVisible(view) if name else False
                # The points alone: no scalar bar or orientation axes, whose colours would count too.
                SetActiveView(view)
                rep.SetScalarBarVisibility(view, False)
                axes, view.OrientationAxesVisibility = view.OrientationAxesVisibility, 0
                SaveScreenshot(OUTPUT + "_render.png", view, ImageResolution=[600, 400])  # noqa: F821
                rep.SetScalarBarVisibility(view, state["render"]["scalar_bar"])
                view.OrientationAxesVisibility = axes
    SaveScreenshot(OUTPUT + "_layout.png", GetLayout(), ImageResolution=[1200, 500])  # noqa: F821
except Exception:
    state["error"] = traceback.format_exc()
with open(OUTPUT + ".json", "w") as f:  # noqa: F821
    json.dump(state, f, indent=1)
