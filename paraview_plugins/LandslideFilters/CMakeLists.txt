# The ParaView plugin over the filters module: the same compiled filters the solver uses.
paraview_add_plugin(LandslideFilters
  VERSION "${PROJECT_VERSION}"
  MODULES Landslide::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/filters/Landslide/vtk.module"
  SERVER_MANAGER_XML LandslideFilters.xml)
