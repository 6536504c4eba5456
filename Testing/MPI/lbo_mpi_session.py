"""The MPI session checks shared by TestPvbatchMPI.py (mpiexec pvbatch) and TestPvserverMPI.py
(mpiexec pvserver with a pvpython client): the plugin loaded on every rank, a cloud read on rank 0
(a one-piece .vtp, as a serial reader gives it), spread by LaplaceBeltramiDistribute and taken
through Normals, Area Elements, Eigenvectors, Reconstruction, Spectral Filter and Signatures,
and the same pipeline without the partition (the whole cloud on rank 0: the serial run).

Checked: the cloud is split (its points carry every rank's id in ParaView's ProcessIdScalars,
all points are there); the area elements equal serial to 1e-12 relative and the eigenvalues to
1e-9 relative (round-off bounds, see TestLaplaceBeltramiMPI.cxx); the eigenvalues are complete
clusters l = 0, 1, 2 of the unit sphere, each within 5 % of l (l + 1) (the sphere bound of
TestParaViewPlugin.py and Core.Eigensolver: the finite-volume error at these sizes is far below,
and the windows of consecutive l are (l + 2) / l >= 2 apart, so they cannot swap clusters); the
reconstruction, the filtered cloud and the signatures are back on every point (their values
against serial, with derived bounds, are TestLaplaceBeltramiMPI's; the largest differences are
printed here).
"""
import math
import os

from paraview import servermanager
import paraview.simple as simple
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

POINTS = 2000
PAIRS = 9  # l = 0, 1, 2: 1 + 3 + 5, a cluster edge


def load(plugin):
    """Loads the plugin on the server (every rank) and its proxies into this module."""
    simple.LoadPlugin(plugin, remote=True, ns=globals())


def write_sphere(work, n=POINTS):
    """Writes n Fibonacci points on the unit sphere as a one-piece .vtp; returns its path."""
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
    writer.SetDataModeToBinary()
    writer.SetInputData(cloud)
    writer.Write()
    return path


def pipeline(source):
    """Normals -> Area Elements -> Eigenvectors -> Reconstruction, Spectral Filter and
    Signatures on `source`: the number of points, the fetched areas, reconstruction, filtered
    cloud and signatures (every rank's points, with GlobalPointIds when distributed), and the
    eigenvalues."""
    normals = LaplaceBeltramiNormals(Input=source)  # noqa: F821 (from the plugin)
    areas = LaplaceBeltramiAreaElements(Input=normals)  # noqa: F821
    eigen = LaplaceBeltramiEigenvectors(Input=areas, NumberOfEigenpairs=PAIRS)  # noqa: F821
    rebuilt = LaplaceBeltramiReconstruction(Input=eigen, NumberOfBases=PAIRS)  # noqa: F821
    rebuilt.UpdatePipeline()
    filtered = LaplaceBeltramiSpectralFilter(Input=eigen, NumberOfBases=PAIRS)  # noqa: F821
    filtered.UpdatePipeline()
    signatures = LaplaceBeltramiSignatures(Input=eigen, NumberOfEigenpairs=PAIRS)  # noqa: F821
    signatures.UpdatePipeline()
    values = servermanager.Fetch(eigen).GetFieldData().GetArray("Eigenvalues")
    return (areas.GetDataInformation().GetNumberOfPoints(), servermanager.Fetch(areas),
            servermanager.Fetch(rebuilt),
            [values.GetValue(j) for j in range(values.GetNumberOfTuples())] if values else [],
            servermanager.Fetch(filtered), servermanager.Fetch(signatures))


def largest_difference(serial, distributed, name, ids):
    """max over the fetched points of |distributed - serial| of the array `name` (the points
    when None), matched by global id, over the serial array's largest magnitude."""
    if name is None:
        s, d = serial.GetPoints().GetData(), distributed.GetPoints().GetData()
    else:
        s, d = serial.GetPointData().GetArray(name), distributed.GetPointData().GetArray(name)
    components = s.GetNumberOfComponents()
    scale = max(abs(s.GetComponent(i, c)) for i in range(s.GetNumberOfTuples()) for c in range(components))
    worst = max(abs(d.GetComponent(i, c) - s.GetComponent(ids.GetValue(i), c))
                for i in range(d.GetNumberOfTuples()) for c in range(components))
    return worst / scale


