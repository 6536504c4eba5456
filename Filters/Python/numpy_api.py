"""numpy and SciPy functions over the LaplaceBeltrami filters.

Each function builds a vtkPolyData on the given points (no copy for a C-ordered float32 or
float64 (N, 3) array, one conversion otherwise), runs one filter of this package on it and
returns the filter's arrays as numpy arrays (views of the filter's output, no further copy), so
the results are those of the filter bit for bit. A vtkPointSet is taken as it is, with its point
arrays (`Normals`, `AreaElement`, `Eigenvector_000`... are reused by the filters as in a pipeline);
it is not modified.

Settings are the filter's, in snake case (`number_of_neighbors=30` calls
`SetNumberOfNeighbors(30)`); a mode takes its number or its name (`area_method="PBMH"`). An
unknown keyword raises TypeError, a value outside the setting's range or a filter error raises
LaplaceBeltramiError (a ValueError) with the filter's message, and nothing is printed to VTK's
output window; the filter's warnings become LaplaceBeltramiWarning (Python's `warnings`).

Conventions (every function):
- S h = lambda A h: S is the stiffness matrix in weak form (not divided by the area), symmetric
  positive semi-definite, S 1 = 0, off-diagonal entries <= 0 (finite volume); A = diag(areas).
- The eigenvalues are those of -Delta, ascending, >= 0, one zero per connected component
  (Neumann); the eigenvectors are A-orthonormal: vectors.T @ A @ vectors = I.
- Strong form: -Delta f = A^-1 S f (`S @ f / A.diagonal()`); Delta f = -A^-1 S f.
- libigl: cotmatrix L = -S (negative semi-definite), massmatrix M = A; its -L h = lambda M h is
  S h = lambda A h. robust-laplacian: (L, M) = (S, A), the same sign and scaling.
- Boundary conditions: Neumann by default (the operators as assembled, no flux across the
  boundary). `boundary_condition="dirichlet"` (eigenpairs, signatures, spectral_filter: the
  filters' BoundaryCondition) holds the eigenvectors at 0 on the boundary points
  (`area_elements(..., return_boundary=True)`, the filters' BoundaryPoints): their rows and
  columns of S and A are removed before the eigensolve, every eigenvector is 0 there, and a
  connected component with boundary points has no zero eigenvalue (a closed one keeps its zero,
  with a LaplaceBeltramiWarning). `laplacian(..., boundary_condition="dirichlet")` returns those
  reduced S and A.
- Rows: S and A have one row per distinct point. When points coincide (closer than 1e-6 of the
  spacing) a group is one row with the group's area; detached outliers have no row. Then S is
  M x M with M < N; `laplacian(..., return_rows=True)` also gives `point_ids` (the input point
  each row stands for: restrict f with `f[point_ids]`) and `index` (the row each input point takes
  its values from: expand u with `u[index]`, as the filters' per-point arrays do).
"""
import collections
import re
import textwrap
import warnings

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow, vtkPoints, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkPointSet, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm

from .LaplaceBeltramiFilters import (
    vtkLaplaceBeltramiAreaElements,
    vtkLaplaceBeltramiCorrespondence,
    vtkLaplaceBeltramiEigenvectors,
    vtkLaplaceBeltramiGeodesicDistance,
    vtkLaplaceBeltramiNormals,
    vtkLaplaceBeltramiOperator,
    vtkLaplaceBeltramiSignatures,
    vtkLaplaceBeltramiSpectralFilter,
)

__all__ = ["LaplaceBeltramiError", "LaplaceBeltramiWarning", "Rows", "Signatures", "normals",
           "area_elements", "laplacian", "eigenpairs", "signatures", "geodesic_distance",
           "spectral_filter", "Correspondence", "correspondence", "default_settings"]


class LaplaceBeltramiError(ValueError):
    """A LaplaceBeltrami filter refused its input or settings; the message is the filter's."""


class LaplaceBeltramiWarning(UserWarning):
    """A warning of a LaplaceBeltrami filter (coincident points, outliers, a reduced setting)."""


