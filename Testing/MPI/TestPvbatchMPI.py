"""pvbatch under mpiexec: the plugin loaded on every rank, a cloud read on rank 0 (a one-piece
.vtp, as a serial reader gives it), spread by LaplaceBeltramiDistribute and taken through Area
Elements and Eigenvectors. Checks that the cloud is split (its points carry every rank's id in
ParaView's ProcessIdScalars, all points are there), that the area elements equal those of the same pipeline without the
partition (the whole cloud on rank 0: the serial run) to 1e-12 relative, and the eigenvalues to
1e-9 relative: round-off bounds (see TestLaplaceBeltramiMPI.cxx).

Usage: mpiexec -n P pvbatch TestPvbatchMPI.py <plugin.so> <work dir>
"""
import math
import os
import sys

from paraview import servermanager
import paraview.simple as simple
from paraview.simple import LoadPlugin, XMLPolyDataReader
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

plugin, work = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, remote=True, ns=globals())

# The cloud: 2000 Fibonacci points on the unit sphere, written by the script (rank 0).
n = 2000
points = vtkPoints()
points.SetDataTypeToDouble()
golden = math.pi * (3.0 - math.sqrt(5.0))
for i in range(n):
    z = 1.0 - (2.0 * i + 1.0) / n
    r = math.sqrt(1.0 - z * z)
    points.InsertNextPoint(r * math.cos(golden * i), r * math.sin(golden * i), z)
cloud = vtkPolyData()
cloud.SetPoints(points)
os.makedirs(work, exist_ok=True)
path = os.path.join(work, "sphere_cloud.vtp")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(path)
writer.SetInputData(cloud)
writer.Write()

reader = XMLPolyDataReader(FileName=[path])
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()


def pipeline(source):
    areas = LaplaceBeltramiAreaElements(Input=source)  # noqa: F821 (from the plugin)
    eigen = LaplaceBeltramiEigenvectors(Input=source, NumberOfEigenpairs=9)  # noqa: F821
    areas.UpdatePipeline()
    eigen.UpdatePipeline()
    values = servermanager.Fetch(eigen).GetFieldData().GetArray("Eigenvalues")
    # Fetch gathers every rank's points here (pvbatch), with their GlobalPointIds.
    return (areas.GetDataInformation().GetNumberOfPoints(), servermanager.Fetch(areas),
            [values.GetValue(j) for j in range(values.GetNumberOfTuples())] if values else [])


failures = []
serial_total, serial_areas, serial_values = pipeline(reader)
distribute = LaplaceBeltramiDistribute(Input=reader)  # noqa: F821
total, areas0, values = pipeline(distribute)
fetched = areas0.GetNumberOfPoints()
owners = simple.ProcessIdScalars(Input=distribute)
owners.UpdatePipeline()
spread = owners.PointData["ProcessId"].GetRange()
print("ranks %d: %d points, on the ranks %g to %g" % (ranks, total, spread[0], spread[1]))
if total != n or serial_total != n or fetched != n:
    failures.append("points: %d distributed, %d serial, expected %d" % (total, serial_total, n))
if spread != (0.0, ranks - 1.0):
    failures.append("the points are on the ranks %g to %g, not spread over all %d" % (spread[0], spread[1], ranks))
ids = areas0.GetPointData().GetArray("GlobalPointIds")
mine = areas0.GetPointData().GetArray("AreaElement")
reference = serial_areas.GetPointData().GetArray("AreaElement")
if ids is None or mine is None or reference is None:
    failures.append("GlobalPointIds or AreaElement missing")
else:
    scale = max(abs(reference.GetValue(i)) for i in range(n))
    worst = max(abs(mine.GetValue(i) - reference.GetValue(ids.GetValue(i))) for i in range(fetched)) / scale
    print("AreaElement: largest relative difference to serial %.2e" % worst)
    if worst > 1e-12:
        failures.append("AreaElement differs from serial by %.2e" % worst)
if len(values) != 9 or len(serial_values) != 9:
    failures.append("eigenvalues: %d distributed, %d serial" % (len(values), len(serial_values)))
else:
    worst = max(abs(a - b) / max(abs(b), 1e-3 * serial_values[-1]) for a, b in zip(values, serial_values))
    print("eigenvalues %s: largest relative difference to serial %.2e"
          % (" ".join("%.6f" % v for v in values), worst))
    if worst > 1e-9:
        failures.append("eigenvalues differ from serial by %.2e" % worst)
if failures:
    print("FAILED: " + "; ".join(failures))
    sys.exit(1)
print("passed")
