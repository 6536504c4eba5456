# The install as a user meets it: cmake --install into a temporary prefix, then the Python package,
# the ParaView plugin (Auto Load through its .plugins.xml, and PV_PLUGIN_PATH) and
# find_package(LaplaceBeltrami) in a separate C++ project, all from that prefix (TestInstall.py).
# About a minute (it configures a project with find_package(ParaView)); needs the whole build.
find_program(LaplaceBeltrami_INSTALL_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
  DOC "A python3 that can import ParaView's vtkmodules and numpy")
find_program(LaplaceBeltrami_INSTALL_PVPYTHON NAMES pvpython DOC "ParaView's pvpython")
add_test(NAME Install.PrefixUse
  COMMAND "${LaplaceBeltrami_INSTALL_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestInstall.py"
          "${CMAKE_BINARY_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/work" "${LaplaceBeltrami_INSTALL_PVPYTHON}")
set_tests_properties(Install.PrefixUse PROPERTIES LABELS "Install" TIMEOUT 600)