Rows = collections.namedtuple("Rows", ["point_ids", "index"])
Rows.__doc__ = """The rows of S and A against the input points (see laplacian).

point_ids: (M,) the input point each row stands for; f[point_ids] is f on the rows.
index: (N,) the row each input point takes its values from (coincident points their group's
    row, a detached outlier its nearest remaining point's); u[index] is u on the input points.
    index[point_ids] == arange(M)."""

Signatures = collections.namedtuple("Signatures", ["hks", "wks", "gps", "times", "energies", "sigma"])
Signatures.__doc__ = """Point signatures (see signatures): hks (N, times), wks (N, energies),
gps (N, components), the heat kernel times, the wave kernel energies and its sigma."""

Correspondence = collections.namedtuple("Correspondence",
                                        ["point_ids", "positions", "functional_map", "transferred"])
Correspondence.__doc__ = """A map from the source's points to the target's (see correspondence):
point_ids (N_s,) the target point of each source point, positions (N_s, 3) its coordinates,
functional_map (k, k) the final C, transferred {name: the target array at point_ids}."""

# Methods of the filters that are not settings: everything vtkPolyDataAlgorithm already has.
_BASE_METHODS = frozenset(dir(vtkPolyDataAlgorithm))


def _snake(camel):
    """NumberOfGPSComponents -> number_of_gps_components."""
    return re.sub(r"(?<=[a-z0-9])(?=[A-Z])|(?<=[A-Z])(?=[A-Z][a-z])", "_", camel).lower()


def _settings_of(cls, excluded=()):
    """snake_case -> CamelCase for every Set/Get pair the LaplaceBeltrami class adds."""
    names = {}
    for attr in dir(cls):
        if attr.startswith("Set") and attr not in _BASE_METHODS:
            camel = attr[3:]
            if hasattr(cls, "Get" + camel) and camel not in excluded:
                names[_snake(camel)] = camel
    return names


# Per function: the filter class and the settings it does not take from the caller (set by the
# function, or without effect on what it returns).
_EIGEN_FREE = ("PairsPerSlice",)  # a setting of the base class that only eigensolves read
# A setting of the base class that only the filter writing Eigenvector_ arrays reads.
_PRECISION = ("EigenvectorPrecision",)
_FUNCTIONS = {
    "normals": (vtkLaplaceBeltramiNormals, ()),
    "area_elements": (vtkLaplaceBeltramiAreaElements, ()),
    # Smoothing and ComputeMeanCurvature change only the filter's pointwise arrays, not S or A.
    "laplacian": (vtkLaplaceBeltramiOperator,
                  ("ExportOperator", "ComputeMeanCurvature", "Smoothing", "SmoothingWidthFactor")
                  + _EIGEN_FREE + _PRECISION),
    "eigenpairs": (vtkLaplaceBeltramiEigenvectors, ("NumberOfEigenpairs",)),
    "signatures": (vtkLaplaceBeltramiSignatures, _PRECISION),
    "geodesic_distance": (vtkLaplaceBeltramiGeodesicDistance, _EIGEN_FREE + _PRECISION),
    "spectral_filter": (vtkLaplaceBeltramiSpectralFilter, _PRECISION),
    "correspondence": (vtkLaplaceBeltramiCorrespondence, _PRECISION),
}
_SETTINGS = {name: _settings_of(cls, excluded) for name, (cls, excluded) in _FUNCTIONS.items()}


def default_settings(function):
    """The keyword settings of a function of this module (a name or the function) with their
    defaults, as a dict {snake_case: default}; help() of the filter class tells their meaning."""
    name = getattr(function, "__name__", function)
    if name not in _SETTINGS:
        raise TypeError("no function %r here; these take settings: %s" % (name, ", ".join(_SETTINGS)))
    instance = _FUNCTIONS[name][0]()
    defaults = {}
    for snake, camel in sorted(_SETTINGS[name].items()):
        # A mode by its name where the class tells it (a name is accepted as the setting too).
        as_string = getattr(instance, "Get%sAsString" % camel, None)
        defaults[snake] = as_string() if as_string else getattr(instance, "Get" + camel)()
    return defaults


