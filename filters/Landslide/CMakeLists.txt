set(classes
  vtkLandslideDepositFront
  vtkLandslideDepositGeometry
  vtkLandslidePlasticStrainField
  vtkLandslideRunout
  vtkLandslideSlipSurface)
set(private_sources
  LandslideParticleCloud.cxx)
set(private_headers
  LandslideParticleCloud.h)
vtk_module_add_module(Landslide::Filters
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
# The slip-surface and cloud arithmetic is core's (no VTK); the filters wrap it.
vtk_module_link(Landslide::Filters PRIVATE Landslide::core)
