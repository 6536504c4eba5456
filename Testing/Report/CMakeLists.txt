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
