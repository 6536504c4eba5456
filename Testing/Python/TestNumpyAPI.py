"""The numpy/SciPy functions of laplacebeltrami (Filters/Python/numpy_api.py): bit for bit the
filters' results, the conventions their docstrings state, SciPy's eigsh on the returned S and A,
the rows of clouds with coincident points and outliers, and the errors."""
import math
import os
import sys
import tempfile
import warnings

import numpy as np
import scipy.linalg
import scipy.sparse.linalg

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lbo_shapes  # noqa: E402

import laplacebeltrami as lb  # noqa: E402
from laplacebeltrami import numpy_api  # noqa: E402
from vtkmodules.util import numpy_support  # noqa: E402
from vtkmodules.vtkCommonCore import vtkOutputWindow  # noqa: E402

from lbo_shapes import field, point, run, same  # noqa: E402

check = lbo_shapes.Checks("TestNumpyAPI")


def same_matrices(first, second):
    (s1, a1), (s2, a2) = first, second
    return (same(s1.indptr, s2.indptr) and same(s1.indices, s2.indices) and same(s1.data, s2.data)
            and same(a1.diagonal(), a2.diagonal()))


def operator_filter(cloud, **setters):
    operator = lb.vtkLaplaceBeltramiOperator()
    operator.ExportOperatorOn()
    operator.ComputeMeanCurvatureOff()
    for name, value in setters.items():
        getattr(operator, "Set" + name)(value)
    return run(operator, cloud)


def eigen_filter(cloud, k):
    eigen = lb.vtkLaplaceBeltramiEigenvectors()
    eigen.SetNumberOfEigenpairs(k)
    out = run(eigen, cloud)
    values = field(out, "Eigenvalues")
    return values, np.column_stack([point(out, "Eigenvector_%03d" % j) for j in range(len(values))])


# The unit sphere of the core's finite-volume and area tests: 8000 Fibonacci points, k = 20.
n = 8000
xyz = lbo_shapes.fibonacci_sphere(n)
cloud = lbo_shapes.to_polydata(xyz)

# --- 1. Bit for bit the filters' results ------------------------------------------------------
check(same(lb.normals(xyz), point(run(lb.vtkLaplaceBeltramiNormals(), cloud), "Normals")), "normals = the filter's")
out = run(lb.vtkLaplaceBeltramiAreaElements(), cloud)
areas, boundary = lb.area_elements(xyz, return_boundary=True)
check(same(areas, point(out, "AreaElement")), "area_elements = the filter's AreaElement")
check(same(boundary, point(out, "BoundaryPoints").astype(bool)) and not boundary.any(),
      "return_boundary = the filter's BoundaryPoints (none on a closed sphere)")
# Given normals reach the filter as the point array Normals.
radial = lbo_shapes.to_polydata(xyz, Normals=xyz)
check(same(lb.area_elements(xyz, normals=xyz), point(run(lb.vtkLaplaceBeltramiAreaElements(), radial), "AreaElement")),
      "area_elements with given normals = the filter's on a cloud with that Normals array")
check(not same(lb.area_elements(xyz, normals=xyz), areas), "given normals are used (the areas differ)")

S, A = lb.laplacian(xyz)
out = operator_filter(cloud)
check(same(S.indptr, field(out, "StiffnessRowOffsets").astype(S.indptr.dtype))
      and same(S.indices, field(out, "StiffnessColumns").astype(S.indices.dtype))
      and same(S.data, field(out, "StiffnessValues")) and same(A.diagonal(), field(out, "StiffnessMass")),
      "laplacian's S and A = the Operator's exported CSR arrays and StiffnessMass")
check(not S.data.flags.owndata, "S's values are the filter's StiffnessValues array, not a copy")
small = lbo_shapes.fibonacci_sphere(2000)
heat = lb.laplacian(small, operator_type="HeatKernel", number_of_neighbors=16, kernel_width_factor=2.0)
out = operator_filter(lbo_shapes.to_polydata(small), OperatorType=0, NumberOfNeighbors=16, KernelWidthFactor=2.0)
check(same(heat[0].data, field(out, "StiffnessValues")) and same(heat[1].diagonal(), field(out, "StiffnessMass")),
      "keywords reach the setters: the heat kernel with k = 16, width factor 2 = the filter so set")