def _apply_settings(function, algorithm, given):
    """Calls the CamelCase setters for the snake_case keywords, checking names and ranges."""
    known = _SETTINGS[function]
    for snake, value in given.items():
        if snake not in known:
            raise TypeError("%s() got an unexpected keyword argument %r; its settings are: %s"
                            % (function, snake, ", ".join(sorted(known))))
        camel = known[snake]
        if isinstance(value, str):
            modes = {m[len("Set" + camel + "To"):].lower(): m for m in dir(algorithm)
                     if m.startswith("Set" + camel + "To")}
            if value.lower() not in modes:
                raise LaplaceBeltramiError("%s=%r is not a mode of %s; the modes are: %s" % (
                    snake, value, camel, ", ".join(m[len("Set" + camel + "To"):] for m in modes.values())))
            getattr(algorithm, modes[value.lower()])()
            continue
        if isinstance(value, (bool, np.bool_)):
            value = int(value)
        low = getattr(algorithm, "Get%sMinValue" % camel, None)
        high = getattr(algorithm, "Get%sMaxValue" % camel, None)
        # NaN passes (the comparisons are false): the filter itself refuses it, naming the setting.
        if low is not None and high is not None and (value < low() or value > high()):
            raise LaplaceBeltramiError("%s=%r is outside its range %g to %g (%s)"
                                       % (snake, value, low(), high(), camel))
        getattr(algorithm, "Set" + camel)(value)


def _as_array(values, name, shape):
    """A float64 C-ordered array of the given shape."""
    array = np.ascontiguousarray(values, dtype=np.float64)
    if array.shape != shape:
        raise LaplaceBeltramiError("%s must have shape %s (one row per point), not %s"
                                   % (name, shape, np.shape(values)))
    return array


def _add_point_array(data, name, values):
    array = numpy_support.numpy_to_vtk(values, deep=False)  # keeps a reference to `values`
    array.SetName(name)
    data.GetPointData().AddArray(array)
    return array


def _input(points, normals=None):
    """The vtkPointSet the filter runs on: the caller's (a shallow copy when arrays are added) or
    a vtkPolyData on the numpy points, sharing their memory when they are C-ordered floats."""
    if isinstance(points, vtkPointSet):
        if points.GetNumberOfPoints() == 0:
            raise LaplaceBeltramiError("the point set has no points")
        data = points
        if normals is not None:
            data = points.NewInstance()
            data.ShallowCopy(points)  # own point data, shared arrays: the caller's stays unchanged
    else:
        array = np.asarray(points)
        if array.ndim != 2 or array.shape[1] != 3:
            raise LaplaceBeltramiError("points must be an (N, 3) array or a vtkPointSet, not shape %s"
                                       % (array.shape,))
        if array.shape[0] == 0:
            raise LaplaceBeltramiError("the cloud has no points")
        if not np.issubdtype(array.dtype, np.floating) and not np.issubdtype(array.dtype, np.integer):
            raise LaplaceBeltramiError("points must be real numbers, not %s" % array.dtype)
        if array.dtype not in (np.float32, np.float64):
            array = array.astype(np.float64)  # the one conversion (integers, float16, float128)
        # Fortran order, strided views, read-only or byte-swapped arrays: one contiguous copy.
        if not (array.flags.c_contiguous and array.flags.writeable and array.dtype.isnative):
            array = np.array(array, dtype=array.dtype.newbyteorder("="), order="C")
        vtk_points = vtkPoints()
        vtk_points.SetData(numpy_support.numpy_to_vtk(array, deep=False))
        data = vtkPolyData()
        data.SetPoints(vtk_points)
    if normals is not None:
        values = _as_array(normals, "normals", (data.GetNumberOfPoints(), 3))
        data.GetPointData().SetNormals(_add_point_array(data, "Normals", values))
    return data


def _message(text):
    """The filter's own words from a VTK error or warning text."""
    text = re.sub(r"\A\s*(ERROR|Warning): In [^\n]*\n", "", text)
    text = re.sub(r"\A\s*vtk\w+ \(0x[0-9a-fA-F]+\): ", "", text)
    return text.strip()


