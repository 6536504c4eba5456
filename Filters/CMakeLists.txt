add_subdirectory(Core)

set(classes
  vtkLaplaceBeltramiAlgorithm
  vtkLaplaceBeltramiAreaElements
  vtkLaplaceBeltramiCorrespondence
  vtkLaplaceBeltramiEigenvectors
  vtkLaplaceBeltramiFilter
  vtkLaplaceBeltramiGeodesicDistance
  vtkLaplaceBeltramiNormals
  vtkLaplaceBeltramiOperator
  vtkLaplaceBeltramiOperatorAlgorithm
  vtkLaplaceBeltramiReconstruction
  vtkLaplaceBeltramiSignatures
  vtkLaplaceBeltramiSkeleton
  vtkLaplaceBeltramiSpectralAlgorithm
  vtkLaplaceBeltramiSpectralFilter)
# The shared glue, by job, and the serial back-end of distributed runs, which the parallel module
# (Filters/Parallel) replaces through the object factory.
set(private_classes
  vtkLaplaceBeltramiArrays
  vtkLaplaceBeltramiChecks
  vtkLaplaceBeltramiDistribution
  vtkLaplaceBeltramiGeometry
  vtkLaplaceBeltramiSharedCloud
  vtkLaplaceBeltramiStages)

vtk_module_add_module(LaplaceBeltrami::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS vtkLaplaceBeltramiRequest.h vtkLaplaceBeltramiSchedule.h)
vtk_module_link(LaplaceBeltrami::Filters PRIVATE LaplaceBeltramiCore)
