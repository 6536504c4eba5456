# The VTK-free numerical core: plain C++17, Eigen, Spectra and nanoflann (header-only).
# A static, position-independent library linked privately into the VTK module and used directly
# by the core tests.
add_library(LaplaceBeltramiCore STATIC
  lboApply.cxx
  lboBoundary.cxx
  lboCells.cxx
  lboCholmod.cxx
  lboCloud.cxx
  lboCorrespondence.cxx
  lboBlockEigensolver.cxx
  lboEigensolver.cxx
  lboFiniteVolume.cxx
  lboGeodesic.cxx
  lboHeatKernel.cxx
  lboMemory.cxx
  lboDimension.cxx
  lboMerge.cxx
  lboNeighbors.cxx
  lboNormals.cxx
  lboOrientation.cxx
  lboOrdering.cxx
  lboPlacement.cxx
  lboShiftInvert.cxx
  lboSignatures.cxx
  lboSkeleton.cxx
  lboSolve.cxx
  lboSparse.cxx
  lboSpectral.cxx)
set_target_properties(LaplaceBeltramiCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(LaplaceBeltramiCore PUBLIC cxx_std_17)
target_include_directories(LaplaceBeltramiCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(LaplaceBeltramiCore
  PUBLIC Eigen3::Eigen
  PRIVATE Spectra::Spectra nanoflann::nanoflann)

# CHOLMOD (SuiteSparse) factorizes the shifted operator several times faster than Eigen's
# SimplicialLDLT on surface-like graphs; without it the core falls back to SimplicialLDLT.
find_path(LaplaceBeltrami_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(LaplaceBeltrami_CHOLMOD_LIBRARY cholmod)
# SuiteSparse's allocator hooks (lboCholmod.cxx puts CHOLMOD's large arrays on huge pages).
find_library(LaplaceBeltrami_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
option(LaplaceBeltrami_USE_CHOLMOD "Factorize with CHOLMOD (SuiteSparse) when it is found" ON)
if (LaplaceBeltrami_USE_CHOLMOD AND LaplaceBeltrami_CHOLMOD_INCLUDE_DIR AND LaplaceBeltrami_CHOLMOD_LIBRARY)
  target_compile_definitions(LaplaceBeltramiCore PRIVATE LBO_HAVE_CHOLMOD)
  target_include_directories(LaplaceBeltramiCore PRIVATE "${LaplaceBeltrami_CHOLMOD_INCLUDE_DIR}")
  target_link_libraries(LaplaceBeltramiCore PRIVATE "${LaplaceBeltrami_CHOLMOD_LIBRARY}")
  if (LaplaceBeltrami_SUITESPARSECONFIG_LIBRARY)
    target_compile_definitions(LaplaceBeltramiCore PRIVATE LBO_HAVE_SUITESPARSE_CONFIG)
    target_link_libraries(LaplaceBeltramiCore PRIVATE "${LaplaceBeltrami_SUITESPARSECONFIG_LIBRARY}")
  endif ()
  message(STATUS "LaplaceBeltrami: factorizing with CHOLMOD (${LaplaceBeltrami_CHOLMOD_LIBRARY})")
else ()
  message(STATUS "LaplaceBeltrami: CHOLMOD not used; factorizing with Eigen's SimplicialLDLT")
endif ()

# An optimized BLAS (OpenBLAS) for the dense products of the block eigensolver's
# orthogonalization and restarts: it chooses the CPU's vector unit at run time, where Eigen's
# kernels are compiled for the baseline SSE2. Without it Eigen's products are used.
find_library(LaplaceBeltrami_BLAS_LIBRARY NAMES openblas)
option(LaplaceBeltrami_USE_BLAS "Use OpenBLAS for the block eigensolver's dense products" ON)
if (LaplaceBeltrami_USE_BLAS AND LaplaceBeltrami_BLAS_LIBRARY)
  target_compile_definitions(LaplaceBeltramiCore PRIVATE LBO_HAVE_BLAS)
  target_link_libraries(LaplaceBeltramiCore PRIVATE "${LaplaceBeltrami_BLAS_LIBRARY}")
  message(STATUS "LaplaceBeltrami: dense products with ${LaplaceBeltrami_BLAS_LIBRARY}")
endif ()

# The distributed solves on PETSc/SLEPc, for the parallel module (LaplaceBeltrami_PETSC, set by
# the top-level CMakeLists.txt when the parallel module is built and pkg-config finds SLEPc).
if (LaplaceBeltrami_PETSC)
  add_subdirectory(PETSc)
endif ()