def _run(function, algorithm, data, given):
    """Runs the filter on data with the caller's settings; raises its error, passes its
    warnings on. Returns the output data object."""
    _apply_settings(function, algorithm, given)
    errors, warnings_seen = [], []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, text):
        errors.append(_message(text))

    @calldata_type(VTK_STRING)
    def on_warning(obj, event, text):
        warnings_seen.append(_message(text))

    @calldata_type(VTK_STRING)
    def on_executive_error(obj, event, text):
        pass  # "Algorithm ... returned failure": the filter's own error says why

    algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
    algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)
    # An object with an ErrorEvent observer hands its errors to it instead of VTK's logger and
    # output window; the executive reports the failure of RequestData once more.
    algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_executive_error)
    # Messages of any other object go to a string window instead of stderr. The previous window
    # is held here, so that SetInstance can restore it.
    previous = vtkOutputWindow.GetInstance()
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    try:
        algorithm.SetInputData(data)
        algorithm.Update()
    finally:
        vtkOutputWindow.SetInstance(previous)
    for text in warnings_seen:
        warnings.warn(text, LaplaceBeltramiWarning, stacklevel=3)
    output = algorithm.GetOutputDataObject(0)
    if errors:
        raise LaplaceBeltramiError(errors[0])
    if output is None or output.GetNumberOfPoints() != data.GetNumberOfPoints():
        other = window.GetOutput().strip()
        raise LaplaceBeltramiError("%s gave no result%s" % (
            algorithm.GetClassName(), (": " + _message(other)) if other else ""))
    return output


def _point_array(output, name):
    array = output.GetPointData().GetArray(name)
    if array is None:
        raise LaplaceBeltramiError("the filter's output has no point array %r" % name)
    return numpy_support.vtk_to_numpy(array)


def _field_array(output, name):
    array = output.GetFieldData().GetArray(name)
    if array is None:
        raise LaplaceBeltramiError("the filter's output has no field array %r" % name)
    return numpy_support.vtk_to_numpy(array)


def normals(points, normals=None, **settings):
    """Unit normals of a point cloud (vtkLaplaceBeltramiNormals): PCA over the k nearest
    neighbours, consistently oriented (outward on closed surfaces).

    points: (N, 3) float32/float64 array (C or Fortran order) or a vtkPointSet.
    normals: optional (N, 3) input normals: passed through with keep_input_normals=True;
    otherwise, with the default orientation (consistent), each estimated normal takes the sign
    of the given one at its point. orientation="viewpoint" with viewpoint=(x, y, z) turns them
    towards that sensor position.
    Returns an (N, 3) float64 array of unit vectors.
    """
    data = _input(points, normals)
    output = _run("normals", vtkLaplaceBeltramiNormals(), data, settings)
    return _point_array(output, "Normals")


def area_elements(points, normals=None, return_boundary=False, **settings):
    """Area element of every point (vtkLaplaceBeltramiAreaElements): the area of its local
    Voronoi cell in the tangent plane; they sum to the surface area. These are the diagonal of A.

    points: (N, 3) array or vtkPointSet; normals: optional (N, 3) normals for the tangent planes.
    Returns areas (N,), and with return_boundary=True also a boolean (N,) array, True at the
    points on the boundary of the sampled surface (BoundaryPoints). Coincident points share
    their group's area equally; detached outliers get 0.
    """
    data = _input(points, normals)
    output = _run("area_elements", vtkLaplaceBeltramiAreaElements(), data, settings)
    areas = _point_array(output, "AreaElement")
    if return_boundary:
        return areas, _point_array(output, "BoundaryPoints").astype(bool)
    return areas


_PROBE = "LaplaceBeltramiRowProbe"