def check(ranks, path):
    """Runs both pipelines on the sphere file `path`; returns the failures."""
    failures = []
    reader = simple.XMLPolyDataReader(FileName=[path])
    serial_total, serial_areas, serial_rebuilt, serial_values, serial_filtered, serial_signatures = \
        pipeline(reader)
    distribute = LaplaceBeltramiDistribute(Input=reader)  # noqa: F821
    total, areas, rebuilt, values, filtered, signatures = pipeline(distribute)
    owners = simple.ProcessIdScalars(Input=distribute)
    owners.UpdatePipeline()
    spread = owners.PointData["ProcessId"].GetRange()
    print("ranks %d: %d points, on the ranks %g to %g" % (ranks, total, spread[0], spread[1]))
    n = POINTS
    if total != n or serial_total != n or areas.GetNumberOfPoints() != n:
        failures.append("points: %d distributed (%d fetched), %d serial, expected %d"
                        % (total, areas.GetNumberOfPoints(), serial_total, n))
    if spread != (0.0, ranks - 1.0):
        failures.append("the points are on the ranks %g to %g, not spread over all %d" % (spread[0], spread[1], ranks))
    ids = areas.GetPointData().GetArray("GlobalPointIds")
    if ids is None or areas.GetPointData().GetArray("AreaElement") is None:
        failures.append("GlobalPointIds or AreaElement missing")
    else:
        worst = largest_difference(serial_areas, areas, "AreaElement", ids)
        print("AreaElement: largest relative difference to serial %.2e" % worst)
        if worst > 1e-12:
            failures.append("AreaElement differs from serial by %.2e" % worst)
    if len(values) != PAIRS or len(serial_values) != PAIRS:
        failures.append("eigenvalues: %d distributed, %d serial" % (len(values), len(serial_values)))
    else:
        worst = max(abs(a - b) / max(abs(b), 1e-3 * serial_values[-1]) for a, b in zip(values, serial_values))
        exact = [l * (l + 1) for l in range(3) for _ in range(2 * l + 1)]
        sphere = max(abs(a / b - 1.0) for a, b in zip(values[1:], exact[1:]))
        print("eigenvalues %s: largest relative difference to serial %.2e, to l(l+1) %.2e"
              % (" ".join("%.6f" % v for v in values), worst, sphere))
        if worst > 1e-9:
            failures.append("eigenvalues differ from serial by %.2e" % worst)
        if sphere > 0.05:
            failures.append("eigenvalues are not the sphere's l(l+1) within 5 %%: %s" % values)
    rebuilt_ids = rebuilt.GetPointData().GetArray("GlobalPointIds")
    if rebuilt.GetNumberOfPoints() != n or rebuilt_ids is None or \
            rebuilt.GetPointData().GetArray("ReconstructionError") is None:
        failures.append("reconstruction: %d points, GlobalPointIds %s"
                        % (rebuilt.GetNumberOfPoints(), "passed" if rebuilt_ids else "missing"))
    else:
        print("Reconstruction (%d bases): largest difference of the points to serial %.2e of the radius"
              % (PAIRS, largest_difference(serial_rebuilt, rebuilt, None, rebuilt_ids)))
    # The filtered cloud and the signatures are back on every point (their values against
    # serial, with derived bounds, are TestLaplaceBeltramiMPI's; the largest differences of the
    # arrays that do not depend on the eigensolver's basis within a cluster are printed here).
    for name, serial_out, out, array, compared in (
            ("Spectral Filter", serial_filtered, filtered, "Displacement", None),
            ("Signatures", serial_signatures, signatures, "HeatKernelSignature", "HeatKernelSignature")):
        out_ids = out.GetPointData().GetArray("GlobalPointIds")
        if out.GetNumberOfPoints() != n or out_ids is None or out.GetPointData().GetArray(array) is None:
            failures.append("%s: %d points, GlobalPointIds %s, %s %s"
                            % (name, out.GetNumberOfPoints(), "passed" if out_ids else "missing", array,
                               "present" if out.GetPointData().GetArray(array) else "missing"))
        else:
            print("%s (%d pairs): largest relative difference of the %s to serial %.2e"
                  % (name, PAIRS, compared or "points", largest_difference(serial_out, out, compared, out_ids)))
    return failures


def run(ranks, work):
    """Writes the sphere into `work` and runs check(); prints the outcome, returns the exit
    status."""
    failures = check(ranks, write_sphere(work))
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    print("passed")
    return 0
