# The proxies: LaplaceBeltrami.xml with its shared base proxies expanded into the filters
# (FlattenProxies.py), so that the generated help pages list every property of a filter and no
# base proxy. Regenerated when either file changes (they are configure dependencies).
find_program(LaplaceBeltrami_XML_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
  DOC "A python3 to expand the plugin's base proxies")
set(flat_xml "${CMAKE_CURRENT_BINARY_DIR}/LaplaceBeltrami.xml")
execute_process(
  COMMAND "${LaplaceBeltrami_XML_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/FlattenProxies.py"
          "${CMAKE_CURRENT_SOURCE_DIR}/LaplaceBeltrami.xml" "${flat_xml}"
  RESULT_VARIABLE flatten_result
  OUTPUT_VARIABLE flatten_output)
if (NOT flatten_result EQUAL 0)
  message(FATAL_ERROR "FlattenProxies.py failed on Plugin/LaplaceBeltrami.xml: ${flatten_result}")
endif ()
# ParaView 5.11's help rule depends on the list of XML files, not on their contents: drop its
# output when the proxies changed, so that the help pages are regenerated.
if (flatten_output MATCHES "changed")
  file(REMOVE "${CMAKE_CURRENT_BINARY_DIR}/paraview_help/LaplaceBeltrami_doc.xslt")
endif ()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/LaplaceBeltrami.xml" "${CMAKE_CURRENT_SOURCE_DIR}/FlattenProxies.py")

# The parallel module and its partition filter's proxy, when the parallel module is built.
set(plugin_modules LaplaceBeltrami::Filters)
set(plugin_xml "${flat_xml}" "${CMAKE_CURRENT_SOURCE_DIR}/LaplaceBeltramiRepresentations.xml")
if (TARGET LaplaceBeltrami::FiltersParallel)
  list(APPEND plugin_modules LaplaceBeltrami::FiltersParallel)
  list(APPEND plugin_xml "${CMAKE_CURRENT_SOURCE_DIR}/LaplaceBeltramiParallel.xml")
endif ()

paraview_add_plugin(LaplaceBeltrami
  VERSION "${PROJECT_VERSION}"
  MODULES ${plugin_modules}
  SERVER_MANAGER_XML ${plugin_xml}
  # Centred diverging colour maps for the eigenvector arrays (LaplaceBeltramiColorMaps.h), and how
  # outputs are first shown: clouds, colouring, camera, spectrum series (LaplaceBeltramiDisplay.h).
  SOURCES LaplaceBeltramiColorMaps.cxx LaplaceBeltramiColorMaps.h
          LaplaceBeltramiDisplay.cxx LaplaceBeltramiDisplay.h
  # Icons of the filters in the menus and the pipeline browser (Icons/*.svg).
  UI_RESOURCES LaplaceBeltrami.qrc
  INITIALIZERS LaplaceBeltramiColorMapsInitialize LaplaceBeltramiDisplayInitialize
  EXTRA_INCLUDES LaplaceBeltramiColorMaps.h LaplaceBeltramiDisplay.h)
target_link_libraries(LaplaceBeltrami
  PRIVATE
    ParaView::RemotingServerManager
    ParaView::RemotingViews
    VTK::CommonDataModel)
