add_subdirectory(Core)

set(classes
  vtkLaplaceBeltramiAlgorithm
  vtkLaplaceBeltramiAreaElements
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
set(private_classes
  vtkLaplaceBeltramiArrays
  vtkLaplaceBeltramiChecks
  vtkLaplaceBeltramiDistributed
  vtkLaplaceBeltramiGeometry
  vtkLaplaceBeltramiStages)

# Distributed runs (ParaView's MPI engine, Filters/vtkLaplaceBeltramiDistributed.h): with VTK's
# MPI modules (optional dependencies in vtk.module) the filters exchange ghost points and the
# partition filter vtkLaplaceBeltramiDistribute is built; with PETSc/SLEPc (pkg-config SLEPc,
# Debian libslepc-real-dev) also the distributed eigensolver. Without them the module builds and
# runs as in serial.
set(LaplaceBeltrami_MPI OFF)
if (TARGET VTK::FiltersParallelMPI AND TARGET VTK::ParallelMPI AND TARGET VTK::mpi)
  set(LaplaceBeltrami_MPI ON)
  list(APPEND classes vtkLaplaceBeltramiDistribute)
endif ()
set(LaplaceBeltrami_SLEPC OFF)
if (LaplaceBeltrami_MPI)
  find_package(PkgConfig QUIET)
  if (PkgConfig_FOUND)
    pkg_check_modules(SLEPC QUIET IMPORTED_TARGET SLEPc)
  endif ()
  if (SLEPC_FOUND)
    set(LaplaceBeltrami_SLEPC ON)
    list(APPEND private_classes vtkLaplaceBeltramiSlepc)
  endif ()
endif ()
message(STATUS "LaplaceBeltrami: distributed filters ${LaplaceBeltrami_MPI}, distributed eigensolver (SLEPc ${SLEPC_VERSION}) ${LaplaceBeltrami_SLEPC}")
set_property(GLOBAL PROPERTY LaplaceBeltrami_MPI "${LaplaceBeltrami_MPI}")
set_property(GLOBAL PROPERTY LaplaceBeltrami_SLEPC "${LaplaceBeltrami_SLEPC}")

vtk_module_add_module(LaplaceBeltrami::Filters
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  PRIVATE_HEADERS vtkLaplaceBeltramiRequest.h vtkLaplaceBeltramiSchedule.h)
vtk_module_link(LaplaceBeltrami::Filters PRIVATE LaplaceBeltramiCore)
if (LaplaceBeltrami_MPI)
  vtk_module_definitions(LaplaceBeltrami::Filters PRIVATE LAPLACEBELTRAMI_HAVE_MPI=1)
endif ()
if (LaplaceBeltrami_SLEPC)
  vtk_module_definitions(LaplaceBeltrami::Filters PRIVATE LAPLACEBELTRAMI_HAVE_SLEPC=1)
  vtk_module_link(LaplaceBeltrami::Filters PRIVATE PkgConfig::SLEPC)
endif ()
