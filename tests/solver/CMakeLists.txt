add_library(solver_test_main STATIC gtest_mpi_main.cc)
deal_ii_setup_target(solver_test_main)
target_link_libraries(solver_test_main GTest::gtest)

add_gtest(test_p_wave_column SOURCES test_p_wave_column.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_energy_conservation SOURCES test_energy_conservation.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_geostatic_start SOURCES test_geostatic_start.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_absorbing_boundary SOURCES test_absorbing_boundary.cc DEPENDS solver solver_test_main LABELS unit)
