# Examples, each run as a smoke test.
add_executable(LaplaceBeltramiSphere LaplaceBeltramiSphere.cxx)
target_link_libraries(LaplaceBeltramiSphere PRIVATE LaplaceBeltrami::Filters VTK::IOXML)
add_test(NAME Example.CxxSphere
  COMMAND LaplaceBeltramiSphere "${CMAKE_CURRENT_BINARY_DIR}/sphere_eigenvectors.vtp" 4000)

# The README demo (pvbatch under Xvfb): writes its .vtp files, a CSV and a PNG.
find_program(LaplaceBeltrami_XVFB_RUN NAMES xvfb-run DOC "xvfb-run, for the rendering tests")
find_program(LaplaceBeltrami_PVBATCH NAMES pvbatch DOC "ParaView's pvbatch")
if (LaplaceBeltrami_XVFB_RUN AND LaplaceBeltrami_PVBATCH)
  add_test(NAME Example.Demo
    COMMAND "${LaplaceBeltrami_XVFB_RUN}" -a "${LaplaceBeltrami_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/demo.py" --points 4000
            --plugin "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so"
            --output "${CMAKE_CURRENT_BINARY_DIR}/demo")
  set_tests_properties(Example.Demo PROPERTIES LABELS "GUI" TIMEOUT 300)
else ()
  message(WARNING "xvfb-run or pvbatch not found: the demo is not tested.")
endif ()
