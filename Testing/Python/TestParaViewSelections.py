"""pvpython: every array selection of the plugin's proxies starts at None (issue 29), whatever
filters exist, whichever source is active and whatever arrays the input has; a selection the user
makes is kept, through an update, a saved state and a Python trace.

The proxies are made in the issue's order: a Sphere, Eigenvectors on it (updated, so its output
has Eigenvector_... arrays and an active scalar array), then each filter on the Sphere while the
Eigenvectors are the active source (paraview.simple first connects the active source, then the
given Input), on the Eigenvectors' output, on the active source alone (as the GUI does), before
any other filter exists, and on a cloud whose active scalars are a user's array.

usage: pvpython TestParaViewSelections.py PLUGIN.so PROXY.xml WORKDIR
"""
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402

import numpy as np  # noqa: E402
from paraview import servermanager, smtrace  # noqa: E402
from paraview.simple import (  # noqa: E402
    Delete, FindSource, GetActiveSource, LoadPlugin, LoadState, ResetSession, SaveState,
    SetActiveSource, Sphere, XMLPolyDataReader)
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

plugin, xml_path, workdir = sys.argv[1:4]
check = lbo_shapes.Checks("TestParaViewSelections")
os.makedirs(workdir, exist_ok=True)
LoadPlugin(plugin, remote=False, ns=globals())

# Every array selection of every filter proxy, read from the XML so that a new one is covered:
# single selections (SetInputArrayToProcess, 5 elements) and lists (repeatable, e.g. the
# Correspondence's TransferArrays).
root = ET.parse(xml_path).getroot()
definitions = {(group.get("name"), proxy.get("name")): proxy
               for group in root.iter("ProxyGroup") for proxy in group.iter("SourceProxy")}


def selections(proxy):
    base = proxy.get("base_proxyname")
    inherited = selections(definitions[(proxy.get("base_proxygroup"), base)]) if base else []
    return inherited + [p.get("name") for p in proxy
                        if p.tag == "StringVectorProperty" and p.find("ArrayListDomain") is not None]


filters = {name: selections(proxy) for (group, name), proxy in definitions.items() if group == "filters"}
filters = {name: props for name, props in filters.items() if props}
check(len(filters) >= 6, "array selections found in the XML: %s" % filters)


def selected(proxy, name):
    """The association and array name of a single selection, or the list of a repeatable one."""
    prop = proxy.GetProperty(name).SMProperty
    if prop.GetRepeatCommand():
        return [prop.GetElement(i) for i in range(prop.GetNumberOfElements())]
    return [prop.GetElement(3), prop.GetElement(4)] if prop.GetNumberOfElements() == 5 else None


def starts_at_none(proxy, name, case):
    for prop in filters[name]:
        value = selected(proxy, prop)
        repeat = proxy.GetProperty(prop).SMProperty.GetRepeatCommand()
        check(value == ([] if repeat else ["0", "None"]),
              "%s.%s starts at None %s: %s" % (name, prop, case, value))


def make(name, **inputs):
    """The proxy `name` on the given inputs (the Correspondence's Target too, on the same input)."""
    if "Target" in [p.get("name") for p in definitions[("filters", name)].iter("InputProperty")]:
        inputs.setdefault("Target", inputs.get("Input", GetActiveSource()))
    return globals()[name](**inputs)


# Before any other filter exists: on a bare Sphere (its Normals are its only array).
sphere = Sphere()
for name in filters:
    SetActiveSource(sphere)
    proxy = make(name, Input=sphere)
    starts_at_none(proxy, name, "on a Sphere, before any other filter")
    Delete(proxy)

# The order: Eigenvectors on the Sphere, updated, then each filter.
SetActiveSource(sphere)
eigen = LaplaceBeltramiEigenvectors(Input=sphere, NumberOfEigenpairs=6)  # noqa: F821
eigen.UpdatePipeline()
info = eigen.GetDataInformation().DataInformation.GetPointDataInformation()
check(info.GetArrayInformation("Eigenvector_001") is not None, "the Eigenvectors' output has Eigenvector_001")
for name in filters:
    for case, inputs in (("on the Sphere while the Eigenvectors are active", {"Input": sphere}),
                         ("on the Eigenvectors' output", {"Input": eigen}),
                         ("on the active source (the GUI's way)", {})):
        SetActiveSource(eigen)
        proxy = make(name, **inputs)
        starts_at_none(proxy, name, case)
        proxy.UpdatePipelineInformation()  # the domains see the input's arrays
        starts_at_none(proxy, name, case + ", after its information is updated")
        Delete(proxy)