check(same_matrices(lb.laplacian(small, operator_type=0), lb.laplacian(small, operator_type="heatkernel")),
      "a mode by number and by name (any case) are the same setting")

values, vectors, point_areas = lb.eigenpairs(xyz, 36, return_areas=True)
reference_values, reference_vectors = eigen_filter(cloud, 36)
check(same(values, reference_values) and same(vectors, reference_vectors),
      "eigenpairs = the Eigenvectors filter's Eigenvalues and Eigenvector_000..035")
check(same(point_areas, areas), "eigenpairs' areas = area_elements'")
# Spectrum slicing as in the filter: 40 pairs in slices of 16 (three shifts).
sliced = lb.vtkLaplaceBeltramiEigenvectors()
sliced.SetPairsPerSlice(16)
sliced.SetNumberOfEigenpairs(40)
out = run(sliced, lbo_shapes.to_polydata(small))
sliced_values, sliced_vectors = lb.eigenpairs(small, 40, pairs_per_slice=16)
check(same(sliced_values, field(out, "Eigenvalues"))
      and same(sliced_vectors, np.column_stack([point(out, "Eigenvector_%03d" % j) for j in range(40)])),
      "eigenpairs with pairs_per_slice = the filter's sliced eigenpairs")
# eigenvector_precision="float": float32 vectors, each the float64 one rounded once to nearest
# (|float(x) - x| <= 2^-24 |x|), and the same eigenvalues (the same double solve).
float_values, float_vectors = lb.eigenpairs(xyz, 36, eigenvector_precision="float")
check(float_vectors.dtype == np.float32 and vectors.dtype == np.float64
      and np.all(np.abs(float_vectors.astype(np.float64) - vectors) <= 2.0 ** -24 * np.abs(vectors))
      and np.allclose(float_values, values, rtol=1e-15, atol=0.0),
      "eigenpairs with eigenvector_precision='float' = the double eigenpairs rounded to float32")
check(lb.default_settings("eigenpairs")["eigenvector_precision"] == "Double"
      and "eigenvector_precision" not in lb.default_settings("signatures"),
      "eigenvector_precision: an eigenpairs keyword, Double by default, not one of signatures")

sig = lb.signatures(xyz, number_of_eigenpairs=30, number_of_times=8)
signature_filter = lb.vtkLaplaceBeltramiSignatures()
signature_filter.SetNumberOfEigenpairs(30)
signature_filter.SetNumberOfTimes(8)
out = run(signature_filter, cloud)
check(same(sig.hks, point(out, "HeatKernelSignature")) and same(sig.wks, point(out, "WaveKernelSignature"))
      and same(sig.gps, point(out, "GlobalPointSignature")) and same(sig.times, field(out, "HeatKernelTimes"))
      and same(sig.energies, field(out, "WaveKernelEnergies")) and sig.sigma == field(out, "WaveKernelSigma")[0],
      "signatures = the Signatures filter's arrays and field data")
check(sig.hks.shape == (n, 8) and sig.wks.shape == (n, 100) and sig.gps.shape == (n, 20), "signature shapes")

sources = np.zeros(n, dtype=np.uint8)
sources[[0, 4000]] = 1
geodesic = lb.vtkLaplaceBeltramiGeodesicDistance()
geodesic.SetInputArrayToProcess(0, 0, 0, 0, "Sources")
reference = point(run(geodesic, lbo_shapes.to_polydata(xyz, Sources=sources)), "GeodesicDistance")
check(same(lb.geodesic_distance(xyz, [0, 4000]), reference), "geodesic_distance(indices) = the filter's")
check(same(lb.geodesic_distance(xyz, sources.astype(bool)), reference), "geodesic_distance(mask) = the filter's")

