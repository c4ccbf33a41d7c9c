add_gtest(penetrator_executable_test SOURCES penetrator_executable_test.cc DEPENDS GTest::gtest_main
  LABELS integration)
use_penetrator_executable(penetrator_executable_test)

# Runs the executable like its neighbour, hence integration, but takes seconds.
add_gtest(closed_form_calibration_run_test SOURCES closed_form_calibration_run_test.cc
  DEPENDS app GTest::gtest_main LABELS integration)
use_penetrator_executable(closed_form_calibration_run_test)
