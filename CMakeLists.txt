cmake_minimum_required(VERSION 3.20)
# C is enabled because ParaView's FindHDF5 runs a C try_compile.
project(Landslide VERSION 0.1.0 DESCRIPTION "SPH-DEM landslide simulation" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON CACHE BOOL "Shared libraries (a ParaView plugin must be loadable)")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(LANDSLIDE_WITH_PARAVIEW "Use ParaView's VTK and build the ParaView plugin when ParaView is installed" ON)
option(LANDSLIDE_BUILD_TESTS "Build the test suite" ON)
option(LANDSLIDE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Which sanitizers LANDSLIDE_SANITIZE builds with. Both at once is the default; one at a time runs the
# heavy tests in a fraction of the combined time (measured: each alone 7-10x Release, both in one ~49x).
set(LANDSLIDE_SANITIZERS "address;undefined" CACHE STRING
    "Sanitizers for LANDSLIDE_SANITIZE=ON: address, undefined, or both (address;undefined)")
if(LANDSLIDE_SANITIZE)
  foreach(sanitizer IN LISTS LANDSLIDE_SANITIZERS)
    if(NOT sanitizer MATCHES "^(address|undefined)$")
      message(FATAL_ERROR "LANDSLIDE_SANITIZERS: '${sanitizer}' is not one of address, undefined")
    endif()
  endforeach()
  list(JOIN LANDSLIDE_SANITIZERS "," sanitize_list)
  add_compile_options(-fsanitize=${sanitize_list} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${sanitize_list})
endif()

# The host's own instruction set (AVX-512, FMA on this project's machines): the SPH column collapse in
# SPHinXsys's configuration ran 10-15% faster (bench/README.md, 2026-12-19). Off by default: such a binary
# runs only on CPUs like the one that built it, and FMA rounds differently, so its outputs are not
# bitwise those of the reference runs. Global, since Eigen's alignment of fixed-size types follows the
# instruction set and must agree between every library that passes them.
option(LANDSLIDE_NATIVE_ARCH "Compile for the building machine's CPU (-march=native)" OFF)
if(LANDSLIDE_NATIVE_ARCH)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(CLI11 REQUIRED)

# VTK: ParaView's own (9.2) when ParaView is installed, so one configure builds the filters for both
# the solver and the plugin; otherwise Debian's standalone VTK >= 9.1 (no plugin).
set(LANDSLIDE_VTK_COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOXML FiltersCore FiltersGeneral
    FiltersPoints)
set(LANDSLIDE_HAVE_PARAVIEW OFF)
if(LANDSLIDE_WITH_PARAVIEW)
  # Debian's ParaView is built with MPI; its VTK::mpi target needs MPI::MPI_C to exist.
  find_package(MPI QUIET COMPONENTS C)
  find_package(ParaView 5.10 QUIET COMPONENTS RemotingServerManager)
  if(ParaView_FOUND)
    set(LANDSLIDE_HAVE_PARAVIEW ON)
  endif()
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS ${LANDSLIDE_VTK_COMPONENTS})
message(STATUS "Landslide: VTK ${VTK_VERSION}, ParaView plugin: ${LANDSLIDE_HAVE_PARAVIEW}")

add_subdirectory(core)
add_subdirectory(apps)
# The filters module, built once: through the ParaView plugin when ParaView is there (the plugin's
# module is the same library the apps link), as a plain VTK module otherwise.
if(LANDSLIDE_HAVE_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/paraview_plugins/LandslideFilters/paraview.plugin"
    PROVIDES_PLUGINS landslide_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS ${landslide_plugins}
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "landslide"
    AUTOLOAD ${landslide_plugins})
  set(LANDSLIDE_PLUGIN_DIR "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/landslide/LandslideFilters")
else()
  vtk_module_scan(
    MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/filters/Landslide/vtk.module"
    REQUEST_MODULES Landslide::Filters
    PROVIDES_MODULES landslide_modules)
  vtk_module_build(MODULES ${landslide_modules})
endif()

if(LANDSLIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