def _rows_from_probe(output, point_ids):
    """index: the row of every input point, read off the filter's own expansion of rows to points:
    the Laplacian of a random probe has (almost surely) distinct values on the rows, and every
    input point carries its row's value (the representative point point_ids[r] carries row r's)."""
    per_point = _point_array(output, _PROBE + "_Laplacian")
    row_values = per_point[point_ids]
    order = np.argsort(row_values, kind="stable")
    ordered = row_values[order]
    if np.any(ordered[1:] == ordered[:-1]):
        return None
    position = np.searchsorted(ordered, per_point)
    position[position == len(ordered)] = 0
    if not np.array_equal(ordered[position], per_point):
        return None
    return order[position]


def _matrices(output):
    """S (csr) and A (dia) from the Operator's exported field arrays; S's values are the
    filter's array (no copy), its indices int32 when they fit (SciPy's choice: one copy)."""
    from scipy import sparse

    m = output.GetFieldData().GetArray("StiffnessPointIds").GetNumberOfTuples()
    S = sparse.csr_matrix((_field_array(output, "StiffnessValues"), _field_array(output, "StiffnessColumns"),
                           _field_array(output, "StiffnessRowOffsets")), shape=(m, m), copy=False)
    A = sparse.diags(_field_array(output, "StiffnessMass"), 0, shape=(m, m), format="dia")
    return S, A


def _is_dirichlet(boundary_condition):
    """True for Dirichlet, False for Neumann (by name, any case, or by the filters' number)."""
    names = {"neumann": False, "dirichlet": True, 0: False, 1: True}
    key = boundary_condition.lower() if isinstance(boundary_condition, str) else boundary_condition
    if isinstance(key, (bool, np.bool_)) or key not in names:
        raise LaplaceBeltramiError("boundary_condition=%r is not a boundary condition; they are: "
                                   "Neumann (0), Dirichlet (1)" % (boundary_condition,))
    return names[key]


def _dirichlet_rows(output, S, A, rows):
    """S and A without the rows and columns of the boundary points (BoundaryPoints), and the
    Rows of what is left (index -1 for the input points on the boundary)."""
    from scipy import sparse

    if output.GetPointData().GetArray("BoundaryPoints") is None:
        raise LaplaceBeltramiError("boundary_condition='dirichlet' needs the boundary points, and "
                                   "this operator was built without cells (a HeatKernel on the "
                                   "input's AreaElement); drop the input's AreaElement")
    point_ids = _field_array(output, "StiffnessPointIds")
    free = np.flatnonzero(_point_array(output, "BoundaryPoints")[point_ids] == 0)
    S = S[free][:, free].tocsr()
    A = sparse.diags(A.diagonal()[free], 0, format="dia")
    if rows is None:
        return S, A, None
    reduced = np.full(len(point_ids), -1, dtype=np.int64)
    reduced[free] = np.arange(len(free))
    return S, A, Rows(point_ids[free], reduced[rows.index])


