# ParaView inspection of a run (issue 8): the solver's side in unit tests, and
# the shipped scripts run with ParaView's own Python on a short run directory.

add_gtest(plastic_zone_test SOURCES plastic_zone_test.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)
add_gtest(penetrator_surface_output_test SOURCES penetrator_surface_output_test.cc
  DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)

# The run directory the ParaView checks read: a short `penetrator` run (two
# blows of the coarse case), with solution.pvd, penetrator.pvd and the
# solver's own plastic_zone_solver.csv for the same threshold, and the closed
# form's failure mechanism series.
# The two ParaView tests take turns: two `xvfb-run -a` started at once can
# pick the same display.
set(PARAVIEW_TEST_RUN_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plastic_zone_run)
# Not 0.01, the script's own fallback: the zone check calls it without
# --threshold, and it must find this one in the run's log.
set(PARAVIEW_TEST_THRESHOLD 0.02)
set(PARAVIEW_TEST_BLOWS 0 1 2)

add_test(NAME paraview_make_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_penetrator_run.sh $<TARGET_FILE:penetrator>
    ${PROJECT_SOURCE_DIR}/parameter_files/coarse_five_blows.prm ${PARAVIEW_TEST_RUN_DIRECTORY}
    ${PARAVIEW_TEST_THRESHOLD})
set_tests_properties(paraview_make_run PROPERTIES
  FIXTURES_SETUP paraview_run LABELS integration TIMEOUT 600
  ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")

add_test(NAME paraview_plastic_zone
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_plastic_zone.sh ${PARAVIEW_TEST_RUN_DIRECTORY}
    from-run-log ${CMAKE_CURRENT_BINARY_DIR}/plastic_zone_images ${PARAVIEW_TEST_BLOWS})
set_tests_properties(paraview_plastic_zone PROPERTIES
  FIXTURES_REQUIRED paraview_run SKIP_RETURN_CODE 77 RESOURCE_LOCK x_display LABELS integration TIMEOUT 300)

add_test(NAME paraview_open_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_open_run.sh ${PARAVIEW_TEST_RUN_DIRECTORY}
    ${CMAKE_CURRENT_BINARY_DIR}/open_run_image.png)
set_tests_properties(paraview_open_run PROPERTIES
  FIXTURES_REQUIRED paraview_run SKIP_RETURN_CODE 77 RESOURCE_LOCK x_display LABELS integration TIMEOUT 300)

# The same measure of a 3D run (parameter_files/coarse_3d.prm, one blow):
# the script's quarter cylinder against the solver's whole body.
set(PARAVIEW_TEST_3D_RUN_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plastic_zone_3d_run)
add_test(NAME paraview_make_3d_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_penetrator_run.sh $<TARGET_FILE:penetrator>
    ${PROJECT_SOURCE_DIR}/parameter_files/coarse_3d.prm ${PARAVIEW_TEST_3D_RUN_DIRECTORY} 0.01 1)
set_tests_properties(paraview_make_3d_run PROPERTIES
  FIXTURES_SETUP paraview_3d_run LABELS integration TIMEOUT 600
  ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")
add_test(NAME paraview_plastic_zone_3d
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_plastic_zone_measure.sh ${PARAVIEW_TEST_3D_RUN_DIRECTORY}
    ${CMAKE_CURRENT_BINARY_DIR}/plastic_zone_3d)
set_tests_properties(paraview_plastic_zone_3d PROPERTIES
  FIXTURES_REQUIRED paraview_3d_run SKIP_RETURN_CODE 77 LABELS integration TIMEOUT 300)