bump = xyz[:, 2] ** 2
spectral = lb.vtkLaplaceBeltramiSpectralFilter()
spectral.SetNumberOfBases(36)
spectral.SetTransferToHeat()
spectral.SetTime(0.3)  # exp(-0.3 lambda_35) = 1e-4: the transfer has ended at the last basis
spectral.SetInputArrayToProcess(0, 0, 0, 0, "Values")
out = run(spectral, lbo_shapes.to_polydata(xyz, Values=bump))
filtered, filtered_bump = lb.spectral_filter(xyz, array=bump, number_of_bases=36, transfer="Heat", time=0.3)
check(same(filtered, numpy_support.vtk_to_numpy(out.GetPoints().GetData()))
      and same(filtered_bump, point(out, "Values_Filtered")), "spectral_filter = the SpectralFilter's points and array")

# A vtkPointSet is used as it is and left unchanged.
check(same_matrices(lb.laplacian(cloud), (S, A)), "laplacian(vtkPolyData) = laplacian(array)")
arrays_before = cloud.GetPointData().GetNumberOfArrays()
lb.geodesic_distance(cloud, [0])
lb.area_elements(cloud, normals=xyz)
check(cloud.GetPointData().GetNumberOfArrays() == arrays_before, "the caller's vtkPointSet is not modified")

# --- 2. float32 and Fortran order: the points reach VTK without a copy when they can --------------
fortran = np.asfortranarray(xyz)
check(same_matrices(lb.laplacian(fortran), (S, A)), "Fortran-ordered points give the same S and A")
single = xyz.astype(np.float32)
check(same_matrices(lb.laplacian(single), lb.laplacian(single.astype(np.float64))),
      "float32 points = float64 points of the same values (the filters centre them in double)")
shared = numpy_support.vtk_to_numpy(numpy_api._input(xyz).GetPoints().GetData())
check(np.shares_memory(shared, xyz), "C-ordered float64 points are shared with VTK, not copied")
check(np.shares_memory(numpy_support.vtk_to_numpy(numpy_api._input(single).GetPoints().GetData()), single),
      "C-ordered float32 points are shared with VTK")
check(not np.shares_memory(numpy_support.vtk_to_numpy(numpy_api._input(fortran).GetPoints().GetData()), fortran),
      "Fortran-ordered points are converted (once)")

# --- 3. The unit sphere --------------------------------------------------------------------------
# Core.AreaElements.UnitSphereTotalArea: this cloud's total area within 1 % of 4 pi.
check(abs(A.diagonal().sum() / (4 * math.pi) - 1) < 0.01, "sum of A = %.6f within 1 %% of 4 pi" % A.diagonal().sum())
# Core.FiniteVolume.UniformSphereEigenvalues (this cloud): second order, within lambda h^2 / 6
# relative of l (l + 1) with h^2 = 4 pi / N, and the constant mode below 1e-9.
h2 = 4 * math.pi / n
exact = np.concatenate([[l * (l + 1.0)] * (2 * l + 1) for l in range(6)])
check(abs(values[0]) < 1e-9, "lambda_0 = %.1e is zero" % values[0])
check(np.all(np.abs(values[1:] / exact[1:] - 1) < exact[1:] * h2 / 6),
      "eigenvalues within lambda h^2 / 6 of l(l+1): worst %.2e" % np.max(np.abs(values[1:] / exact[1:] - 1)))

# --- 4. S and A as the docstrings state them -------------------------------------------------
check(S.format == "csr" and A.format == "dia" and S.shape == A.shape == (n, n), "S is CSR, A diagonal, N x N")
check(abs(S - S.T).max() == 0.0, "S is symmetric (stored in full, both triangles equal)")
diagonal = S.diagonal()
# Core.FiniteVolume.SymmetricMMatrixWithZeroRowSums: |row sum| <= 1e-12 of the diagonal.
check(np.all(np.abs(S @ np.ones(n)) <= 1e-12 * diagonal), "S 1 = 0")
off = S - scipy.sparse.diags(diagonal)
check(np.all(diagonal > 0) and off.data.max() < 0, "positive diagonal, negative couplings (weak form, PSD sign)")
check(np.all(A.diagonal() > 0) and same(A.diagonal(), areas), "A = diag(area_elements)")
# Core.Eigensolver ExpectAOrthonormal: 1e-10.
gram = vectors.T @ (A @ vectors)
check(np.abs(gram - np.eye(36)).max() < 1e-10, "vectors.T @ A @ vectors = I (%.1e)" % np.abs(gram - np.eye(36)).max())

