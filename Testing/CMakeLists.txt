# Added by vtk_module_build as the test directory of LaplaceBeltrami::Filters.
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Install)
add_subdirectory(Benchmark)
add_subdirectory(Report)
add_subdirectory(Scans)
# The filters on clouds distributed over MPI ranks, when VTK's MPI modules are there.
get_property(lb_mpi GLOBAL PROPERTY LaplaceBeltrami_MPI)
if (lb_mpi)
  add_subdirectory(MPI)
endif ()
