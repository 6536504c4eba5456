# The accuracy report (not a test): `cmake --build build --target report` writes build/report/.
add_executable(lboReport lboReport.cxx)
target_include_directories(lboReport PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(lboReport PRIVATE LBO_SCAN_DIRECTORY="${PROJECT_SOURCE_DIR}/Testing/Data/scans")
target_link_libraries(lboReport PRIVATE LaplaceBeltramiCore)
add_custom_target(report
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/report.py"
          "$<TARGET_FILE:lboReport>" "${CMAKE_BINARY_DIR}/report"
  DEPENDS lboReport
  COMMENT "Writing the accuracy report to ${CMAKE_BINARY_DIR}/report"
  USES_TERMINAL)
# The placements side by side (not a test): build/bin/lboPlacementReport prints every
# AreaMethod on spheres, noisy spheres, folds, rim cones and the scans, and the cells' cost.
add_executable(lboPlacementReport lboPlacementReport.cxx)
target_include_directories(lboPlacementReport PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(lboPlacementReport PRIVATE
  LBO_SCAN_DIRECTORY="${PROJECT_SOURCE_DIR}/Testing/Data/scans")
target_link_libraries(lboPlacementReport PRIVATE LaplaceBeltramiCore)
# The boundary conditions' accuracy (not a test): build/bin/lboBoundaryReport [n ...] prints the
# first ten Dirichlet and Neumann eigenvalues of the unit disk and hemisphere, both operators.
add_executable(lboBoundaryReport lboBoundaryReport.cxx)
target_include_directories(lboBoundaryReport PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_link_libraries(lboBoundaryReport PRIVATE LaplaceBeltramiCore)