# --- 5. SciPy's eigsh on the returned S and A against eigenpairs ------------------------------
# The filter's solver stops when the shift-inverted residual is below 1e-10 of the Ritz value
# (lboEigensolver.h), eigsh (tol 0) at round-off. An eigenvalue's error is below its residual;
# 1e-8 relative (the bound) is 100 times that. The constant mode: 1e-8 of lambda_1.
scipy_values, scipy_vectors = scipy.sparse.linalg.eigsh(S, 36, M=A, sigma=-0.01)
order = np.argsort(scipy_values)
scipy_values, scipy_vectors = scipy_values[order], scipy_vectors[:, order]
check(abs(scipy_values[0]) < 1e-8 * values[1] and abs(values[0]) < 1e-8 * values[1], "both have lambda_0 = 0")
relative = np.abs(scipy_values[1:] / values[1:] - 1)
check(relative.max() < 1e-8, "eigsh's eigenvalues = eigenpairs' to %.1e relative" % relative.max())
# Eigenvectors: the eigenspace of every cluster l (2l + 1 values near l (l + 1)), angles in the
# A inner product. Davis-Kahan: an angle is at most the residual over the gap to the other
# clusters; in the shift-inverted problem the relative gap of cluster l to l + 1 is
# 1 - lambda_l / lambda_(l+1) = 2 / (l + 2) >= 2/7, so a residual of 1e-10 gives < 3.5e-10 per
# solver. 1e-8 leaves a factor of 14 for both and the rounding of the angle computation.
root = np.sqrt(A.diagonal())[:, None]
worst = 0.0
for l in range(6):
    cluster = slice(l * l, (l + 1) * (l + 1))
    angles = scipy.linalg.subspace_angles(root * vectors[:, cluster], root * scipy_vectors[:, cluster])
    worst = max(worst, angles.max())
check(worst < 1e-8, "eigenspaces of eigsh and eigenpairs within %.1e rad, clusters l = 0..5" % worst)
# Strong form: -Delta h = A^-1 S h = lambda h. A shift-inverted residual below 1e-10 of the Ritz
# value is, multiplied back by S - sigma A, a residual of S h - lambda A h below 1e-10 of
# ||S - sigma A|| ||h||: in A^-1 terms 1e-10 ||A^-1 S||_inf max|h| (the largest row sum, about
# 8 / h^2 here).
strong = S @ vectors / A.diagonal()[:, None] - vectors * values
row_sums = np.asarray(abs(S).sum(axis=1)).ravel()
bound = 1e-10 * (row_sums / A.diagonal()).max() * np.abs(vectors).max()
check(np.abs(strong).max() < bound, "A^-1 S h = lambda h: residual %.1e below %.1e" % (np.abs(strong).max(), bound))

# --- 6. Coincident points and an outlier: rows, index, and eigsh on what laplacian returns -------
base = lbo_shapes.fibonacci_sphere(2000)
messy = np.vstack([base, base[:10], [[0.0, 0.0, 3.0]]])  # 10 copies, one point 2 radii off
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    S2, A2, rows = lb.laplacian(messy, return_rows=True)
texts = [str(w.message) for w in caught if issubclass(w.category, lb.LaplaceBeltramiWarning)]
check(any("coincide" in t for t in texts) and any("outlier" in t for t in texts),
      "the filter's warnings on copies and outliers arrive as LaplaceBeltramiWarning: %s" % texts)
check(S2.shape == A2.shape == (2000, 2000) and rows.point_ids.shape == (2000,) and rows.index.shape == (2011,),
      "one row per distinct point: 2000 rows for 2011 points")
check(same(rows.index[rows.point_ids], np.arange(2000)), "index[point_ids] = arange(M)")
check(same(rows.point_ids, np.arange(2000)) and same(rows.index[2000:2010], rows.index[:10]),
      "the copies take their originals' rows")
