"""LaplaceBeltrami: Laplace-Beltrami operator and spectrum of raw point clouds, as VTK filters.

Classes:
  vtkLaplaceBeltramiNormals       PCA normals -> point array 'Normals'
  vtkLaplaceBeltramiAreaElements  anisotropic-Voronoi area elements -> 'AreaElement'
  vtkLaplaceBeltramiEigenvectors  eigenpairs of the heat-kernel operator -> 'Eigenvector_000', ...
                                  field data 'Eigenvalues'; a vtkTable on output port 1
  vtkLaplaceBeltramiSpectralFilter  low-pass, band gain or heat diffusion of the points through
                                  the eigenbasis (or an implicit heat flow) -> 'Displacement'
  vtkLaplaceBeltramiSignatures    'HeatKernelSignature', 'WaveKernelSignature',
                                  'GlobalPointSignature' (multi-component point arrays)
  vtkLaplaceBeltramiGeodesicDistance  heat-method distance from the points where the selected
                                  array is nonzero -> 'GeodesicDistance'

Works in pvpython and in a plain python3 that can import ParaView's vtkmodules.
"""
# The wrapped module imports the VTK modules it depends on (vtkmodules.vtkCommonCore, ...).
from .LaplaceBeltramiFilters import *  # noqa: F401,F403
