# The closed form's tests link against it alone: it needs neither the solver nor gmsh.
add_gtest(closed_form_model_test SOURCES closed_form_model_test.cc DEPENDS closed_form GTest::gtest_main)
add_gtest(closed_form_numerics_test SOURCES closed_form_numerics_test.cc DEPENDS closed_form GTest::gtest_main)
add_gtest(closed_form_failure_mechanism_test SOURCES closed_form_failure_mechanism_test.cc
  DEPENDS closed_form GTest::gtest_main)
add_gtest(closed_form_calibration_test SOURCES closed_form_calibration_test.cc DEPENDS closed_form GTest::gtest_main)
add_gtest(elastic_quake_test SOURCES elastic_quake_test.cc DEPENDS closed_form GTest::gtest_main)
