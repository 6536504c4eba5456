"""LaplaceBeltrami: the Laplace-Beltrami operator and spectrum of raw point clouds, as VTK filters.

Every filter takes any vtkDataSet whose points it can use (a cloud, a mesh, a grid) and gives a
vtkPolyData with all its points and point arrays (a mesh's surface cells with their cell data;
one vertex per point for a cloud) plus the arrays it adds; later filters reuse Normals,
AreaElement and Eigenvector_... when the input has them.

Classes:
  vtkLaplaceBeltramiNormals         unit normals by PCA (optional robust refinement), consistently
                                    oriented -> point array 'Normals' (the active normals)
  vtkLaplaceBeltramiAreaElements    area elements from anisotropic Voronoi cells (AVD; PBMH, BSW)
                                    -> 'AreaElement', 'BoundaryPoints'; field data 'AreaMethod'
  vtkLaplaceBeltramiEigenvectors    smallest eigenpairs of the operator (finite volume by default,
                                    or the heat kernel) -> 'Eigenvector_000', ...; field data
                                    'Eigenvalues'; a vtkTable (Index, Eigenvalue) on output port 1
  vtkLaplaceBeltramiOperator        Delta f of a selected point array -> '<name>_Laplacian', and
                                    'MeanCurvature', 'MeanCurvatureNormal'
  vtkLaplaceBeltramiReconstruction  the points rebuilt from the first eigenvectors ->
                                    'ReconstructionError', '<name>_Reconstruction'
  vtkLaplaceBeltramiSpectralFilter  low-pass, band gain or heat diffusion of the points through
                                    the eigenbasis (or an implicit heat flow) -> 'Displacement'
  vtkLaplaceBeltramiSignatures      heat kernel, wave kernel and global point signatures ->
                                    'HeatKernelSignature', 'WaveKernelSignature',
                                    'GlobalPointSignature' (multi-component point arrays)
  vtkLaplaceBeltramiCorrespondence  the target point of each source point (port 1 the target),
                                    by a functional map refined by ZoomOut ->
                                    'CorrespondingPointId', 'CorrespondencePosition',
                                    '<name>_Transferred'; field data 'FunctionalMap'
  vtkLaplaceBeltramiGeodesicDistance  heat-method distance from the points where the selected
                                    array is nonzero -> 'GeodesicDistance'
  vtkLaplaceBeltramiSkeleton        curve skeleton by Laplacian contraction -> 'ContractedPoints',
                                    'SkeletonNode'; the skeleton's lines on output port 1
  vtkLaplaceBeltramiDistribute      spreads a cloud over the MPI ranks (pvbatch, pvserver) ->
                                    'GlobalPointIds'; the filters then compute on the
                                    distributed cloud (README, Running in parallel)
Base classes (settings the filters share): vtkLaplaceBeltramiFilter (the request every filter
runs through, NumberOfNeighbors), vtkLaplaceBeltramiAlgorithm (cells),
vtkLaplaceBeltramiOperatorAlgorithm (operator type and heat-kernel settings),
vtkLaplaceBeltramiSpectralAlgorithm (the eigensolver's spectrum slicing, the shared eigenbasis).

numpy and SciPy (numpy_api.py; needs python3-numpy, and python3-scipy for laplacian): functions
that run one filter on an (N, 3) array (or a vtkPointSet) and return numpy arrays, bit for bit the
filter's results; settings as snake_case keywords (number_of_neighbors=30), filter errors as
LaplaceBeltramiError (a ValueError), warnings as LaplaceBeltramiWarning:
  normals(points)                   (N, 3) unit normals
  area_elements(points)             (N,) area elements (the mass A)
  laplacian(points)                 S, A: scipy.sparse csr stiffness (weak form, symmetric positive
                                    semi-definite, S 1 = 0) and dia mass; S h = lambda A h
  eigenpairs(points, k)             values (k,) ascending, vectors (N, k) with vectors.T A vectors = I
  signatures(points)                heat kernel, wave kernel and global point signatures
  geodesic_distance(points, sources)  heat-method distance from the source points
  spectral_filter(points)           the points low-pass filtered (or band gain, heat diffusion)
  correspondence(source, target)    the target point of each source point, arrays carried over
  default_settings(function)        a function's keywords and their defaults
libigl's cotmatrix is L = -S (massmatrix A); robust-laplacian's (L, M) is (S, A).

Works in pvpython and in a plain python3 that can import ParaView's vtkmodules (Debian's
/usr/bin/python3), with this package's folder on PYTHONPATH: build/lib/python3/dist-packages in
the build tree, <prefix>/lib/python3/dist-packages when installed. Each class's help() tells its
settings, defaults and ranges.
"""
# The wrapped module imports the VTK modules it depends on (vtkmodules.vtkCommonCore, ...).
from .LaplaceBeltramiFilters import *  # noqa: F401,F403

# The parallel module (vtkLaplaceBeltramiDistribute, and the back-end that runs the filters on a
# cloud distributed over MPI ranks), in builds with MPI: importing it registers the back-end.
try:
    from .LaplaceBeltramiFiltersParallel import *  # noqa: F401,F403
except ImportError:
    pass

try:
    import numpy  # noqa: F401
except ImportError:  # the VTK classes work without numpy; the functions below need it
    pass
else:
    from .numpy_api import (  # noqa: F401
        Correspondence, LaplaceBeltramiError, LaplaceBeltramiWarning, Rows, Signatures, area_elements,
        correspondence, default_settings, eigenpairs, geodesic_distance, laplacian, normals,
        signatures, spectral_filter)
    del numpy
