# Real scanned meshes (Testing/Data/scans, fetched by .ci/fetch-scans, not tracked by git): the
# cloud operator against each mesh's area, cotan spectrum and vertex normals, and the curve
# skeleton at its defaults on the bunny and the 23k dragon, the correspondence of two samplings of
# the 100k dragon. Label RealScans;
# each test is skipped, with a message, when its scan is absent.
add_executable(lboRealScanTests lboTestRealScans.cxx lboTestScanSkeleton.cxx
  lboTestScanCorrespondence.cxx)
target_include_directories(lboRealScanTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(lboRealScanTests PRIVATE
  LBO_SCAN_DIRECTORY="${PROJECT_SOURCE_DIR}/Testing/Data/scans")
target_link_libraries(lboRealScanTests PRIVATE LaplaceBeltramiCore GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(lboRealScanTests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS RealScans SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

# The same scans through the filters at every default (lboTestRealScanDefaults.cxx), whole and as
# random subsets of their vertices. Label RealScans.
add_executable(lboRealScanDefaultsTests lboTestRealScanDefaults.cxx)
target_include_directories(lboRealScanDefaultsTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_compile_definitions(lboRealScanDefaultsTests PRIVATE
  LBO_SCAN_DIRECTORY="${PROJECT_SOURCE_DIR}/Testing/Data/scans")
target_link_libraries(lboRealScanDefaultsTests PRIVATE LaplaceBeltramiCore LaplaceBeltrami::Filters
  VTK::CommonCore VTK::CommonDataModel GTest::gtest GTest::gtest_main)
gtest_discover_tests(lboRealScanDefaultsTests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS RealScans SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
