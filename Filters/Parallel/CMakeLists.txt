# The parallel module: the partition filter vtkLaplaceBeltramiDistribute and the back-end that runs
# every filter on a cloud distributed over MPI ranks (vtkLaplaceBeltramiMPIDistribution, which
# replaces the serial vtkLaplaceBeltramiDistribution through VTK's object factory). The distributed
# eigensolve and linear solves come from the PETSc/SLEPc library of the core
# (Filters/Core/PETSc) when it was built; without it a distributed eigensolve is an error saying so.
vtk_object_factory_declare(
  BASE vtkLaplaceBeltramiDistribution
  OVERRIDE vtkLaplaceBeltramiMPIDistribution)
vtk_object_factory_configure(
  SOURCE_FILE factory_source
  HEADER_FILE factory_header
  EXPORT_MACRO LAPLACEBELTRAMIFILTERSPARALLEL_EXPORT)

# The distributed runs, by job: vtkLaplaceBeltramiCommunicator (the ranks deciding together,
# before each collective, whether all can go on), vtkLaplaceBeltramiPiece (a rank's piece with its ghosts, the
# ghost-width policy, and the private header the files below share), the row exchange, the agreed
# normals, vtkLaplaceBeltramiMPI (the runs' entry points and their common start), and the runs on
# the pieces' operator (the eigensolve; the heat method and the implicit heat flow).
vtk_module_add_module(LaplaceBeltrami::FiltersParallel
  CLASSES vtkLaplaceBeltramiDistribute
  PRIVATE_CLASSES
    vtkLaplaceBeltramiMPI
    vtkLaplaceBeltramiMPIDistribution
    vtkLaplaceBeltramiPiece
  SOURCES
    vtkLaplaceBeltramiAgreedNormals.cxx
    vtkLaplaceBeltramiCommunicator.cxx
    vtkLaplaceBeltramiGhostReach.cxx
    vtkLaplaceBeltramiMPIEigensolve.cxx
    vtkLaplaceBeltramiMPIHeat.cxx
    vtkLaplaceBeltramiRowExchange.cxx
    "${factory_source}"
  PRIVATE_HEADERS "${factory_header}" vtkLaplaceBeltramiCommunicator.h)
vtk_module_link(LaplaceBeltrami::FiltersParallel PRIVATE LaplaceBeltramiCore)
if (TARGET LaplaceBeltramiPETSc)
  vtk_module_definitions(LaplaceBeltrami::FiltersParallel PRIVATE LAPLACEBELTRAMI_HAVE_SLEPC=1)
  vtk_module_link(LaplaceBeltrami::FiltersParallel PRIVATE LaplaceBeltramiPETSc)
endif ()
