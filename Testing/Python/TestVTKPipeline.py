"""The wrapped classes in a plain VTK Python pipeline (no ParaView server manager)."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402

import laplacebeltrami as lb  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402

check = lbo_shapes.Checks("TestVTKPipeline")


# Every class of the module is exposed by the package.
for name in ("vtkLaplaceBeltramiNormals", "vtkLaplaceBeltramiAreaElements", "vtkLaplaceBeltramiEigenvectors",
             "vtkLaplaceBeltramiOperator", "vtkLaplaceBeltramiReconstruction",
             "vtkLaplaceBeltramiAlgorithm", "vtkLaplaceBeltramiOperatorAlgorithm"):
    check(hasattr(lb, name), "laplacebeltrami exposes " + name)
check("Laplace-Beltrami" in (lb.vtkLaplaceBeltramiEigenvectors.__doc__ or ""), "docstrings come from the headers")

n = 4000
xyz = lbo_shapes.fibonacci_sphere(n)
cloud = lbo_shapes.to_polydata(xyz, Tag=np.arange(n))

normals = lb.vtkLaplaceBeltramiNormals()
normals.SetInputData(cloud)
areas = lb.vtkLaplaceBeltramiAreaElements()
areas.SetInputConnection(normals.GetOutputPort())
eigen = lb.vtkLaplaceBeltramiEigenvectors()
eigen.SetInputConnection(areas.GetOutputPort())
eigen.SetNumberOfEigenpairs(16)
eigen.Update()

out = eigen.GetOutput()
pd = out.GetPointData()
check(out.GetNumberOfPoints() == n, "all points pass through")
check(np.array_equal(numpy_support.vtk_to_numpy(pd.GetArray("Tag")), np.arange(n)), "input arrays pass through")
check(np.allclose(numpy_support.vtk_to_numpy(out.GetPoints().GetData()), xyz, rtol=0, atol=0), "points unchanged")

area = numpy_support.vtk_to_numpy(pd.GetArray("AreaElement"))
# Core.AreaElements.UnitSphereTotalArea derives the 1 % bound.
check(abs(area.sum() / (4 * math.pi) - 1) < 0.01, "total area %.6f within 1 %% of 4 pi" % area.sum())

# The Geodesic placement from Python: on a sphere the chord falls short of the geodesic by a third
# of what the projections do, so its total area is closer to 4 pi than AVD's
# (Core.Cells.GeodesicSphereArea).
geodesic = lb.vtkLaplaceBeltramiAreaElements()
geodesic.SetAreaMethodToGeodesic()
geodesic.SetInputConnection(normals.GetOutputPort())
geodesic.Update()
check(geodesic.GetAreaMethod() == 3 and geodesic.GetAreaMethodAsString() == "Geodesic", "Geodesic area method")
garea = numpy_support.vtk_to_numpy(geodesic.GetOutput().GetPointData().GetArray("AreaElement"))
check(abs(garea.sum() / (4 * math.pi) - 1) < abs(area.sum() / (4 * math.pi) - 1) + 1e-4,
      "Geodesic total area %.6f at least as close to 4 pi as AVD's" % garea.sum())

values = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("Eigenvalues"))
check(len(values) == 16 and np.all(np.diff(values) >= 0), "16 eigenvalues, ascending")
exact = np.array([0.0] + [2.0] * 3 + [6.0] * 5 + [12.0] * 7)
check(abs(values[0]) < 1e-6 * values[1], "constant mode has eigenvalue 0")
check(np.all(np.abs(values[1:] / exact[1:] - 1) < 0.05), "l(l+1) within 5 %%: %s" % values)

# Stack the eigenvectors into one matrix and check A-orthonormality.
h = np.column_stack([numpy_support.vtk_to_numpy(pd.GetArray("Eigenvector_%03d" % j)) for j in range(16)])
gram = h.T @ (area[:, None] * h)
check(np.abs(gram - np.eye(16)).max() < 1e-8, "eigenvectors are A-orthonormal")

table = eigen.GetOutputDataObject(1)
check(table.GetNumberOfRows() == 16 and table.GetColumnByName("Eigenvalue") is not None, "spectrum table")

sys.exit(check.report())
