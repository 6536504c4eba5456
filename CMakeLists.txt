cmake_minimum_required(VERSION 3.16)
# C as well as C++: ParaView's FindHDF5 runs a C try_compile when find_package(ParaView) runs.
project(LaplaceBeltrami VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()
# A ParaView plugin must be a shared library; a static build gives a .a ParaView cannot load.
set(BUILD_SHARED_LIBS ON)

include(GNUInstallDirs)
include(CTest)

find_package(ParaView 5.11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spectra 1.0 REQUIRED CONFIG)
find_package(nanoflann REQUIRED CONFIG)
if (BUILD_TESTING)
  find_package(GTest REQUIRED)
endif ()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# Where the Python package goes in the build tree (the tests need it too).
set(LaplaceBeltrami_PYTHON_DESTINATION "lib/python3/dist-packages")

# The module's description is the top-level vtk.module, but VTK's module system builds a module
# from the folder holding its vtk.module, added as a subdirectory, and the source root cannot be
# added as its own subdirectory. Filters/vtk.module is therefore a relative symlink to
# ../vtk.module, and the scan is given that path.
#
# The parallel module (Filters/Parallel, LaplaceBeltrami::FiltersParallel): distributed runs under
# ParaView's MPI engine, with VTK's MPI modules; its distributed eigensolve and linear solves with
# PETSc/SLEPc (pkg-config SLEPc, Debian libslepc-real-dev) when found. Without it (the option off,
# or no MPI in VTK) the serial module builds and runs every input serially.
option(LaplaceBeltrami_ENABLE_MPI "Build the parallel module (MPI; PETSc/SLEPc when found)" ON)
set(LaplaceBeltrami_MPI OFF)
set(LaplaceBeltrami_PETSC OFF)
set(laplacebeltrami_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module")
set(laplacebeltrami_request LaplaceBeltrami::Filters)
if (LaplaceBeltrami_ENABLE_MPI AND TARGET VTK::FiltersParallelMPI AND TARGET VTK::ParallelMPI
    AND TARGET VTK::mpi)
  set(LaplaceBeltrami_MPI ON)
  list(APPEND laplacebeltrami_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Parallel/vtk.module")
  list(APPEND laplacebeltrami_request LaplaceBeltrami::FiltersParallel)
  find_package(PkgConfig QUIET)
  if (PkgConfig_FOUND)
    pkg_check_modules(SLEPC QUIET IMPORTED_TARGET SLEPc)
  endif ()
  if (SLEPC_FOUND)
    set(LaplaceBeltrami_PETSC ON)
  endif ()
endif ()
message(STATUS "LaplaceBeltrami: parallel module ${LaplaceBeltrami_MPI}, distributed solves (SLEPc ${SLEPC_VERSION}) ${LaplaceBeltrami_PETSC}")
set_property(GLOBAL PROPERTY LaplaceBeltrami_MPI "${LaplaceBeltrami_MPI}")
set_property(GLOBAL PROPERTY LaplaceBeltrami_SLEPC "${LaplaceBeltrami_PETSC}")
vtk_module_scan(
  MODULE_FILES ${laplacebeltrami_module_files}
  REQUEST_MODULES ${laplacebeltrami_request}
  PROVIDES_MODULES laplacebeltrami_modules
  ENABLE_TESTS "${BUILD_TESTING}")

# Installed (cmake --install build --prefix P): headers in P/include/LaplaceBeltrami, the library
# in P/lib, the CMake package in P/lib/cmake/LaplaceBeltrami (find_package(LaplaceBeltrami) with
# CMAKE_PREFIX_PATH=P), the Python package in P/lib/python3/dist-packages (PYTHONPATH; Debian's
# python3 searches it for the prefix /usr), the plugin in
# P/lib/paraview-plugins/LaplaceBeltrami with P/lib/paraview-plugins/LaplaceBeltrami.plugins.xml
# (PV_PLUGIN_PATH or PV_PLUGIN_CONFIG_FILE; README "Install"). RPATHs are relative, so the
# prefix can move.
# The filter-level fuzz target (Testing/Fuzz/lboFuzzFilters.cxx, libFuzzer): with this option the
# module and its core are compiled with AddressSanitizer, UndefinedBehaviorSanitizer and libFuzzer's
# coverage instrumentation, and linked against ParaView's uninstrumented VTK libraries. It needs
# clang (libFuzzer) and is meant for a build of its own, without MPI (.ci/run, build-fuzz-filters).
option(LaplaceBeltrami_ENABLE_FUZZING "Build the filter-level libFuzzer target (clang, ASan+UBSan)" OFF)
if (LaplaceBeltrami_ENABLE_FUZZING)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LaplaceBeltrami_ENABLE_FUZZING needs clang (libFuzzer); configure with "
      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif ()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()
set(LaplaceBeltrami_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/LaplaceBeltrami")
# The module headers' autoinit block (the serial module is IMPLEMENTABLE, the parallel one
# IMPLEMENTS it) needs VTK_MODULE_AUTOINIT from vtkAutoInit.h, which VTK's own build sets this way.
set_property(GLOBAL PROPERTY _vtk_module_autoinit_include "\"vtkAutoInit.h\"")
vtk_module_build(
  MODULES ${laplacebeltrami_modules}
  INSTALL_EXPORT LaplaceBeltramiTargets
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/LaplaceBeltrami"
  CMAKE_DESTINATION "${LaplaceBeltrami_CMAKE_DESTINATION}"
  TEST_DIRECTORY_NAME "../Testing")

# Python: the package `laplacebeltrami`, in build/lib/python3/dist-packages.
vtk_module_wrap_python(
  MODULES ${laplacebeltrami_modules}
  TARGET LaplaceBeltrami::Python
  PYTHON_PACKAGE laplacebeltrami
  MODULE_DESTINATION "${LaplaceBeltrami_PYTHON_DESTINATION}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
# The package's pure-Python files: __init__.py and the numpy/SciPy functions (numpy_api.py).
foreach (python_file IN ITEMS __init__.py numpy_api.py)
  configure_file("Filters/Python/${python_file}"
    "${CMAKE_BINARY_DIR}/${LaplaceBeltrami_PYTHON_DESTINATION}/laplacebeltrami/${python_file}" COPYONLY)
  install(FILES "Filters/Python/${python_file}"
    DESTINATION "${LaplaceBeltrami_PYTHON_DESTINATION}/laplacebeltrami" COMPONENT python)
endforeach ()

# ParaView plugin `LaplaceBeltrami`: build/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so
paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS laplacebeltrami_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
# The .plugins.xml file marks the plugin for Auto Load; ParaView reads it when PV_PLUGIN_CONFIG_FILE
# names it (build/lib/paraview-plugins/LaplaceBeltrami.plugins.xml in the build tree).
paraview_plugin_build(
  PLUGINS ${laplacebeltrami_plugins}
  AUTOLOAD ${laplacebeltrami_plugins}
  PLUGINS_FILE_NAME "LaplaceBeltrami.plugins.xml"
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "lib"
  LIBRARY_SUBDIRECTORY "paraview-plugins")

# find_package(LaplaceBeltrami) for C++ users: LaplaceBeltrami::Filters and where the plugin and
# the Python package are (LaplaceBeltramiConfig.cmake.in).
include(CMakePackageConfigHelpers)
configure_package_config_file(LaplaceBeltramiConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${LaplaceBeltrami_CMAKE_DESTINATION}/LaplaceBeltramiConfig.cmake"
  INSTALL_DESTINATION "${LaplaceBeltrami_CMAKE_DESTINATION}"
  PATH_VARS LaplaceBeltrami_PYTHON_DESTINATION)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${LaplaceBeltrami_CMAKE_DESTINATION}/LaplaceBeltramiConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
    "${CMAKE_BINARY_DIR}/${LaplaceBeltrami_CMAKE_DESTINATION}/LaplaceBeltramiConfig.cmake"
    "${CMAKE_BINARY_DIR}/${LaplaceBeltrami_CMAKE_DESTINATION}/LaplaceBeltramiConfigVersion.cmake"
  DESTINATION "${LaplaceBeltrami_CMAKE_DESTINATION}" COMPONENT development)

if (BUILD_TESTING)
  add_subdirectory(Examples)
endif ()

if (LaplaceBeltrami_ENABLE_FUZZING)
  add_executable(lboFuzzFilters Testing/Fuzz/lboFuzzFilters.cxx)
  target_link_libraries(lboFuzzFilters PRIVATE LaplaceBeltrami::Filters VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
  target_link_options(lboFuzzFilters PRIVATE -fsanitize=fuzzer)
  vtk_module_autoinit(TARGETS lboFuzzFilters MODULES LaplaceBeltrami::Filters)
endif ()
