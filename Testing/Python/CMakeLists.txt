# Python tests: the wrapped classes in plain VTK Python (/usr/bin/python3 with ParaView's
# vtkmodules), and the plugin's proxies in pvpython.
find_program(LaplaceBeltrami_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
  DOC "A python3 that can import ParaView's vtkmodules and numpy")
find_program(LaplaceBeltrami_PVPYTHON NAMES pvpython DOC "ParaView's pvpython")
set(python_path "${CMAKE_BINARY_DIR}/${LaplaceBeltrami_PYTHON_DESTINATION}")
set(plugin_path "${CMAKE_BINARY_DIR}/lib/paraview-plugins/LaplaceBeltrami/LaplaceBeltrami.so")
set(work_dir "${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME Python.VTKPipeline
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestVTKPipeline.py")
# pvpython through ParaViewMessages.py: fails on any error or warning ParaView prints.
add_test(NAME Python.ParaViewPlugin
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewMessages.py" --
          "${LaplaceBeltrami_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewPlugin.py"
          "${plugin_path}" "${PROJECT_SOURCE_DIR}/Plugin/LaplaceBeltrami.xml" "${work_dir}"
          "${CMAKE_BINARY_DIR}/Plugin/paraview_help")
# The array selections of every proxy start at None, whatever filters and arrays exist (issue 29),
# and a chosen one survives a state file and a Python trace.
add_test(NAME Python.ParaViewSelections
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewMessages.py" --
          "${LaplaceBeltrami_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewSelections.py"
          "${plugin_path}" "${PROJECT_SOURCE_DIR}/Plugin/LaplaceBeltrami.xml" "${work_dir}/selections")
add_test(NAME Python.Shapes
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestShapes.py")
# The numpy/SciPy functions (Filters/Python/numpy_api.py) in both interpreters, each through
# ParaViewMessages.py: the functions must turn every VTK message into a Python exception or
# warning, so nothing may be printed.
add_test(NAME Python.NumpyAPI
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewMessages.py" --
          "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestNumpyAPI.py")
add_test(NAME Python.NumpyAPIPvpython
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewMessages.py" --
          "${LaplaceBeltrami_PVPYTHON}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestNumpyAPI.py")
add_test(NAME Python.NumpyBoundary
  COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/ParaViewMessages.py" --
          "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestNumpyBoundary.py")
set_tests_properties(Python.VTKPipeline Python.ParaViewPlugin Python.ParaViewSelections Python.Shapes
                     Python.NumpyAPI Python.NumpyAPIPvpython Python.NumpyBoundary PROPERTIES
  ENVIRONMENT "PYTHONPATH=${python_path}"
  LABELS "Python"
  TIMEOUT 300)

# The real ParaView GUI under Xvfb (a few seconds to start, about 10 s in all): label GUI, like the
# other tests that need Xvfb. The script kills the GUI after 240 s; ctest's TIMEOUT is above that.
find_program(LaplaceBeltrami_XVFB_RUN NAMES xvfb-run DOC "xvfb-run, for the rendering tests")
find_program(LaplaceBeltrami_PARAVIEW NAMES paraview DOC "ParaView's GUI executable")
if (LaplaceBeltrami_XVFB_RUN AND LaplaceBeltrami_PARAVIEW)
  # The input is the real dragon scan (.ci/fetch-scans), given to ParaView without its faces.
  add_test(NAME Python.ParaViewGUI
    COMMAND "${LaplaceBeltrami_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestParaViewGUI.py"
            "${plugin_path}" "${work_dir}/gui" "${PROJECT_SOURCE_DIR}/Testing/Data/scans/dragon_23k.ply"
            "${LaplaceBeltrami_PARAVIEW}")
  set_tests_properties(Python.ParaViewGUI PROPERTIES LABELS "GUI" TIMEOUT 300)
else ()
  message(WARNING "xvfb-run or paraview not found: the GUI test is not run.")
endif ()
