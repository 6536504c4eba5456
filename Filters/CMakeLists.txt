add_subdirectory(Core)

set(classes
  vtkLaplaceBeltramiAlgorithm
  vtkLaplaceBeltramiAreaElements
  vtkLaplaceBeltramiEigenvectors
  vtkLaplaceBeltramiGeodesicDistance
  vtkLaplaceBeltramiNormals
  vtkLaplaceBeltramiOperator
  vtkLaplaceBeltramiOperatorAlgorithm
  vtkLaplaceBeltramiReconstruction
  vtkLaplaceBeltramiSignatures
  vtkLaplaceBeltramiSkeleton
  vtkLaplaceBeltramiSpectralFilter)

vtk_module_add_module(LaplaceBeltrami::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES vtkLaplaceBeltramiInternals
  PRIVATE_HEADERS vtkLaplaceBeltramiSchedule.h)
vtk_module_link(LaplaceBeltrami::Filters PRIVATE LaplaceBeltramiCore)
