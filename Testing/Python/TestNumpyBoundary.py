"""The Dirichlet boundary condition in the numpy/SciPy layer (Filters/Python/numpy_api.py):
eigenpairs, signatures and spectral_filter bit for bit the filters' with BoundaryCondition
Dirichlet, the reduced S and A of laplacian(..., boundary_condition="dirichlet") against
eigenpairs through SciPy's eigsh, the zeros on the boundary, and the closed-surface warning."""
import os
import sys
import warnings

import numpy as np
import scipy.linalg
import scipy.sparse.linalg

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402

import laplacebeltrami as lb  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402

from lbo_shapes import field, point, run, same  # noqa: E402

check = lbo_shapes.Checks("TestNumpyBoundary")


# The unit disk: 3000 i.i.d. points and their rim (lbo_shapes.random_disk_with_rim).
xyz = lbo_shapes.random_disk_with_rim(3000, seed=1)
cloud = lbo_shapes.to_polydata(xyz)
k = 12

# --- 1. Bit for bit the filters' results, Dirichlet ---------------------------------------------
eigen = lb.vtkLaplaceBeltramiEigenvectors()
eigen.SetNumberOfEigenpairs(k)
eigen.SetBoundaryConditionToDirichlet()
out = run(eigen, cloud)
filter_values = field(out, "Eigenvalues")
filter_vectors = np.column_stack([point(out, "Eigenvector_%03d" % j) for j in range(k)])
boundary = point(out, "BoundaryPoints").astype(bool)
values, vectors = lb.eigenpairs(xyz, k, boundary_condition="dirichlet")
check(same(values, filter_values) and same(vectors, filter_vectors),
      "eigenpairs(boundary_condition='dirichlet') = the filter's, bit for bit")
check(same(lb.eigenpairs(xyz, k, boundary_condition=1)[0], values), "the mode by its number")
check(boundary.sum() >= 3000 ** 0.5 * 2 and boundary[3000:].all(), "the rim is boundary (%d points)" % boundary.sum())
check(np.all(vectors[boundary] == 0.0) and np.all(np.abs(vectors[~boundary]).max(axis=0) > 0),
      "every eigenvector is 0 on the boundary points, and only there")
check(values[0] > 1.0, "no zero eigenvalue with a boundary (lambda_0 = %.3f; the disk's is 5.78)" % values[0])

signatures = lb.vtkLaplaceBeltramiSignatures()
signatures.SetNumberOfEigenpairs(k)
signatures.SetBoundaryConditionToDirichlet()
sig_out = run(signatures, cloud)
mine = lb.signatures(xyz, number_of_eigenpairs=k, boundary_condition="Dirichlet")
check(same(mine.hks, point(sig_out, "HeatKernelSignature")), "signatures(...).hks = the filter's, Dirichlet")

spectral = lb.vtkLaplaceBeltramiSpectralFilter()
spectral.SetNumberOfBases(k)
spectral.SetBoundaryConditionToDirichlet()
spectral_out = run(spectral, cloud)
filtered = lb.spectral_filter(xyz, number_of_bases=k, boundary_condition="dirichlet")
check(same(filtered, numpy_support.vtk_to_numpy(spectral_out.GetPoints().GetData())),
      "spectral_filter = the filter's points, Dirichlet")

# --- 2. The reduced S and A, and SciPy's eigsh on them -----------------------------------------
S, A, rows = lb.laplacian(xyz, boundary_condition="dirichlet", return_rows=True)
m = int((~boundary).sum())
check(S.shape == (m, m) and A.shape == (m, m), "S and A have the %d rows off the boundary: %s" % (m, S.shape))
check(np.all(rows.index[boundary] == -1) and same(np.sort(rows.index[~boundary]), np.arange(m, dtype=rows.index.dtype)),
      "rows.index: -1 on the boundary, a row for every other point")
full_S, full_A = lb.laplacian(xyz)
free = np.flatnonzero(~boundary)
check((abs(full_S[free][:, free] - S)).max() == 0 and same(full_A.diagonal()[free], A.diagonal()),
      "the reduced S and A are the Neumann ones without the boundary's rows and columns")
# The filter's solver stops when the shift-inverted residual is below 1e-10 of the Ritz value
# (lboEigensolver.h), eigsh (tol 0) at round-off; an eigenvalue's error is below its residual, so
# 1e-8 relative (the bound) leaves a factor of 100. sigma = 0 lies below the spectrum: S
# is positive definite once the boundary is held.
scipy_values, scipy_vectors = scipy.sparse.linalg.eigsh(S, k, M=A, sigma=0.0)
order = np.argsort(scipy_values)
scipy_values, scipy_vectors = scipy_values[order], scipy_vectors[:, order]
relative = np.abs(scipy_values / values - 1)
check(relative.max() < 1e-8, "eigsh's eigenvalues = eigenpairs' to %.1e relative" % relative.max())
# Eigenspaces: the disk's doublets are split by the sampling, so the eigenvectors are compared
# by clusters separated by a relative gap g >= 5 % (Davis-Kahan: angle <= residual / g, 2e-9 per
# solver for a residual of 1e-10); the bound 1e-8 leaves a factor of 2.5 for both and rounding.
root = np.sqrt(A.diagonal())[:, None]
ours = vectors[rows.point_ids]
edges = [0] + [j for j in range(1, k) if values[j] / values[j - 1] - 1 > 0.05]
ends = edges[1:] + [k]
worst = 0.0
for start, end in zip(edges[:-1], ends[:-1]):  # the last cluster may be cut by k: left out
    angles = scipy.linalg.subspace_angles(root * ours[:, start:end], root * scipy_vectors[:, start:end])
    worst = max(worst, angles.max())
check(len(edges) >= 4 and worst < 1e-8,
      "eigenspaces of eigsh and eigenpairs within %.1e rad (%d clusters)" % (worst, len(edges) - 1))
u = np.where(rows.index >= 0, scipy_vectors[np.maximum(rows.index, 0), 0], 0.0)
check(np.all(u[boundary] == 0.0), "a solution on the rows expands with 0 on the boundary")

# --- 3. A closed surface keeps its zero, with a warning; a bad condition is an error ----------
sphere = lbo_shapes.fibonacci_sphere(1000)
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    closed_values, _ = lb.eigenpairs(sphere, 4, boundary_condition="dirichlet")
check(any("no boundary points" in str(w.message) for w in caught), "the closed sphere warns: %s"
      % [str(w.message) for w in caught])
check(abs(closed_values[0]) < 1e-8 * closed_values[1], "and keeps its zero eigenvalue")
try:
    lb.laplacian(xyz, boundary_condition="robin")
    check(False, "boundary_condition='robin' raises")
except lb.LaplaceBeltramiError as e:
    check("Neumann" in str(e) and "Dirichlet" in str(e), "boundary_condition='robin' raises: %s" % e)
check(lb.default_settings("eigenpairs")["boundary_condition"] == "Neumann", "the default is Neumann")
# The Operator filter builds no cells for a heat kernel on given areas, so it has no boundary flags.
with_areas = run(lb.vtkLaplaceBeltramiAreaElements(), cloud)
with_areas.GetPointData().RemoveArray("BoundaryPoints")
try:
    lb.laplacian(with_areas, operator_type="HeatKernel", boundary_condition="dirichlet")
    check(False, "laplacian(Dirichlet) of a heat kernel on given areas raises")
except lb.LaplaceBeltramiError as e:
    check("boundary points" in str(e), "laplacian(Dirichlet) of a heat kernel on given areas raises: %s" % e)

sys.exit(check.report())
