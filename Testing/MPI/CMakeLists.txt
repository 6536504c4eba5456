# The filters under MPI (label MPI): TestLaplaceBeltramiMPI on 1, 2 and 3 ranks, compared with
# the serial run on every rank. mpiexec as root needs OpenMPI's two ALLOW_RUN_AS_ROOT variables;
# --oversubscribe runs 3 ranks on 2 cores, and mpi_yield_when_idle keeps waiting ranks from
# spinning; one OpenBLAS and one OpenMP thread (SuperLU_dist, MUMPS) per rank.
find_program(LaplaceBeltrami_MPIEXEC NAMES mpiexec mpirun DOC "mpiexec for the MPI tests")
# The checks and main in TestLaplaceBeltramiMPI.cxx; the clouds and the filters' runs, and the
# differences and bounds, in the two others (declared in TestLaplaceBeltramiMPI.h).
add_executable(TestLaplaceBeltramiMPI TestLaplaceBeltramiMPI.cxx TestLaplaceBeltramiMPIClouds.cxx
  TestLaplaceBeltramiMPICompare.cxx TestLaplaceBeltramiMPI.h)
target_link_libraries(TestLaplaceBeltramiMPI PRIVATE LaplaceBeltrami::Filters
  LaplaceBeltrami::FiltersParallel VTK::ParallelMPI
  VTK::ParallelCore VTK::CommonDataModel VTK::mpi)
# Strong scaling (prints figures, not a test): README, "Running in parallel".
add_executable(BenchmarkLaplaceBeltramiMPI BenchmarkLaplaceBeltramiMPI.cxx)
target_link_libraries(BenchmarkLaplaceBeltramiMPI PRIVATE LaplaceBeltrami::Filters
  LaplaceBeltrami::FiltersParallel
  VTK::ParallelMPI VTK::ParallelCore VTK::CommonDataModel VTK::mpi)
get_property(lb_slepc GLOBAL PROPERTY LaplaceBeltrami_SLEPC)
if (lb_slepc)
  target_compile_definitions(TestLaplaceBeltramiMPI PRIVATE LAPLACEBELTRAMI_HAVE_SLEPC=1)
endif ()
set(lb_mpi_environment
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1)
# MPI.<name>.<ranks>: the executable `target` under mpiexec on each number of ranks given.
function (lb_add_mpi_tests name target)
  foreach (ranks IN LISTS ARGN)
    add_test(NAME MPI.${name}.${ranks}
      COMMAND "${LaplaceBeltrami_MPIEXEC}" --oversubscribe --mca mpi_yield_when_idle 1
              -n ${ranks} "$<TARGET_FILE:${target}>")
    set_tests_properties(MPI.${name}.${ranks} PROPERTIES
      LABELS MPI TIMEOUT 300 ENVIRONMENT "${lb_mpi_environment}")
  endforeach ()
endfunction ()
if (LaplaceBeltrami_MPIEXEC)
  lb_add_mpi_tests(Filters TestLaplaceBeltramiMPI 1 2 3)
endif ()

# Ghost reach per region (TestLaplaceBeltramiMPIGhosts.cxx): a 200 000-point sphere with 10 far
# stray points on 4 ranks; every rank's ghost count within 2 % of the sphere's alone, the
# Operator's arrays equal to serial.
add_executable(TestLaplaceBeltramiMPIGhosts TestLaplaceBeltramiMPIGhosts.cxx)
target_link_libraries(TestLaplaceBeltramiMPIGhosts PRIVATE LaplaceBeltrami::Filters
  LaplaceBeltrami::FiltersParallel VTK::ParallelMPI VTK::ParallelCore VTK::CommonDataModel
  VTK::mpi)
# vtkLaplaceBeltramiMPIDistribution.h (the ghost count) includes the core's headers.
target_include_directories(TestLaplaceBeltramiMPIGhosts PRIVATE
  $<TARGET_PROPERTY:LaplaceBeltramiCore,INTERFACE_INCLUDE_DIRECTORIES>)