def laplacian(points, normals=None, return_rows=False, boundary_condition="neumann", **settings):
    """The Laplace-Beltrami operator of a point cloud as SciPy sparse matrices: S, A.

    Runs vtkLaplaceBeltramiOperator with ExportOperator on (ComputeMeanCurvature and Smoothing
    off: they change only the filter's pointwise arrays) and builds
    S from its field arrays (StiffnessRowOffsets, StiffnessColumns, StiffnessValues) without
    copying the values.

    S: scipy.sparse.csr_matrix (M, M), the stiffness in weak form (not divided by the area),
       symmetric positive semi-definite, S @ ones = 0, off-diagonal entries <= 0.
    A: scipy.sparse.dia_matrix (M, M), the diagonal mass (A.diagonal(): the area elements).
    The eigenproblem is S h = lambda A h, e.g.
        values, vectors = scipy.sparse.linalg.eigsh(S, k, M=A, sigma=-1e-8)
    with vectors.T @ A @ vectors = I. Strong form: -Delta f = A^-1 S f = S @ f / A.diagonal().
    libigl: L = -S, M = A (cotmatrix is negative semi-definite). robust-laplacian:
    L, M = S, A (`L, M = robust_laplacian.point_cloud_laplacian(points)` becomes
    `S, A = laplacebeltrami.laplacian(points)`).

    Rows: M = N and row i is point i, unless points coincide (one row per group, its mass the
    group's total area) or outliers were detached (no row; a warning says how many). With
    return_rows=True the result is (S, A, rows), rows a Rows(point_ids, index): f[rows.point_ids]
    restricts f to the rows, u[rows.index] expands a solution to every input point (as the
    filters' per-point arrays do; index costs one sparse product in the filter).

    boundary_condition: "neumann" (default: the operator as assembled) or "dirichlet": S and A
    come reduced, without the rows and columns of the boundary points (the filter's
    BoundaryPoints), so that eigsh(S, k, M=A, sigma=...) solves the Dirichlet problem (u = 0 on
    the boundary) and S is positive definite on every component with boundary points. Then
    M is the number of rows off the boundary; rows.point_ids are their input points and
    rows.index is -1 for the input points on the boundary: a solution u on the rows is
    np.where(rows.index >= 0, u[rows.index], 0) on the input points. These are the matrices the
    eigenpairs(..., boundary_condition="dirichlet") solve, entry for entry (the same rows and
    columns removed from the same S).

    points: (N, 3) array or vtkPointSet; normals: optional (N, 3) normals. Settings: those of
    vtkLaplaceBeltramiOperator, e.g. operator_type="HeatKernel", number_of_neighbors=30.
    """
    import scipy.sparse  # noqa: F401  (before the filter runs: a missing SciPy fails at once)

    dirichlet = _is_dirichlet(boundary_condition)

    data = _input(points, normals)
    n = data.GetNumberOfPoints()
    # The probe array for the rows' index (see _rows_from_probe); seeded, so runs repeat.
    seeds = (1, 2, 3) if return_rows else (None,)
    for seed in seeds:
        run_on = data
        operator = vtkLaplaceBeltramiOperator()
        operator.ExportOperatorOn()
        operator.ComputeMeanCurvatureOff()
        # Smoothing changes only the pointwise Delta f, not S or A; on, the filter smooths even
        # when there is nothing to smooth, a third of its time at 20k points.
        operator.SmoothingOff()
        if seed is not None:
            run_on = data.NewInstance()
            run_on.ShallowCopy(data)
            _add_point_array(run_on, _PROBE, np.random.default_rng(seed).random(n))
            operator.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, _PROBE)
        output = _run("laplacian", operator, run_on, settings)
        point_ids = _field_array(output, "StiffnessPointIds")
        index = None
        if seed is not None:
            identity = len(point_ids) == n and np.array_equal(point_ids, np.arange(n))
            index = np.arange(n) if identity else _rows_from_probe(output, point_ids)
        if seed is None or index is not None:
            break
    else:
        raise LaplaceBeltramiError("could not tell the rows of %d input points apart" % n)
    S, A = _matrices(output)
    rows = Rows(point_ids, index) if return_rows else None
    if dirichlet:
        S, A, rows = _dirichlet_rows(output, S, A, rows)
    if return_rows:
        return S, A, rows
    return S, A


def _eigenvectors(output, count):
    """The (N, count) matrix of Eigenvector_000.. (Fortran order: each column one copy of its
    array; float32 when the arrays are, eigenvector_precision="float"); each array is dropped
    from the (private) output once copied, so that the arrays and the matrix are not both held
    in full."""
    pd = output.GetPointData()
    dtype = _point_array(output, "Eigenvector_000").dtype if count > 0 else np.float64
    vectors = np.empty((output.GetNumberOfPoints(), count), dtype=dtype, order="F")
    for j in range(count):
        name = "Eigenvector_%03d" % j
        vectors[:, j] = _point_array(output, name)
        pd.RemoveArray(name)
    return vectors


