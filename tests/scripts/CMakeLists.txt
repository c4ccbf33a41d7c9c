# The study scripts in scripts/studies/ (docs/trust_the_curve.md): their
# arithmetic against analytic references, their machinery on the coarse
# case, and the studies themselves on the reference case (label study).

# Debian's python3, which has the python3-* packages scripts/setup.sh
# installs, ahead of any other python3 on the PATH.
find_program(PENETRATOR_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PENETRATOR_PYTHON3)
  find_program(PENETRATOR_PYTHON3 python3 REQUIRED)
endif()

set(STUDY_TEST_ENVIRONMENT ${PENETRATOR_TEST_ENVIRONMENT} BUILD_DIR=${PROJECT_BINARY_DIR})

add_test(NAME grid_convergence_test
  COMMAND ${PENETRATOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/grid_convergence_test.py)
set_tests_properties(grid_convergence_test PROPERTIES LABELS unit TIMEOUT 60)

add_test(NAME mesh_convergence_study_test
  COMMAND ${PENETRATOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/mesh_convergence_study_test.py)
set_tests_properties(mesh_convergence_study_test PROPERTIES LABELS integration TIMEOUT 600
  ENVIRONMENT "${STUDY_TEST_ENVIRONMENT};STUDY_TEST_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/mesh_convergence_study_test")

# The reference case on 4, 2 and 1 mm near the axis, 100 blows each, with
# the static rest and the remesh within a blow (docs/trust_the_curve.md):
# about an hour on 2 cores. Finished levels are read, not run again.
add_test(NAME mesh_convergence_study
  COMMAND ${PENETRATOR_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/studies/mesh_convergence_study.py
    --set "Blow sequence/Rest=static solve" --set "Remeshing/Remesh within a blow=true"
    ${PROJECT_SOURCE_DIR}/parameter_files/reference_psi2.prm ${PROJECT_BINARY_DIR}/studies/mesh_convergence)
set_tests_properties(mesh_convergence_study PROPERTIES LABELS study TIMEOUT 14400 PROCESSORS 2
  ENVIRONMENT "${STUDY_TEST_ENVIRONMENT}")

add_test(NAME energy_partition_test
  COMMAND ${PENETRATOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/energy_partition_test.py)
set_tests_properties(energy_partition_test PROPERTIES LABELS unit TIMEOUT 60)

add_test(NAME variant_study_test
  COMMAND ${PENETRATOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/variant_study_test.py)
set_tests_properties(variant_study_test PROPERTIES LABELS integration TIMEOUT 600
  ENVIRONMENT "${STUDY_TEST_ENVIRONMENT};STUDY_TEST_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/variant_study_test")