# About a minute on 2 loaded cores (4 ranks, a serial run of the 200 000 points): label Long, so
# that CI's second pass (the STDThread back-end) skips it.
if (LaplaceBeltrami_MPIEXEC)
  lb_add_mpi_tests(Ghosts TestLaplaceBeltramiMPIGhosts 4)
  set_tests_properties(MPI.Ghosts.4 PROPERTIES LABELS "MPI;Long")
endif ()

# Every rank ends together (TestLaplaceBeltramiMPIFaults.cxx): a fault on one rank, injected at
# each stage through the parallel module's test-only hook or real, ends the request on every rank
# with one error from rank 0. The TIMEOUT is what catches a hang.
add_executable(TestLaplaceBeltramiMPIFaults TestLaplaceBeltramiMPIFaults.cxx)
target_link_libraries(TestLaplaceBeltramiMPIFaults PRIVATE LaplaceBeltrami::Filters
  LaplaceBeltrami::FiltersParallel VTK::ParallelMPI VTK::ParallelCore VTK::CommonDataModel
  VTK::CommonSystem VTK::mpi)
if (LaplaceBeltrami_MPIEXEC AND lb_slepc)
  lb_add_mpi_tests(Faults TestLaplaceBeltramiMPIFaults 2 3)
endif ()

# pvbatch under mpiexec with the plugin loaded on every rank (TestPvbatchMPI.py).
find_program(LaplaceBeltrami_PVBATCH NAMES pvbatch DOC "ParaView's pvbatch")
if (LaplaceBeltrami_MPIEXEC AND LaplaceBeltrami_PVBATCH AND lb_slepc)
  add_test(NAME MPI.Pvbatch.2
    COMMAND "${LaplaceBeltrami_MPIEXEC}" --oversubscribe --mca mpi_yield_when_idle 1 -n 2
            "${LaplaceBeltrami_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPvbatchMPI.py"
            "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so"
            "${CMAKE_CURRENT_BINARY_DIR}/pvbatch")
  # The package laplacebeltrami on the path: the script asks a filter for its back-end.
  set_tests_properties(MPI.Pvbatch.2 PROPERTIES
    LABELS MPI TIMEOUT 300 ENVIRONMENT
    "${lb_mpi_environment};PYTHONPATH=${CMAKE_BINARY_DIR}/${LaplaceBeltrami_PYTHON_DESTINATION}")
endif ()

# A pvserver on 2 ranks with a pvpython client: TestPvserverMPI.py starts the server on a free
# port, runs the session checks of lbo_mpi_session.py (shared with TestPvbatchMPI.py) through the
# connection, and ends the server in any case (its own watchdog fires before this timeout).
find_program(LaplaceBeltrami_PVSERVER NAMES pvserver DOC "ParaView's pvserver")
find_program(LaplaceBeltrami_PVPYTHON NAMES pvpython DOC "ParaView's pvpython")
if (LaplaceBeltrami_MPIEXEC AND LaplaceBeltrami_PVSERVER AND LaplaceBeltrami_PVPYTHON AND lb_slepc)
  add_test(NAME MPI.Pvserver.2
    COMMAND "${LaplaceBeltrami_PVPYTHON}" --force-offscreen-rendering
            "${CMAKE_CURRENT_SOURCE_DIR}/TestPvserverMPI.py" "${LaplaceBeltrami_MPIEXEC}" 2
            "${LaplaceBeltrami_PVSERVER}"
            "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so"
            "${CMAKE_CURRENT_BINARY_DIR}/pvserver" --oversubscribe --mca mpi_yield_when_idle 1)
  set_tests_properties(MPI.Pvserver.2 PROPERTIES
    LABELS MPI TIMEOUT 300 ENVIRONMENT "${lb_mpi_environment}")
endif ()