def eigenpairs(points, k, normals=None, return_areas=False, **settings):
    """The k smallest eigenpairs of the Laplace-Beltrami operator (vtkLaplaceBeltramiEigenvectors).

    Returns (values, vectors): values (k,) ascending, the eigenvalues of -Delta (one 0 per
    connected component); vectors (N, k), per input point as the filter's Eigenvector_000..
    arrays, A-orthonormal: vectors.T @ diag(areas) @ vectors = I with areas the per-point area
    elements (return_areas=True gives them as a third value). They solve S h = lambda A h for
    laplacian()'s S and A on the rows: vectors[rows.point_ids]. k above 500 is sliced as in the
    filter (pairs_per_slice). k larger than the points is reduced to them, with a warning.
    boundary_condition="dirichlet": vectors are 0 on the boundary points and solve the reduced
    laplacian(..., boundary_condition="dirichlet") on its rows; no zero eigenvalue on a
    component with a boundary (module docstring, Boundary conditions).

    eigenvector_precision="float" returns float32 vectors (each value of the double solve rounded
    once, half the memory; the values stay float64).

    points: (N, 3) array or vtkPointSet; normals: optional (N, 3) normals. Settings: those of
    vtkLaplaceBeltramiEigenvectors, e.g. eigensolver="Spectra", operator_type="HeatKernel".
    """
    data = _input(points, normals)
    eigen = vtkLaplaceBeltramiEigenvectors()
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= k <= eigen.GetNumberOfEigenpairsMaxValue():
        raise LaplaceBeltramiError("k must be an integer from 1 to %d, not %r"
                                   % (eigen.GetNumberOfEigenpairsMaxValue(), k))
    eigen.SetNumberOfEigenpairs(int(k))
    output = _run("eigenpairs", eigen, data, settings)
    values = _field_array(output, "Eigenvalues")
    areas = _point_array(output, "AreaElement")
    vectors = _eigenvectors(output, len(values))
    if return_areas:
        return values, vectors, areas
    return values, vectors


def signatures(points, normals=None, **settings):
    """Heat kernel, wave kernel and global point signatures (vtkLaplaceBeltramiSignatures).

    Returns Signatures(hks, wks, gps, times, energies, sigma): hks (N, number_of_times),
    wks (N, number_of_energies), gps (N, number_of_gps_components), and the times, energies and
    sigma used (field data HeatKernelTimes, WaveKernelEnergies, WaveKernelSigma).
    Settings: those of vtkLaplaceBeltramiSignatures, e.g. number_of_eigenpairs=100.
    """
    data = _input(points, normals)
    output = _run("signatures", vtkLaplaceBeltramiSignatures(), data, settings)
    return Signatures(_point_array(output, "HeatKernelSignature"), _point_array(output, "WaveKernelSignature"),
                      _point_array(output, "GlobalPointSignature"), _field_array(output, "HeatKernelTimes"),
                      _field_array(output, "WaveKernelEnergies"), float(_field_array(output, "WaveKernelSigma")[0]))


def _source_mask(sources, n):
    given = np.asarray(sources)
    if given.dtype == bool:
        if given.shape != (n,):
            raise LaplaceBeltramiError("a boolean sources mask must have shape (%d,), not %s" % (n, given.shape))
        mask = given
    else:
        if not np.issubdtype(given.dtype, np.integer):
            raise LaplaceBeltramiError("sources must be point indices or a boolean mask, not %s" % given.dtype)
        ids = given.ravel()
        if ids.size and (ids.min() < -n or ids.max() >= n):
            raise LaplaceBeltramiError("source indices must lie in [0, %d)" % n)
        mask = np.zeros(n, dtype=bool)
        mask[ids] = True
    if not mask.any():
        raise LaplaceBeltramiError("no source point given")
    return mask.astype(np.uint8)


def geodesic_distance(points, sources, normals=None, **settings):
    """Geodesic distance from the source points by the heat method
    (vtkLaplaceBeltramiGeodesicDistance).

    sources: point indices (ints) or a boolean (N,) mask. Returns distances (N,), 0 at the
    nearest source; meaningless on a component without a source.
    Settings: those of vtkLaplaceBeltramiGeodesicDistance, e.g. time_factor=1.
    """
    data = _input(points, normals)
    mask = _source_mask(sources, data.GetNumberOfPoints())
    if data is points:
        data = points.NewInstance()
        data.ShallowCopy(points)
    _add_point_array(data, "GeodesicSources", mask)
    geodesic = vtkLaplaceBeltramiGeodesicDistance()
    geodesic.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "GeodesicSources")
    output = _run("geodesic_distance", geodesic, data, settings)
    return _point_array(output, "GeodesicDistance")