# The filters warn again on every run of this cloud; the warnings were checked above.
warnings.simplefilter("ignore", lb.LaplaceBeltramiWarning)
nearest = np.argmin(np.linalg.norm(base - messy[-1], axis=1))
check(rows.index[-1] == rows.index[nearest], "the outlier takes the row of its nearest point")
check(abs(A2.diagonal().sum() / lb.area_elements(messy).sum() - 1) < 1e-12, "the rows' masses sum to the points' areas")
messy_values, messy_vectors, messy_areas = lb.eigenpairs(messy, 10, return_areas=True)
check(same(messy_vectors, messy_vectors[rows.point_ids][rows.index]),
      "u[rows.index] expands row values exactly as the filter's per-point arrays do")
gram = messy_vectors.T @ (messy_areas[:, None] * messy_vectors)
check(np.abs(gram - np.eye(10)).max() < 1e-10, "per-point vectors are orthonormal in the per-point areas")
messy_scipy = np.sort(scipy.sparse.linalg.eigsh(S2, 10, M=A2, sigma=-0.01, return_eigenvectors=False))
check(np.all(np.abs(messy_scipy[1:] / messy_values[1:] - 1) < 1e-8), "eigsh works on the returned rows")
check(same_matrices((S2, A2), lb.laplacian(messy)), "return_rows changes nothing in S and A")

# Correspondence: a flat region without symmetry and the same region rolled onto a cylinder,
# sampled independently (Testing/Cxx/TestLaplaceBeltramiCorrespondence.cxx has the same case).
def planar_region(count, seed, kappa):
    """count i.i.d. points of x in [0, 2], 0 <= y <= 0.7 + 0.25 x + 0.12 sin 2.5x, minus a disk
    of radius 0.18 at (1.35, 0.45), rolled onto a cylinder of curvature kappa; and their x."""
    generator = np.random.default_rng(seed)
    xy = generator.uniform((0.0, 0.0), (2.0, 1.5), size=(4 * count, 2))
    x, y = xy[:, 0], xy[:, 1]
    keep = (y <= 0.7 + 0.25 * x + 0.12 * np.sin(2.5 * x)) & ((x - 1.35) ** 2 + (y - 0.45) ** 2 >= 0.18 ** 2)
    x, y = x[keep][:count], y[keep][:count]
    return np.column_stack([np.sin(kappa * x) / kappa, (1.0 - np.cos(kappa * x)) / kappa, y]), x


flat, flat_x = planar_region(2000, 1, 1e-9)
rolled, rolled_x = planar_region(2000, 2, 1.5)
mapped = lb.correspondence(flat, rolled, target_arrays={"FlatX": rolled_x}, number_of_bases_start=10,
                           number_of_bases_end=30)
corr = lb.vtkLaplaceBeltramiCorrespondence()
corr.SetNumberOfBasesStart(10)
corr.SetNumberOfBasesEnd(30)
corr.SetTargetData(lbo_shapes.to_polydata(rolled))
out = run(corr, lbo_shapes.to_polydata(flat))
check(same(mapped.point_ids, point(out, "CorrespondingPointId"))
      and same(mapped.functional_map, field(out, "FunctionalMap"))
      and same(mapped.positions, point(out, "CorrespondencePosition")),
      "correspondence = the Correspondence filter's arrays and field data")
check(mapped.functional_map.shape == (30, 30) and mapped.positions.shape == (2000, 3), "correspondence shapes")
check(np.array_equal(mapped.transferred["FlatX"], rolled_x[mapped.point_ids]), "the transferred array")
# A mirrored or shuffled map is off by about a third of the width (2); a correct one by about the
# spacing (0.03).
check(np.mean(np.abs(mapped.transferred["FlatX"] - flat_x)) < 0.1, "the map follows the flat parametrisation")

warnings.simplefilter("default", lb.LaplaceBeltramiWarning)

# --- 7. Errors: the filter's message as LaplaceBeltramiError, nothing on stderr ----------------
window = vtkOutputWindow.GetInstance().GetAddressAsString("vtkObject")


def raises(error, call, *words):
    try:
        call()
    except error as caught:
        text = str(caught)
        return all(word in text for word in words), text
    return False, "no exception"


