# The VTK-free numerical core: plain C++17, Eigen, Spectra and nanoflann (header-only).
# A static, position-independent library linked privately into the VTK module and used directly
# by the core tests.
add_library(LaplaceBeltramiCore STATIC
  lboCells.cxx
  lboCloud.cxx
  lboEigensolver.cxx
  lboFiniteVolume.cxx
  lboHeatKernel.cxx
  lboNeighbors.cxx
  lboNormals.cxx
  lboSparse.cxx)
set_target_properties(LaplaceBeltramiCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(LaplaceBeltramiCore PUBLIC cxx_std_17)
target_include_directories(LaplaceBeltramiCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(LaplaceBeltramiCore
  PUBLIC Eigen3::Eigen
  PRIVATE Spectra::Spectra nanoflann::nanoflann)
