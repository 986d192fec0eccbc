# The ParaView plugin under pvbatch, on a failed run of the reference slope made by a fixture.
find_program(PVBATCH_EXECUTABLE pvbatch)
if(NOT PVBATCH_EXECUTABLE OR NOT LANDSLIDE_HAVE_PARAVIEW)
  # Reported by ctest as skipped (not run), never silently absent from the count.
  message(STATUS "Landslide: pvbatch or the plugin missing, plugin tests will be reported as skipped")
  foreach(t plugin_filters plugin_deposit_front)
    add_test(NAME paraview.${t}
      COMMAND sh -c "echo 'SKIPPED: pvbatch or the ParaView plugin is missing (install python3-paraview and paraview-dev, then reconfigure)'; exit 77")
    set_tests_properties(paraview.${t} PROPERTIES LABELS paraview SKIP_RETURN_CODE 77)
  endforeach()
  return()
endif()
set(run_dir "${CMAKE_CURRENT_BINARY_DIR}/failed_run")
add_test(NAME paraview.make_failed_run
  COMMAND landslide run "${PROJECT_SOURCE_DIR}/data/scenes/zienkiewicz_slope.yaml" --out "${run_dir}" --force
          --quiet --set material.cohesion=2000)
set_tests_properties(paraview.make_failed_run PROPERTIES FIXTURES_SETUP paraview_run LABELS paraview)
add_test(NAME paraview.plugin_filters
  COMMAND "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/plugin_filters.py"
          "${LANDSLIDE_PLUGIN_DIR}/LandslideFilters.so" "${run_dir}")
set_tests_properties(paraview.plugin_filters PROPERTIES FIXTURES_REQUIRED paraview_run LABELS paraview
  FAIL_REGULAR_EXPRESSION "FAIL ")
# A DEM column collapse, short (a = 0.5), for the deposit-front filter.
set(dem_run_dir "${CMAKE_CURRENT_BINARY_DIR}/dem_column_run")
add_test(NAME paraview.make_dem_column_run
  COMMAND landslide run "${PROJECT_SOURCE_DIR}/data/scenes/dem_column_collapse.yaml" --out "${dem_run_dir}" --force
          --quiet --set column.height=0.05 --set output.interval=0.2)
set_tests_properties(paraview.make_dem_column_run PROPERTIES FIXTURES_SETUP paraview_dem_run LABELS paraview)
add_test(NAME paraview.plugin_deposit_front
  COMMAND "${PVBATCH_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/plugin_deposit_front.py"
          "${LANDSLIDE_PLUGIN_DIR}/LandslideFilters.so" "${dem_run_dir}")
set_tests_properties(paraview.plugin_deposit_front PROPERTIES FIXTURES_REQUIRED paraview_dem_run LABELS paraview
  FAIL_REGULAR_EXPRESSION "FAIL ")
# pvbatch itself is not instrumented, so under the sanitizers the ASan runtime has to be loaded
# before ParaView's libraries for the instrumented plugin to load at all.
if(LANDSLIDE_SANITIZE AND "address" IN_LIST LANDSLIDE_SANITIZERS)
  execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=libasan.so
                  OUTPUT_VARIABLE asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  set_property(TEST paraview.plugin_filters paraview.plugin_deposit_front APPEND PROPERTY ENVIRONMENT
               "LD_PRELOAD=${asan_runtime}")
endif()
