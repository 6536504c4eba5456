"""Run inside the ParaView GUI (its Python shell) by TestParaViewGUI.xml: records what the GUI
made of one filter's output as JSON and saves screenshots of its views, for TestParaViewGUI.py to
check.

Expects the globals SOURCE (the pipeline name, e.g. LaplaceBeltramiEigenvectors1) and OUTPUT, a
path prefix: writes OUTPUT.json, OUTPUT_render.png, OUTPUT_chart.png, OUTPUT_layout.png.
"""
import json
import traceback

from paraview.simple import FindSource, GetActiveView, GetLayout, GetViews, SaveScreenshot, SetActiveView


def port_of(representation):
    return representation.GetProperty("Input").GetOutputPortForConnection(0)


def element(proxy, name, index=0):
    prop = proxy.GetProperty(name)
    return prop.GetElement(index) if prop is not None else None


state = {}
try:
    source = FindSource(SOURCE)  # noqa: F821
    state["source"] = SOURCE  # noqa: F821
    state["views"] = sorted(view.GetXMLName() for view in GetViews())
    for name in ("SelectInputArray", "SourceArray", "SensorArray"):  # the array selections
        if source.GetProperty(name) is not None:
            state[name] = list(source.GetProperty(name))
    info = source.GetDataInformation()
    if source.GetProperty("NumberOfNeighbors") is not None:  # the setting, and the k recorded
        state["NumberOfNeighbors"] = source.NumberOfNeighbors
        # From the data information, which (unlike source.FieldData) does not run the filter.
        recorded = info.DataInformation.GetFieldDataInformation().GetArrayInformation("NumberOfNeighbors")
        if recorded is not None:
            state["recorded_neighbors"] = list(recorded.GetComponentRange(0))
    state["bounds"] = list(info.GetBounds())
    state["points"] = info.GetNumberOfPoints()
    for view in GetViews():
        for rep in view.Representations:
            if rep.GetProperty("Input") is None or rep.Input is None or rep.Input.SMProxy is not source.SMProxy:
                continue
            if view.GetXMLName() == "XYChartView" and port_of(rep) == 1:
                state["chart"] = {"representation": rep.GetXMLName(), "UseIndexForXAxis": rep.UseIndexForXAxis,
                                  "XArrayName": rep.GetProperty("XArrayName").GetElement(0),
                                  "SeriesVisibility": list(rep.SeriesVisibility),
                                  "series": list(rep.GetProperty("SeriesMarkerStyle").GetAvailable()),
                                  "LeftAxisTitle": view.LeftAxisTitle, "BottomAxisTitle": view.BottomAxisTitle,
                                  "rows": source.GetDataInformation(1).GetNumberOfRows()}
                SaveScreenshot(OUTPUT + "_chart.png", view, ImageResolution=[600, 400])  # noqa: F821
            if view.GetXMLName() == "RenderView" and port_of(rep) == 0:
                association, name = rep.ColorArrayName
                points = list(rep.LookupTable.RGBPoints) if rep.LookupTable else []
                camera = view.GetActiveCamera()
                state["render"] = {"visible": rep.Visibility, "association": association, "array": name,
                                   "representation": rep.GetProperty("Representation").GetElement(0),
                                   "PointSize": element(rep, "PointSize"),
                                   "RenderPointsAsSpheres": element(rep, "RenderPointsAsSpheres"),
                                   "ViewSize": list(view.ViewSize),
                                   "camera_focal_point": list(camera.GetFocalPoint()),
                                   "camera_position": list(camera.GetPosition()),
                                   "camera_view_angle": camera.GetViewAngle(),
                                   "lut_range": [points[0], points[-4]] if points else None,
                                   "lut_ends": [points[1:4], points[-3:]] if points else None,
                                   "data_range": list(source.PointData[name].GetRange()) if name else None,
                                   "recorded_range": list(source.FieldData["MeanCurvatureColorRange"].GetRange())
                                   if "MeanCurvatureColorRange" in source.FieldData.keys() else None}
                state["render"]["scalar_bar"] = rep.IsScalarBarVisible(view) if name else False
                # The points alone: no scalar bar or orientation axes, whose colours would count too.
                SetActiveView(view)
                if name:
                    rep.SetScalarBarVisibility(view, False)
                axes, view.OrientationAxesVisibility = view.OrientationAxesVisibility, 0
                SaveScreenshot(OUTPUT + "_render.png", view, ImageResolution=[600, 400])  # noqa: F821
                if name:
                    rep.SetScalarBarVisibility(view, state["render"]["scalar_bar"])
                view.OrientationAxesVisibility = axes
    SaveScreenshot(OUTPUT + "_layout.png", GetLayout(), ImageResolution=[1200, 500])  # noqa: F821
    state["active_view"] = GetActiveView().GetXMLName()
except Exception:
    state["error"] = traceback.format_exc()
with open(OUTPUT + ".json", "w") as f:  # noqa: F821
    json.dump(state, f, indent=1)
