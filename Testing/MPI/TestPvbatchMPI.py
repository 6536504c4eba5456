"""pvbatch under mpiexec: the plugin loaded on every rank, its filters on the parallel back-end,
and the session checks of
lbo_mpi_session.py (a sphere cloud spread by LaplaceBeltramiDistribute, Normals, Area Elements,
Eigenvectors, Reconstruction, Spectral Filter and Signatures against the serial run and the
sphere's spectrum).

Usage: mpiexec -n P pvbatch TestPvbatchMPI.py <plugin.so> <work dir>
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from paraview import servermanager  # noqa: E402

import lbo_mpi_session  # noqa: E402

plugin, work = sys.argv[1], sys.argv[2]
lbo_mpi_session.load(plugin)
# The plugin loads the parallel module, whose back-end replaces the serial one through VTK's
# object factory: a filter made now runs distributed clouds with it.
import laplacebeltrami  # noqa: E402,F401 (the wrapped classes, for the filter's own methods)
probe = lbo_mpi_session.LaplaceBeltramiNormals(Input=lbo_mpi_session.simple.Sphere())
backend = probe.GetClientSideObject().GetDistributionClassName()
print("back-end of a filter made under mpiexec pvbatch: %s" % backend)
if backend != "vtkLaplaceBeltramiMPIDistribution":
    print("FAILED: the filters use %s, not the parallel back-end" % backend)
    sys.exit(1)
# Only a failure exits early: pvbatch's ranks end together when the script returns.
if lbo_mpi_session.run(servermanager.ActiveConnection.GetNumberOfDataPartitions(), work):
    sys.exit(1)
