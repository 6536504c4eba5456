vtk_add_test_cxx(LaplaceBeltramiFiltersCxxTests tests
  NO_DATA NO_VALID NO_OUTPUT
  TestLaplaceBeltramiAreaElements.cxx
  TestLaplaceBeltramiBadInput.cxx
  TestLaplaceBeltramiBoundaryCondition.cxx
  TestLaplaceBeltramiCancel.cxx
  TestLaplaceBeltramiCompositeInput.cxx
  TestLaplaceBeltramiCorrespondence.cxx
  TestLaplaceBeltramiDeterminism.cxx
  TestLaplaceBeltramiEigenvectors.cxx
  TestLaplaceBeltramiHostileInput.cxx
  TestLaplaceBeltramiGeodesicDistance.cxx
  TestLaplaceBeltramiNormals.cxx
  TestLaplaceBeltramiOperator.cxx
  TestLaplaceBeltramiReconstruction.cxx
  TestLaplaceBeltramiRobustness.cxx
  TestLaplaceBeltramiSharedCloud.cxx
  TestLaplaceBeltramiSignatures.cxx
  TestLaplaceBeltramiSkeleton.cxx
  TestLaplaceBeltramiSpectralFilter.cxx)
vtk_test_cxx_executable(LaplaceBeltramiFiltersCxxTests tests)
# The determinism test runs the filters' SMP schedule (Filters/vtkLaplaceBeltramiSchedule.h, a
# private header on the core's types) directly, to check the thread counts it compares.
target_include_directories(LaplaceBeltramiFiltersCxxTests PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Filters/Core"
  "${PROJECT_SOURCE_DIR}/Testing/Core")
target_link_libraries(LaplaceBeltramiFiltersCxxTests PRIVATE Eigen3::Eigen)
