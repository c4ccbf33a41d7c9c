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

# A test that is a Python script of this folder, NAME.py; an integration
# test gets a scratch directory of its own in STUDY_TEST_DIRECTORY.
function(add_python_test name label timeout)
  add_test(NAME ${name} COMMAND ${PENETRATOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
    ENVIRONMENT "${STUDY_TEST_ENVIRONMENT};STUDY_TEST_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/${name}")
endfunction()

add_python_test(grid_convergence_test unit 60)
add_python_test(energy_partition_test unit 60)
add_python_test(mesh_convergence_study_test integration 600)
add_python_test(variant_study_test integration 600)

# The studies on the reference case, 100 blows a run, with the static rest
# and the remesh within a blow (docs/trust_the_curve.md). Finished runs are
# read, not run again, so a study stopped part way goes on where it was.
set(REFERENCE_STUDY_SETTINGS --set "Blow sequence/Rest=static solve" --set "Remeshing/Remesh within a blow=true")
set(REFERENCE_FILE ${PROJECT_SOURCE_DIR}/parameter_files/reference_psi2.prm)
set(STUDY_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/studies)

# 4, 2 and 1 mm near the axis: about an hour on 2 cores.
add_test(NAME mesh_convergence_study
  COMMAND ${PENETRATOR_PYTHON3} ${STUDY_SCRIPTS}/mesh_convergence_study.py ${REFERENCE_STUDY_SETTINGS}
    ${REFERENCE_FILE} ${PROJECT_BINARY_DIR}/studies/mesh_convergence)
# Remeshing earlier, later and after every blow: about 20 minutes.
add_test(NAME remeshing_schedule_study
  COMMAND ${PENETRATOR_PYTHON3} ${STUDY_SCRIPTS}/variant_study.py --study remeshing-schedule
    ${REFERENCE_STUDY_SETTINGS} ${REFERENCE_FILE} ${PROJECT_BINARY_DIR}/studies/remeshing_schedule)
# The guide rod's radius 1, 2 and 3 mm: about 20 minutes.
add_test(NAME guide_rod_study
  COMMAND ${PENETRATOR_PYTHON3} ${STUDY_SCRIPTS}/variant_study.py --study guide-rod
    ${REFERENCE_STUDY_SETTINGS} ${REFERENCE_FILE} ${PROJECT_BINARY_DIR}/studies/guide_rod)
set_tests_properties(mesh_convergence_study remeshing_schedule_study guide_rod_study PROPERTIES
  LABELS study TIMEOUT 14400 PROCESSORS 2 ENVIRONMENT "${STUDY_TEST_ENVIRONMENT}")
