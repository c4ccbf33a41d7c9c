# What a test that runs the penetrator executable as a user does needs: the
# executable built and its path, the source tree's parameter files, and the
# shared run helpers (tests/impact/penetrator_run_support.h).
function(use_penetrator_executable test)
  target_compile_definitions(${test} PRIVATE
    PENETRATOR_EXECUTABLE="$<TARGET_FILE:penetrator>"
    PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${test} penetrator)
  target_include_directories(${test} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

add_gtest(closed_form_model_test SOURCES closed_form_model_test.cc DEPENDS impact GTest::gtest_main)
add_gtest(closed_form_numerics_test SOURCES closed_form_numerics_test.cc DEPENDS impact GTest::gtest_main)
add_gtest(closed_form_failure_mechanism_test SOURCES closed_form_failure_mechanism_test.cc
  DEPENDS impact GTest::gtest_main)
add_gtest(plastic_zone_outputs_test SOURCES plastic_zone_outputs_test.cc DEPENDS impact GTest::gtest_main)

add_gtest(penetrator_executable_test SOURCES penetrator_executable_test.cc DEPENDS GTest::gtest_main
  LABELS integration)
use_penetrator_executable(penetrator_executable_test)

add_gtest(blow_sequence_run_test SOURCES blow_sequence_run_test.cc DEPENDS GTest::gtest_main
  LABELS integration TIMEOUT 900)
use_penetrator_executable(blow_sequence_run_test)
target_compile_definitions(blow_sequence_run_test PRIVATE MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")

add_gtest(impact_outputs_test SOURCES impact_outputs_test.cc DEPENDS impact GTest::gtest_main)
add_gtest(resistance_curve_run_test SOURCES resistance_curve_run_test.cc DEPENDS GTest::gtest_main
  LABELS integration TIMEOUT 300)
use_penetrator_executable(resistance_curve_run_test)

add_gtest(closed_form_calibration_test SOURCES closed_form_calibration_test.cc DEPENDS impact GTest::gtest_main)
# Runs the executable like its neighbours above, hence integration, but takes seconds.
add_gtest(closed_form_calibration_run_test SOURCES closed_form_calibration_run_test.cc
  DEPENDS impact GTest::gtest_main LABELS integration)
use_penetrator_executable(closed_form_calibration_run_test)

add_gtest(lunar_parameter_file_test SOURCES lunar_parameter_file_test.cc DEPENDS impact GTest::gtest_main)
target_compile_definitions(lunar_parameter_file_test PRIVATE PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_gtest(remeshing_run_test SOURCES remeshing_run_test.cc DEPENDS GTest::gtest_main
  LABELS integration TIMEOUT 900)
use_penetrator_executable(remeshing_run_test)
target_compile_definitions(remeshing_run_test PRIVATE MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")

add_gtest(resume_run_test SOURCES resume_run_test.cc DEPENDS GTest::gtest_main LABELS integration TIMEOUT 900)
use_penetrator_executable(resume_run_test)
target_compile_definitions(resume_run_test PRIVATE MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")
