add_subdirectory(Core)

set(classes
  vtkLaplaceBeltramiAreaElements
  vtkLaplaceBeltramiEigenvectors
  vtkLaplaceBeltramiNormals)

vtk_module_add_module(LaplaceBeltrami::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES vtkLaplaceBeltramiInternals)
vtk_module_link(LaplaceBeltrami::Filters PRIVATE LaplaceBeltramiCore)
