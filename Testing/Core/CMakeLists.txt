# GoogleTest tests of the VTK-free core, with analytic ground truth.
add_executable(lboCoreTests
  lboTestApply.cxx
  lboTestBoundary.cxx
  lboTestCells.cxx
  lboTestCorrespondence.cxx
  lboTestEigensolver.cxx
  lboTestFiniteVolume.cxx
  lboTestGeodesic.cxx
  lboTestHeatKernel.cxx
  lboTestMerge.cxx
  lboTestNeighbors.cxx
  lboTestOrdering.cxx
  lboTestOrientation.cxx
  lboTestPlacement.cxx
  lboTestProperties.cxx
  lboTestRobustness.cxx
  lboTestSignatures.cxx
  lboTestSkeleton.cxx
  lboTestSpectral.cxx
  lboTestSphereSpectrum.cxx)
target_include_directories(lboCoreTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(lboCoreTests PRIVATE LaplaceBeltramiCore GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(lboCoreTests TEST_PREFIX "Core." DISCOVERY_TIMEOUT 60)