# A cloud with a user's arrays, its active scalars one of them: nothing is picked either.
n = 1200
xyz = lbo_shapes.fibonacci_sphere(n)
cloud = lbo_shapes.to_polydata(xyz, Height=xyz[:, 2], Source=(np.arange(n) == 0).astype(float),
                               Sensor=2.0 * xyz)
cloud.GetPointData().SetActiveScalars("Height")
path = os.path.join(workdir, "selection_cloud.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(path)
writer.SetDataModeToBinary()  # this VTK build cannot read back the appended-data files it writes
writer.SetInputData(cloud)
check(writer.Write() == 1, "wrote the test cloud")
reader = XMLPolyDataReader(FileName=[path])
reader.UpdatePipeline()
for name in filters:
    SetActiveSource(reader)
    proxy = make(name)
    starts_at_none(proxy, name, "on a cloud whose active scalars are Height")
    Delete(proxy)

# A user's selection is kept and used: given at creation, or set later.
SetActiveSource(eigen)
operator = LaplaceBeltramiOperator(registrationName="Chosen", Input=eigen,  # noqa: F821
                                   SelectInputArray=["POINTS", "Eigenvector_002"])
operator.UpdatePipeline()
check(selected(operator, "SelectInputArray") == ["0", "Eigenvector_002"],
      "the Operator keeps the selection given at creation: %s" % selected(operator, "SelectInputArray"))
arrays = operator.GetDataInformation().DataInformation.GetPointDataInformation()
check(arrays.GetArrayInformation("Eigenvector_002_Laplacian") is not None,
      "the Operator applied itself to the selected Eigenvector_002")
geodesic = LaplaceBeltramiGeodesicDistance(registrationName="Distance", Input=reader)  # noqa: F821
geodesic.SourceArray = ["POINTS", "Source"]
geodesic.UpdatePipeline()
check(selected(geodesic, "SourceArray") == ["0", "Source"], "the Geodesic Distance keeps the Source selected later")
distance = geodesic.GetDataInformation().DataInformation.GetPointDataInformation()
check(distance.GetArrayInformation("GeodesicDistance") is not None, "the Geodesic Distance ran from the selected sources")
untouched = LaplaceBeltramiReconstruction(registrationName="Untouched", Input=eigen, NumberOfBases=6)  # noqa: F821

# A saved state keeps the selections: the chosen ones and the None.
state = os.path.join(workdir, "selections.pvsm")
SaveState(state)
ResetSession()
LoadPlugin(plugin, remote=False, ns=globals())
LoadState(state)
for name, prop, expected in (("Chosen", "SelectInputArray", ["0", "Eigenvector_002"]),
                             ("Distance", "SourceArray", ["0", "Source"]),
                             ("Untouched", "SelectInputArray", ["0", "None"])):
    proxy = FindSource(name)
    check(proxy is not None and selected(proxy, prop) == expected,
          "the loaded state keeps %s.%s = %s: %s" % (name, prop, expected[1],
                                                   selected(proxy, prop) if proxy else "no proxy"))
loaded = FindSource("Chosen")
if loaded is not None:
    loaded.UpdatePipeline()
    arrays = loaded.GetDataInformation().DataInformation.GetPointDataInformation()
    check(arrays.GetArrayInformation("Eigenvector_002_Laplacian") is not None,
          "the loaded Operator runs on its saved selection")

# A Python trace records a chosen selection and none for a selection left at None, and replaying
# it makes the same selections.
source = FindSource("Untouched")
SetActiveSource(source)
smtrace.start_trace()
LaplaceBeltramiOperator(registrationName="TracedChosen", Input=source,  # noqa: F821
                        SelectInputArray=["POINTS", "Eigenvector_003"])
LaplaceBeltramiSpectralFilter(registrationName="TracedNone", Input=source)  # noqa: F821
trace = smtrace.stop_trace()
print(trace)
check("Eigenvector_003" in trace, "the trace records the chosen selection")
check(trace.count("SelectInputArray") == 1, "the trace records no selection for the one left at None")
for name in ("TracedChosen", "TracedNone"):
    Delete(FindSource(name))
SetActiveSource(source)
exec(trace, dict(globals()))  # the plugin's functions, as where a trace is replayed after LoadPlugin
replayed = {name: FindSource(name) for name in ("TracedChosen", "TracedNone")}
check(replayed["TracedChosen"] is not None
      and selected(replayed["TracedChosen"], "SelectInputArray") == ["0", "Eigenvector_003"],
      "the replayed trace selects Eigenvector_003")
check(replayed["TracedNone"] is not None
      and selected(replayed["TracedNone"], "SelectInputArray") == ["0", "None"],
      "the replayed trace leaves the other selection at None")
sys.exit(check.report())
