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
