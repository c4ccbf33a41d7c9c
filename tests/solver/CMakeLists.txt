add_library(solver_test_main STATIC gtest_mpi_main.cc)
deal_ii_setup_target(solver_test_main)
target_link_libraries(solver_test_main GTest::gtest)

add_gtest(test_p_wave_column SOURCES test_p_wave_column.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_energy_conservation SOURCES test_energy_conservation.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_geostatic_start SOURCES test_geostatic_start.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_absorbing_boundary SOURCES test_absorbing_boundary.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_mpi_parity SOURCES test_mpi_parity.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)
add_gtest(test_axisymmetric_vs_3d SOURCES test_axisymmetric_vs_3d.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_rigid_punch SOURCES test_rigid_punch.cc DEPENDS solver solver_test_main LABELS integration)
add_gtest(test_output SOURCES test_output.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)
add_gtest(test_explicit_dynamics_parameters SOURCES test_explicit_dynamics_parameters.cc
  DEPENDS solver GTest::gtest_main LABELS unit)