stderr = tempfile.TemporaryFile()
saved = os.dup(2)
os.dup2(stderr.fileno(), 2)
try:
    outcomes = [
        ("NaN points", raises(lb.LaplaceBeltramiError, lambda: lb.laplacian(np.where(xyz > 0.99, np.nan, xyz)),
                              "non-finite")),
        ("3 points", raises(lb.LaplaceBeltramiError, lambda: lb.eigenpairs(xyz[:3], 2), "at least 4")),
        ("NaN setting", raises(ValueError, lambda: lb.laplacian(small, radius=float("nan")), "Radius")),
        ("unknown keyword", raises(TypeError, lambda: lb.laplacian(small, number_of_neighbours=10),
                                   "number_of_neighbours", "number_of_neighbors")),
        ("setting of another filter", raises(TypeError, lambda: lb.laplacian(small, smoothing=True), "smoothing")),
        ("out of range", raises(lb.LaplaceBeltramiError, lambda: lb.normals(small, number_of_neighbors=2),
                                "number_of_neighbors", "3 to 1000")),
        ("unknown mode", raises(lb.LaplaceBeltramiError, lambda: lb.area_elements(small, area_method="Delaunay"),
                                "AVD", "PBMH")),
        ("(N, 2) points", raises(lb.LaplaceBeltramiError, lambda: lb.laplacian(xyz[:, :2]), "(N, 3)")),
        ("no points", raises(lb.LaplaceBeltramiError, lambda: lb.normals(np.zeros((0, 3))), "no points")),
        ("k = 0", raises(lb.LaplaceBeltramiError, lambda: lb.eigenpairs(small, 0), "k must")),
        ("source out of range", raises(lb.LaplaceBeltramiError, lambda: lb.geodesic_distance(small, [2000]), "[0, 2000)")),
        ("landmark out of range", raises(lb.LaplaceBeltramiError,
                                         lambda: lb.correspondence(small, small, landmarks=[(0, 5000)]),
                                         "landmark pair (0, 5000)")),
        ("normals of the wrong shape", raises(lb.LaplaceBeltramiError, lambda: lb.normals(small, normals=xyz), "normals")),
    ]
finally:
    os.dup2(saved, 2)
    os.close(saved)
stderr.seek(0)
printed = stderr.read().decode(errors="replace")
for what, (ok, text) in outcomes:
    check(ok, "%s: %s" % (what, text))
check(issubclass(lb.LaplaceBeltramiError, ValueError), "LaplaceBeltramiError is a ValueError")
check(printed == "", "nothing printed to stderr by the failing runs: %r" % printed[:300])
check(vtkOutputWindow.GetInstance().GetAddressAsString("vtkObject") == window, "VTK's output window is restored")
# The keywords are the filters' settings (vtkLaplaceBeltramiEigenvectors.h and its base classes),
# read from the class: a setting added there becomes a keyword, one the function sets is none.
keywords = lb.default_settings("eigenpairs")
check({"number_of_neighbors", "area_method", "radius", "radius_factor", "operator_type", "kernel_width",
       "kernel_width_factor", "kernel_support", "adaptive_kernel_width", "normalize_kernel",
       "crease_aware_distance", "pairs_per_slice", "eigensolver"} <= set(keywords)
      and "number_of_eigenpairs" not in keywords and keywords["number_of_neighbors"] == -1 and keywords["radius"] == -1
      and keywords["operator_type"] == "FromInput" and keywords["area_method"] == "FromInput", "eigenpairs' keywords and defaults: %s" % keywords)
# FromInput by name (the settings' mode), on points that record nothing: k = 20 and Radius 0, the
# same computation (so equal to rounding; 1e-12 allows for nothing but that).
check(np.allclose(lb.area_elements(small, number_of_neighbors="FromInput", radius="FromInput"),
                  lb.area_elements(small, number_of_neighbors=20, radius=0.0), rtol=1e-12, atol=0.0),
      "number_of_neighbors and radius FromInput give k = 20 and Radius 0 when nothing is recorded")
check("export_operator" not in lb.default_settings("laplacian") and "pairs_per_slice" not in lb.default_settings("laplacian"),
      "laplacian takes no setting that cannot change S or A")

sys.exit(check.report())
