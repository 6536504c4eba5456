# The distributed factorization and solves on PETSc (lboSlepc.h), the ShiftedSolver of the core's
# eigensolve, heat method and heat flow: plain C++, MPI and PETSc, no VTK; a static,
# position-independent library for the parallel module.
add_library(LaplaceBeltramiPETSc STATIC lboSlepc.cxx)
set_target_properties(LaplaceBeltramiPETSc PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(LaplaceBeltramiPETSc PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(LaplaceBeltramiPETSc
  PUBLIC LaplaceBeltramiCore PkgConfig::SLEPC VTK::mpi)
