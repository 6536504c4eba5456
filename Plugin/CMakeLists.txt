paraview_add_plugin(LaplaceBeltrami
  VERSION "${PROJECT_VERSION}"
  MODULES LaplaceBeltrami::Filters
  SERVER_MANAGER_XML LaplaceBeltrami.xml)
