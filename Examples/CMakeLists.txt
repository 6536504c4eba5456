# Examples, each run as a smoke test on a small generated cloud.
add_executable(LaplaceBeltramiSphere LaplaceBeltramiSphere.cxx)
target_link_libraries(LaplaceBeltramiSphere PRIVATE LaplaceBeltrami::Filters VTK::IOXML)
add_test(NAME Example.CxxSphere
  COMMAND LaplaceBeltramiSphere "${CMAKE_CURRENT_BINARY_DIR}/sphere_eigenvectors.vtp" 4000)

# Spectral computations in plain VTK Python (/usr/bin/python3, no ParaView server manager).
add_test(NAME Example.SpectralVTK
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/spectral_vtk.py"
          --points 3000 --eigenpairs 30 --output "${CMAKE_CURRENT_BINARY_DIR}/eight_spectral.vtp")
# A Poisson solve and a heat diffusion with SciPy on laplacebeltrami.laplacian's S and A.
add_test(NAME Example.NumpySciPy
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/numpy_scipy.py" --points 3000)
set_tests_properties(Example.SpectralVTK Example.NumpySciPy PROPERTIES
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${LaplaceBeltrami_PYTHON_DESTINATION}"
  TIMEOUT 300)

# The README demo (pvbatch under Xvfb): writes its .vtp files, a CSV and a PNG. Each rendering
# test runs through Testing/xvfb-run-retry, which starts its display search at the test's own
# number and repeats a run only when Xvfb failed to come up.
find_program(LaplaceBeltrami_XVFB_RUN NAMES xvfb-run DOC "xvfb-run, for the rendering tests")
find_program(LaplaceBeltrami_PVBATCH NAMES pvbatch DOC "ParaView's pvbatch")
if (LaplaceBeltrami_XVFB_RUN AND LaplaceBeltrami_PVBATCH)
  add_test(NAME Example.Demo
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-retry" 111 "${LaplaceBeltrami_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/demo.py" --points 4000
            --plugin "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so"
            --output "${CMAKE_CURRENT_BINARY_DIR}/demo")
  # A pvbatch pipeline on a PLY file it writes: screenshots of eigenvectors and the spectrum chart.
  add_test(NAME Example.PipelinePvbatch
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-retry" 121 "${LaplaceBeltrami_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/pipeline_pvbatch.py" --points 3000
            --plugin "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so"
            --output "${CMAKE_CURRENT_BINARY_DIR}/pipeline")
  # The gallery's PNGs, on small clouds.
  add_test(NAME Example.Gallery
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-retry" 131 "${LaplaceBeltrami_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/gallery.py" "${CMAKE_CURRENT_BINARY_DIR}/gallery"
            --points 1500 --grid 31
            --plugin "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so")
  # The applications (spectral filter, geodesic distance, signatures) on the small real scans of
  # .ci/fetch-scans.
  add_test(NAME Example.Applications
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-retry" 141 "${LaplaceBeltrami_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/applications.py" "${CMAKE_CURRENT_BINARY_DIR}/applications"
            --dragon "${PROJECT_SOURCE_DIR}/Testing/Data/scans/dragon_5k.ply"
            --bunny "${PROJECT_SOURCE_DIR}/Testing/Data/scans/bunny_1k8.ply"
            --plugin "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so")
  # The paper's Fig. 13 on the 23k-point dragon with 100 and 300 bases in slices of 100 (the
  # smaller variant: the full run, 1500 pairs of the 437k-point scan, is in README, Speed).
  add_test(NAME Example.Fig13Small
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-retry" 151 "${LaplaceBeltrami_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/fig13.py" "${CMAKE_CURRENT_BINARY_DIR}/fig13"
            --scan "${PROJECT_SOURCE_DIR}/Testing/Data/scans/dragon_23k.ply"
            --bases 100,300 --pairs-per-slice 100
            --plugin "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so")
  # Two samplings of the 23k dragon put in correspondence, a field carried across (the gallery
  # picture is of two 30k samplings of the 100k scan).
  add_test(NAME Example.Correspondence
    COMMAND "${PROJECT_SOURCE_DIR}/Testing/xvfb-run-retry" 161 "${LaplaceBeltrami_PVBATCH}"
            "${CMAKE_CURRENT_SOURCE_DIR}/correspondence.py" "${CMAKE_CURRENT_BINARY_DIR}/correspondence"
            --scan "${PROJECT_SOURCE_DIR}/Testing/Data/scans/dragon_23k.ply" --points 5000
            --plugin "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so")
  set_tests_properties(Example.Demo Example.PipelinePvbatch Example.Gallery Example.Applications
    Example.Correspondence PROPERTIES
    LABELS "GUI" TIMEOUT 300)
  set_tests_properties(Example.Fig13Small PROPERTIES LABELS "GUI;Fig13Small" TIMEOUT 600)
else ()
  message(WARNING "xvfb-run or pvbatch not found: the demo is not tested.")
endif ()