def spectral_filter(points, normals=None, array=None, **settings):
    """Spectral filtering of the points (vtkLaplaceBeltramiSpectralFilter): low-pass (default),
    band gain or heat diffusion through the eigenbasis, or an implicit heat flow.

    array: optional (N,) or (N, c) values filtered alike. Returns the filtered points (N, 3), and
    the filtered array as well when one is given.
    Settings: those of vtkLaplaceBeltramiSpectralFilter, e.g. transfer="Heat", time=0.01,
    number_of_bases=100, method="Implicit".
    """
    data = _input(points, normals)
    spectral = vtkLaplaceBeltramiSpectralFilter()
    if array is not None:
        values = np.ascontiguousarray(array, dtype=np.float64)
        if values.ndim not in (1, 2) or values.shape[0] != data.GetNumberOfPoints():
            raise LaplaceBeltramiError("array must have one row per point, not shape %s" % (values.shape,))
        if data is points:
            data = points.NewInstance()
            data.ShallowCopy(points)
        _add_point_array(data, "Values", values)
        spectral.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "Values")
    output = _run("spectral_filter", spectral, data, settings)
    filtered = numpy_support.vtk_to_numpy(output.GetPoints().GetData())
    if array is not None:
        return filtered, _point_array(output, "Values_Filtered")
    return filtered


def correspondence(source_points, target_points, target_arrays=None, landmarks=None, **settings):
    """The target point corresponding to each source point (vtkLaplaceBeltramiCorrespondence):
    a functional map between the two eigenbases, refined by ZoomOut.

    source_points, target_points: (N, 3) arrays or vtkPointSets (a point set's Eigenvector_...,
    AreaElement and Eigenvalues are reused when present). target_arrays: {name: (N_t,) or
    (N_t, c) values} to carry to the source, or names of arrays of a target vtkPointSet.
    landmarks: optional (source id, target id) pairs, for symmetric shapes.
    Returns Correspondence(point_ids, positions, functional_map, transferred).
    Settings: those of vtkLaplaceBeltramiCorrespondence, e.g. number_of_bases_end=100.
    """
    corr = vtkLaplaceBeltramiCorrespondence()
    target = _input(target_points)
    names = []
    if isinstance(target_arrays, dict):
        if target is target_points:  # the caller's point set: a copy with point data of its own
            target = target_points.NewInstance()
            target.ShallowCopy(target_points)
        for name, values in target_arrays.items():
            values = np.ascontiguousarray(values)
            if values.ndim not in (1, 2) or values.shape[0] != target.GetNumberOfPoints():
                raise LaplaceBeltramiError("target array %r must have one row per target point (%d), "
                                           "not shape %s" % (name, target.GetNumberOfPoints(), values.shape))
            _add_point_array(target, name, values)
            names.append(name)
    elif target_arrays is not None:
        names = list(target_arrays)
    for name in names:
        corr.AddTransferArray(name)
    for pair in landmarks if landmarks is not None else ():
        source_id, target_id = (int(v) for v in pair)
        corr.AddLandmarkPair(source_id, target_id)
    corr.SetTargetData(target)
    output = _run("correspondence", corr, _input(source_points), settings)
    return Correspondence(_point_array(output, "CorrespondingPointId"), _point_array(output, "CorrespondencePosition"),
                          _field_array(output, "FunctionalMap"),
                          {name: _point_array(output, name + "_Transferred") for name in names})


def _document_settings():
    """Appends each function's settings and defaults to its docstring."""
    for name in _FUNCTIONS:
        function = globals()[name]
        pairs = ", ".join("%s=%r" % item for item in default_settings(name).items())
        text = "Settings and defaults (help(laplacebeltrami.%s) for their meaning): %s." % (
            _FUNCTIONS[name][0].__name__, pairs)
        function.__doc__ += "\n" + textwrap.fill(text, 96, initial_indent="    ",
                                                 subsequent_indent="    ") + "\n"


_document_settings()
