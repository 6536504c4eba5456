"""Spectral geometry of a point cloud with the LaplaceBeltrami filters in plain VTK Python (no
ParaView): eigenvectors to numpy, projection of the coordinates on the first k eigenvectors
(spectral smoothing) and the heat kernel signature, written back as point arrays.

usage: PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 Examples/spectral_vtk.py
           [--points N] [--eigenpairs K] [--output FILE.vtp]
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing", "Python"))
import lbo_shapes  # noqa: E402

import laplacebeltrami as lb  # noqa: E402
from vtkmodules.numpy_interface import dataset_adapter as dsa  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--points", type=int, default=6000)
parser.add_argument("--eigenpairs", type=int, default=60)
parser.add_argument("--output", default="eight_spectral.vtp")
args = parser.parse_args()

# The pipeline: a raw cloud (the two-hole torus 'Eight', twice as dense on its right handle) ->
# normals -> area elements -> the smallest eigenpairs of the Laplace-Beltrami operator.
cloud = lbo_shapes.to_polydata(lbo_shapes.eight(args.points))
normals = lb.vtkLaplaceBeltramiNormals()
normals.SetInputData(cloud)
areas = lb.vtkLaplaceBeltramiAreaElements()
areas.SetInputConnection(normals.GetOutputPort())
eigen = lb.vtkLaplaceBeltramiEigenvectors()
eigen.SetInputConnection(areas.GetOutputPort())
eigen.SetNumberOfEigenpairs(args.eigenpairs)
eigen.Update()

# To numpy: dataset_adapter wraps the output; its arrays are numpy arrays sharing VTK's memory.
out = dsa.WrapDataObject(eigen.GetOutput())
xyz = out.Points
area = out.PointData["AreaElement"]                       # A, the mass: sum = surface area
values = numpy_support.vtk_to_numpy(out.GetFieldData().GetArray("Eigenvalues"))
H = np.column_stack([out.PointData["Eigenvector_%03d" % j] for j in range(len(values))])  # N x K

# The eigenvectors are A-orthonormal: H^T A H = I. So the coefficients of a function f in this basis
# are the A-weighted inner products c = H^T A f, and H c is its projection on the first K modes.
gram = H.T @ (area[:, None] * H)
print("surface area %.4f, |H^T A H - I| = %.1e" % (area.sum(), np.abs(gram - np.eye(len(values))).max()))
coefficients = H.T @ (area[:, None] * xyz)                # K x 3, the spectrum of the coordinates
errors = []
for k in (5, 15, len(values)):
    smooth = H[:, :k] @ coefficients[:k]                  # the shape from its k lowest frequencies
    errors.append(np.sqrt(np.sum(area * np.sum((smooth - xyz) ** 2, axis=1)) / area.sum()))
    print("projection on %3d eigenvectors: RMS distance to the cloud %.4f" % (k, errors[-1]))

# Heat kernel signature (Sun, Ovsjanikov, Guibas 2009): HKS(x, t) = sum_j exp(-lambda_j t) h_j(x)^2,
# how much heat stays at x after time t. t = 4 ln 10 / lambda_max, their smallest time: there the
# last mode has decayed to 1e-4; it is larger on the outer rims (positive curvature) than inside
# the holes (negative curvature).
t = 4.0 * np.log(10.0) / values[-1]
hks = (np.exp(-values * t) * H ** 2).sum(axis=1)
print("heat kernel signature at t = %.3f: %.4f to %.4f" % (t, hks.min(), hks.max()))

# The operator itself as a sparse matrix: vtkLaplaceBeltramiOperator with ExportOperator on puts the
# symmetric stiffness S in compressed-row form into field data; -Delta = A^-1 S.
operator = lb.vtkLaplaceBeltramiOperator()
operator.SetInputConnection(areas.GetOutputPort())
operator.ExportOperatorOn()
operator.Update()
fd = operator.GetOutput().GetFieldData()
csr = [numpy_support.vtk_to_numpy(fd.GetArray(name)) for name in
       ("StiffnessValues", "StiffnessColumns", "StiffnessRowOffsets")]
# Its rows are the distinct points (coincident points share one): their point ids and masses.
rows = numpy_support.vtk_to_numpy(fd.GetArray("StiffnessPointIds"))
mass = numpy_support.vtk_to_numpy(fd.GetArray("StiffnessMass"))
try:
    from scipy.sparse import csr_matrix
    S = csr_matrix(tuple(csr), shape=(len(rows), len(rows)))
    residual = np.abs(S @ H[rows] - (mass[:, None] * H[rows]) * values).max()  # S h = lambda A h
    print("S from field data: %d nonzeros, max |S h - lambda A h| = %.1e" % (S.nnz, residual))
except ImportError:
    print("S from field data: %d nonzeros (install python3-scipy to use it as a matrix)" % len(csr[0]))

out.PointData.append(hks, "HeatKernelSignature")
out.PointData.append(H[:, :15] @ coefficients[:15], "Projection15")
writer = vtkXMLPolyDataWriter()
writer.SetFileName(args.output)
writer.SetDataModeToBinary()  # this VTK build cannot read back appended-data files
writer.SetInputData(out.VTKObject)
writer.Write()
print("wrote", args.output)

# More modes must approximate the cloud better; anything else means a broken pipeline.
sys.exit(0 if errors == sorted(errors, reverse=True) and np.allclose(gram, np.eye(len(values)), atol=1e-6) else 1)
