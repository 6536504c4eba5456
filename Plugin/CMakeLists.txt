paraview_add_plugin(LaplaceBeltrami
  VERSION "${PROJECT_VERSION}"
  MODULES LaplaceBeltrami::Filters
  SERVER_MANAGER_XML LaplaceBeltrami.xml
  # Centred diverging colour maps for the eigenvector arrays (see LaplaceBeltramiColorMaps.h).
  SOURCES LaplaceBeltramiColorMaps.cxx LaplaceBeltramiColorMaps.h
  INITIALIZERS LaplaceBeltramiColorMapsInitialize
  EXTRA_INCLUDES LaplaceBeltramiColorMaps.h)
target_link_libraries(LaplaceBeltrami
  PRIVATE
    ParaView::RemotingServerManager
    ParaView::RemotingViews)
