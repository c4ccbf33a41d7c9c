# ParaView inspection of a run (issue 8): the solver's side in unit tests, and
# the shipped scripts run with ParaView's own Python on a short run directory.

add_gtest(test_plastic_zone SOURCES test_plastic_zone.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)
add_gtest(test_penetrator_surface_output SOURCES test_penetrator_surface_output.cc
  DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)

add_project_executable(make_plastic_zone_run SOURCES make_plastic_zone_run.cc DEPENDS solver)

# The run directory the ParaView checks read: any run directory with
# solution.pvd, penetrator.pvd and plastic_zone_solver.csv written with the
# same threshold, e.g. a short `penetrator` run instead of this driver's.
# The two ParaView tests take turns: two `xvfb-run -a` started at once can
# pick the same display.
set(PARAVIEW_TEST_RUN_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plastic_zone_run)
set(PARAVIEW_TEST_THRESHOLD 0.01)
set(PARAVIEW_TEST_BLOWS 0 1 2 3)

add_test(NAME paraview_make_run
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:make_plastic_zone_run>
    ${PARAVIEW_TEST_RUN_DIRECTORY} ${PARAVIEW_TEST_THRESHOLD})
set_tests_properties(paraview_make_run PROPERTIES
  FIXTURES_SETUP paraview_run PROCESSORS 2 LABELS integration TIMEOUT 120
  ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")

add_test(NAME paraview_plastic_zone
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_plastic_zone.sh ${PARAVIEW_TEST_RUN_DIRECTORY}
    ${PARAVIEW_TEST_THRESHOLD} ${CMAKE_CURRENT_BINARY_DIR}/plastic_zone_images ${PARAVIEW_TEST_BLOWS})
set_tests_properties(paraview_plastic_zone PROPERTIES
  FIXTURES_REQUIRED paraview_run SKIP_RETURN_CODE 77 RESOURCE_LOCK x_display LABELS integration TIMEOUT 300)

add_test(NAME paraview_open_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_open_run.sh ${PARAVIEW_TEST_RUN_DIRECTORY}
    ${CMAKE_CURRENT_BINARY_DIR}/open_run_image.png)
set_tests_properties(paraview_open_run PROPERTIES
  FIXTURES_REQUIRED paraview_run SKIP_RETURN_CODE 77 RESOURCE_LOCK x_display LABELS integration TIMEOUT 300)
