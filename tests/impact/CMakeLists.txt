add_gtest(closed_form_model_test SOURCES closed_form_model_test.cc DEPENDS impact GTest::gtest_main)
add_gtest(closed_form_numerics_test SOURCES closed_form_numerics_test.cc DEPENDS impact GTest::gtest_main)

add_gtest(penetrator_executable_test SOURCES penetrator_executable_test.cc DEPENDS GTest::gtest_main
  LABELS integration)
target_compile_definitions(penetrator_executable_test PRIVATE
  PENETRATOR_EXECUTABLE="$<TARGET_FILE:penetrator>"
  PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(penetrator_executable_test penetrator)

add_gtest(blow_sequence_run_test SOURCES blow_sequence_run_test.cc DEPENDS GTest::gtest_main
  LABELS integration TIMEOUT 900)
target_compile_definitions(blow_sequence_run_test PRIVATE
  PENETRATOR_EXECUTABLE="$<TARGET_FILE:penetrator>"
  PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")
add_dependencies(blow_sequence_run_test penetrator)
foreach(test penetrator_executable_test blow_sequence_run_test)
  target_include_directories(${test} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()

add_gtest(impact_outputs_test SOURCES impact_outputs_test.cc DEPENDS impact GTest::gtest_main)
add_gtest(resistance_curve_run_test SOURCES resistance_curve_run_test.cc DEPENDS GTest::gtest_main
  LABELS integration TIMEOUT 300)
target_compile_definitions(resistance_curve_run_test PRIVATE
  PENETRATOR_EXECUTABLE="$<TARGET_FILE:penetrator>"
  PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(resistance_curve_run_test penetrator)
target_include_directories(resistance_curve_run_test PRIVATE ${PROJECT_SOURCE_DIR})

add_gtest(closed_form_calibration_test SOURCES closed_form_calibration_test.cc DEPENDS impact GTest::gtest_main)
# Runs the executable like its neighbours above, hence integration, but takes seconds.
add_gtest(closed_form_calibration_run_test SOURCES closed_form_calibration_run_test.cc
  DEPENDS impact GTest::gtest_main LABELS integration)
target_compile_definitions(closed_form_calibration_run_test PRIVATE
  PENETRATOR_EXECUTABLE="$<TARGET_FILE:penetrator>"
  PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(closed_form_calibration_run_test penetrator)
target_include_directories(closed_form_calibration_run_test PRIVATE ${PROJECT_SOURCE_DIR})

add_gtest(lunar_parameter_file_test SOURCES lunar_parameter_file_test.cc DEPENDS impact GTest::gtest_main)
target_compile_definitions(lunar_parameter_file_test PRIVATE PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
