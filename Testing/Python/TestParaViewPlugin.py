"""pvpython: load the plugin, check the proxies against the C++ classes, and run the three
proxies on a generated sphere.

usage: pvpython TestParaViewPlugin.py PLUGIN.so PROXY.xml WORKDIR [HELPDIR]

HELPDIR: the plugin's generated help pages (build/Plugin/paraview_help): each filter's page must
list every property, the inherited ones too, and no base proxy may have a page.
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402

import numpy as np  # noqa: E402
from paraview import servermanager  # noqa: E402
from paraview.simple import (  # noqa: E402
    CreateView, GetColorTransferFunction, LoadPlugin, OutputPort, Show, XMLPolyDataReader)
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

import laplacebeltrami as lb  # noqa: E402

plugin, xml_path, workdir = sys.argv[1:4]
helpdir = sys.argv[4] if len(sys.argv) > 4 else None
check = lbo_shapes.Checks("TestParaViewPlugin")


LoadPlugin(plugin, remote=False, ns=globals())
for name in ("LaplaceBeltramiNormals", "LaplaceBeltramiAreaElements", "LaplaceBeltramiEigenvectors"):
    check(name in globals(), "paraview.simple offers " + name)

# Every XML property (own or inherited from a base proxy): its default equals the C++ default,
# it is documented, and the C++ setter clamps to the XML range.
root = ET.parse(xml_path).getroot()
# The display proxies live beside it (they derive from ParaView's own, not from the base proxies).
shown = ET.parse(os.path.join(os.path.dirname(xml_path), "LaplaceBeltramiRepresentations.xml")).getroot()
definitions = {(group.get("name"), proxy.get("name")): proxy
               for group in root.iter("ProxyGroup") for proxy in group.iter("SourceProxy")}


def properties(proxy):
    base = proxy.get("base_proxyname")
    inherited = properties(definitions[(proxy.get("base_proxygroup"), base)]) if base else []
    own = [p for p in proxy if p.tag in ("IntVectorProperty", "DoubleVectorProperty")]
    return inherited + own


# Every proxy (filters, their base proxies, the spectrum representation) and every property of each
# is documented.
for group in list(root.iter("ProxyGroup")) + list(shown.iter("ProxyGroup")):
    for proxy in group:
        if proxy.tag.endswith("Proxy"):
            check(proxy.find("Documentation") is not None, "proxy %s documented" % proxy.get("name"))
            for prop in proxy:
                if prop.tag.endswith("Property"):
                    check(prop.find("Documentation") is not None,
                          "%s.%s documented" % (proxy.get("name"), prop.get("name")))

filters = [p for (group, _), p in definitions.items() if group == "filters"]

# Panel sections: where a filter has the heat-kernel settings (those documented "HeatKernel only"),
# they form the group "Heat kernel", shown only while OperatorType is HeatKernel.
flat = ET.parse(os.path.join(helpdir, "..", "LaplaceBeltrami.xml")).getroot() if helpdir else None
for proxy in (flat.iter("SourceProxy") if flat is not None else []):
    kernel = [p.get("name") for p in proxy if p.tag.endswith("Property")
              and (p.findtext("Documentation") or "").startswith("HeatKernel only")]
    if not kernel:
        continue
    groups = {g.get("label"): g for g in proxy.iter("PropertyGroup")}
    group = groups.get("Heat kernel")
    members = [p.get("name") for p in group.iter("Property")] if group is not None else []
    decorator = group.find("Hints/PropertyWidgetDecorator") if group is not None else None
    enum = {e.get("text"): e.get("value") for e in proxy.iter("Entry")}
    check(members == kernel, "%s: group Heat kernel holds %s: %s" % (proxy.get("name"), kernel, members))
    check(decorator is not None and decorator.get("type") == "GenericDecorator"
          and decorator.get("mode") == "visibility" and decorator.get("property") == "OperatorType"
          and decorator.get("value") == enum.get("HeatKernel"),
          "%s: Heat kernel group shown only for OperatorType HeatKernel" % proxy.get("name"))
    check({"Neighbourhood", "Cells", "Operator"} <= set(groups), "%s: panel groups %s" % (proxy.get("name"), list(groups)))

# The help pages (Plugin/FlattenProxies.py expands the base proxies for them): one per filter,
# listing the label of each of its properties, and none for the base proxies.
if helpdir:
    pages = sorted(os.listdir(helpdir))
    check(not [p for p in pages if "base" in p], "no help page of a base proxy: %s" % pages)
    for proxy in filters:
        page = os.path.join(helpdir, "filters.%s.html" % proxy.get("name"))
        text = open(page).read() if os.path.exists(page) else ""
        names = [p.get("name") for p in properties(proxy)]
        missing = [n for n in names if "<th>%s</th>" % n not in text]
        check(text and not missing, "help page of %s lists all %d properties; missing %s"
              % (proxy.get("name"), len(names), missing))
check({p.get("name") for p in filters} >= {"LaplaceBeltrami" + s for s in (
    "Normals", "AreaElements", "Eigenvectors", "Operator", "Reconstruction", "SpectralFilter", "Signatures",
    "GeodesicDistance", "Skeleton")},
    "a proxy for every filter")
for proxy in filters:
    cxx = getattr(lb, proxy.get("class"))()
    label = proxy.get("name")
    check(label == proxy.get("class")[3:], "proxy name of " + proxy.get("class"))
    check(proxy.find("Documentation") is not None, label + " documented")
    for prop in properties(proxy):
        name = prop.get("name")
        check(prop.find("Documentation") is not None, "%s.%s documented" % (label, name))
        defaults = [float(v) for v in prop.get("default_values").split()]
        if len(defaults) > 1:  # a vector (e.g. Normals' Viewpoint): its default, no range
            check(list(getattr(cxx, "Get" + name)()) == defaults, "%s.%s default %s" % (label, name, defaults))
            continue
        default = defaults[0]
        check(getattr(cxx, "Get" + name)() == default, "%s.%s default %g" % (label, name, default))
        domain = prop.find("IntRangeDomain")
        if domain is None:
            domain = prop.find("DoubleRangeDomain")
        kind = int if prop.tag == "IntVectorProperty" else float
        if domain is not None and domain.get("min") is not None:
            low = kind(domain.get("min"))
            # Below the range, but not the FromInput value (-1) a default outside it stands for.
            getattr(cxx, "Set" + name)(low - 1 if low - 1 != default else low - 0.5)
            check(getattr(cxx, "Get" + name)() == low, "%s.%s clamps to min %g" % (label, name, low))
        if domain is not None and domain.get("max") is not None:
            high = kind(domain.get("max"))
            getattr(cxx, "Set" + name)(high + 1)
            check(getattr(cxx, "Get" + name)() == high, "%s.%s clamps to max %g" % (label, name, high))
        enum = prop.find("EnumerationDomain")
        if enum is not None:
            values = sorted(int(e.get("value")) for e in enum.iter("Entry"))
            getattr(cxx, "Set" + name)(values[-1] + 1)
            check(getattr(cxx, "Get" + name)() == values[-1], "%s.%s clamps to its last entry" % (label, name))
            for e in enum.iter("Entry"):
                getattr(cxx, "Set%sTo%s" % (name, e.get("text")))()
                check(getattr(cxx, "Get" + name)() == int(e.get("value")), "%s.Set%sTo%s" % (label, name, e.get("text")))

# The three proxies on a generated sphere, read from a file as a user would.
n = 3000
path = os.path.join(workdir, "sphere_cloud.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(path)
# Inline (binary) data: this build of VTK cannot read back the appended-data files it writes.
writer.SetDataModeToBinary()
writer.SetInputData(lbo_shapes.to_polydata(lbo_shapes.fibonacci_sphere(n), Tag=np.arange(n)))
check(writer.Write() == 1, "wrote the test cloud")

reader = XMLPolyDataReader(FileName=[path])
normals = LaplaceBeltramiNormals(Input=reader)  # noqa: F821
areas = LaplaceBeltramiAreaElements(Input=normals)  # noqa: F821
eigen = LaplaceBeltramiEigenvectors(Input=areas, NumberOfEigenpairs=9)  # noqa: F821
check(eigen.NumberOfNeighbors == -1 and areas.Radius == -1.0, "proxy defaults (FromInput)")
check(eigen.OperatorType == "FromInput" and areas.AreaMethod == "FromInput", "enumeration defaults")
check("Geodesic" in areas.GetProperty("AreaMethod").Available, "the Geodesic area method is offered")
check("Adaptive" in areas.GetProperty("AreaMethod").Available, "the Adaptive area method is offered")
# The stages are named beside ParaView's progress bar (vtkAlgorithm's ProgressText).
texts = set()
eigen.GetClientSideObject().AddObserver(
    "ProgressEvent", lambda caller, event: texts.add((caller.GetProgressText() or "").split(":")[0]))
eigen.UpdatePipeline()
print("progress texts:", texts)
check({"neighbours", "operator", "factorization", "eigensolve (9 pairs)"} <= texts,
      "progress text names the stages: %s" % texts)
normals.GetClientSideObject().AddObserver(
    "ProgressEvent", lambda caller, event: texts.add("Normals " + (caller.GetProgressText() or "")))
normals.NumberOfNeighbors = 21  # run it again
normals.UpdatePipeline()
check({"Normals neighbours", "Normals normals"} <= texts, "the normals filter names its stages: %s" % texts)

out = servermanager.Fetch(eigen)
pd = out.GetPointData()
names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
expected = ["Tag", "Normals", "AreaElement", "BoundaryPoints"] + ["Eigenvector_%03d" % j for j in range(9)]
check(sorted(names) == sorted(expected), "arrays %s" % names)
check(out.GetNumberOfPoints() == n, "points pass through")
area = numpy_support.vtk_to_numpy(pd.GetArray("AreaElement"))
check(abs(area.sum() / (4 * math.pi) - 1) < 0.01, "total area within 1 % of 4 pi")

table = servermanager.Fetch(eigen, idx=1)
check(table.IsA("vtkTable") and table.GetNumberOfRows() == 9, "spectrum table on port 1")
values = numpy_support.vtk_to_numpy(table.GetColumnByName("Eigenvalue"))
index = numpy_support.vtk_to_numpy(table.GetColumnByName("Index"))
check(np.array_equal(index, np.arange(9)), "Index column")
check(np.all(np.diff(values) >= 0), "eigenvalues ascending")
exact = np.array([2.0] * 3 + [6.0] * 5)
check(np.all(np.abs(values[1:] / exact - 1) < 0.05), "l(l+1) within 5 %%: %s" % values)
field = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("Eigenvalues"))
# FromInput on a chain that sets nothing: the project's defaults, recorded for the next filter.
recorded = [out.GetFieldData().GetAbstractArray(name).GetValue(0) for name in ("AreaMethod", "OperatorType")]
check(recorded == ["Adaptive", "FiniteVolume"], "the defaults in use are recorded: %s" % recorded)
check(np.array_equal(field, values), "field data Eigenvalues equals the table")

# Shown as the GUI shows them on Apply: the spectrum in a line chart of Eigenvalue against the
# Index column, and the points coloured by Eigenvector_001 on a Cool to Warm map centred on 0.
chart = Show(OutputPort(eigen, 1), CreateView("XYChartView"))
check(chart.GetXMLName() == "LaplaceBeltramiSpectrumRepresentation", "spectrum representation " + chart.GetXMLName())
check(chart.UseIndexForXAxis == 0 and chart.GetProperty("XArrayName").GetElement(0) == "Index", "X axis is Index")
check(list(chart.SeriesVisibility) == ["Eigenvalue", "1", "Index", "0"], "only Eigenvalue plotted")
display = Show(eigen, CreateView("RenderView"))
check(list(display.ColorArrayName) == ["POINTS", "Eigenvector_001"], "coloured by Eigenvector_001")
# Eigenvector_004 (l = 2, even, so its range is not symmetric on this antipodal cloud), picked as
# the toolbar does: its new colour map is Cool to Warm on [-m, m], m = max |Eigenvector_004|.
display.SetScalarColoring("Eigenvector_004", servermanager.GetAssociationFromString("POINTS"))
points = np.array(GetColorTransferFunction("Eigenvector_004").RGBPoints).reshape(-1, 4)
values = numpy_support.vtk_to_numpy(pd.GetArray("Eigenvector_004"))
bound = np.abs(values).max()
check(abs(values.max() + values.min()) > 1e-3 * bound, "Eigenvector_004 has an asymmetric range")
check(abs(points[0, 0] + bound) <= 1e-9 * bound and abs(points[-1, 0] - bound) <= 1e-9 * bound,
      "colour map range [-m, m], m = max |Eigenvector_004| = %g: %s" % (bound, points[[0, -1], 0]))
check(np.abs(points[[0, -1], 1:] - [[0.231, 0.299, 0.754], [0.706, 0.016, 0.150]]).max() < 0.01, "Cool to Warm")

# The Operator and Reconstruction outputs are coloured by what they computed on Show (not by the
# Eigenvector_001 their input's display uses), on the range of that array.
view = CreateView("RenderView")
Show(eigen, view)
for proxy, array in ((LaplaceBeltramiOperator(Input=eigen), "MeanCurvature"),  # noqa: F821
                     (LaplaceBeltramiReconstruction(Input=eigen, NumberOfBases=9), "ReconstructionError")):  # noqa: F821
    shown = Show(proxy, view)
    check(list(shown.ColorArrayName) == ["POINTS", array], "%s coloured by %s: %s"
          % (proxy.GetXMLName(), array, list(shown.ColorArrayName)))
    data = proxy.PointData[array].GetRange()
    lut = np.array(GetColorTransferFunction(array).RGBPoints).reshape(-1, 4)[[0, -1], 0]
    if array == "MeanCurvature":
        # The robust symmetric range [-m, m] the filter records (m the 98th percentile of |H|),
        # no wider than the data: a few extreme points do not set it.
        fetched = servermanager.Fetch(proxy)
        h = np.abs(numpy_support.vtk_to_numpy(fetched.GetPointData().GetArray("MeanCurvature")))
        area = numpy_support.vtk_to_numpy(fetched.GetPointData().GetArray("AreaElement"))
        m = np.sort(h[area > 0])[int(np.floor(0.98 * (np.count_nonzero(area > 0) - 1)))]
        check(np.allclose(lut, [-m, m], rtol=1e-6) and 0 < m <= max(abs(data[0]), abs(data[1])),
              "MeanCurvature colour map on [-m, m], m = 98th percentile of |H| = %g (data %s): %s" % (m, data, lut))
    else:
        check(np.allclose(lut, data, rtol=1e-6, atol=1e-12), "%s colour map on its range %s: %s" % (array, data, lut))

sys.exit(check.report())
