# The benchmark (not a test): build/bin/lboBenchmark prints per-stage figures; with --pipeline it
# also times the chained VTK filters.
add_executable(lboBenchmark lboBenchmark.cxx)
target_include_directories(lboBenchmark PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Testing/Core")
target_link_libraries(lboBenchmark PRIVATE LaplaceBeltramiCore LaplaceBeltrami::Filters
  VTK::CommonCore VTK::CommonDataModel)

# build/bin/lboGeodesicAccuracy prints the heat method's error on generated clouds (not a test).
add_executable(lboGeodesicAccuracy lboGeodesicAccuracy.cxx)
target_include_directories(lboGeodesicAccuracy PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_link_libraries(lboGeodesicAccuracy PRIVATE LaplaceBeltramiCore)

# The correspondence of two 30k samplings of the 100k dragon, both eigenbases included
# (issue 28's time target): build/bin/lboCorrespondenceBenchmark.
add_executable(lboCorrespondenceBenchmark lboCorrespondenceBenchmark.cxx)
target_include_directories(lboCorrespondenceBenchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(lboCorrespondenceBenchmark PRIVATE
  LBO_SCAN_DIRECTORY="${PROJECT_SOURCE_DIR}/Testing/Data/scans")
target_link_libraries(lboCorrespondenceBenchmark PRIVATE LaplaceBeltramiCore LaplaceBeltrami::Filters
  VTK::CommonCore VTK::CommonDataModel)
