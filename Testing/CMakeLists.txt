# Added by vtk_module_build as the test directory of LaplaceBeltrami::Filters.
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Install)
add_subdirectory(Benchmark)
add_subdirectory(Report)
add_subdirectory(Scans)
