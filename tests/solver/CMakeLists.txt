add_gtest(p_wave_column_test SOURCES p_wave_column_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(energy_conservation_test SOURCES energy_conservation_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(geostatic_start_test SOURCES geostatic_start_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(absorbing_boundary_test SOURCES absorbing_boundary_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(mpi_parity_test SOURCES mpi_parity_test.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)
add_gtest(axisymmetric_vs_3d_test SOURCES axisymmetric_vs_3d_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(rigid_punch_test SOURCES rigid_punch_test.cc DEPENDS solver solver_test_main LABELS integration)
add_gtest(output_test SOURCES output_test.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)
add_gtest(explicit_dynamics_parameters_test SOURCES explicit_dynamics_parameters_test.cc
  DEPENDS solver GTest::gtest_main LABELS unit)
add_gtest(time_step_and_bulk_viscosity_test SOURCES time_step_and_bulk_viscosity_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(node_stable_step_test SOURCES node_stable_step_test.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2)
add_gtest(inertial_density_floor_test SOURCES inertial_density_floor_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(nodal_force_callback_test SOURCES nodal_force_callback_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(circular_punch_limit_load_test SOURCES circular_punch_limit_load_test.cc DEPENDS solver solver_test_main
  LABELS integration TIMEOUT 600)

# Long verification runs of the same executables (ctest -L study): their
# DISABLED_Study* tests, skipped in the default runs.
foreach(name p_wave_column_test circular_punch_limit_load_test)
  add_test(NAME ${name}_study
    COMMAND ${name} --gtest_also_run_disabled_tests --gtest_filter=*DISABLED_Study*)
  set_tests_properties(${name}_study PROPERTIES
    LABELS study TIMEOUT 3600 ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")
endforeach()
add_gtest(energy_audit_plastic_test SOURCES energy_audit_plastic_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(state_transfer_test SOURCES state_transfer_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(mesh_checks_test SOURCES mesh_checks_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(energy_audit_variable_step_test SOURCES energy_audit_variable_step_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(inverted_element_mpi_test SOURCES inverted_element_mpi_test.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2 TIMEOUT 60)
add_gtest(contact_sliding_block_test SOURCES contact_sliding_block_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(contact_energy_test SOURCES contact_energy_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(contact_kinematic_test SOURCES contact_kinematic_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(contact_prescribed_velocity_test SOURCES contact_prescribed_velocity_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(contact_refusals_test SOURCES contact_refusals_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(contact_penalty_frequency_test SOURCES contact_penalty_frequency_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(contact_mpi_test SOURCES contact_mpi_test.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2 TIMEOUT 120)
add_gtest(contact_flat_punch_test SOURCES contact_flat_punch_test.cc DEPENDS solver solver_test_main LABELS integration)
add_gtest(contact_nose_indentation_test SOURCES contact_nose_indentation_test.cc DEPENDS solver solver_test_main LABELS integration)
add_gtest(checkpoint_engine_test SOURCES checkpoint_engine_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(checkpoint_engine_mpi_test SOURCES checkpoint_engine_mpi_test.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2 TIMEOUT 120)
add_gtest(checkpoint_contact_test SOURCES checkpoint_contact_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(checkpoint_kill_test SOURCES checkpoint_kill_test.cc DEPENDS solver GTest::gtest LABELS unit)
add_gtest(shell_gap_test SOURCES shell_gap_test.cc DEPENDS solver solver_test_main LABELS unit
  MPI_RANKS 2 TIMEOUT 60)
add_gtest(current_mesh_quality_test SOURCES current_mesh_quality_test.cc DEPENDS solver solver_test_main LABELS unit
  MPI_RANKS 2 TIMEOUT 60)
add_gtest(far_field_springs_test SOURCES far_field_springs_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(local_damping_test SOURCES local_damping_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(state_transfer_projection_test SOURCES state_transfer_projection_test.cc DEPENDS solver solver_test_main
  LABELS unit MPI_RANKS 2 TIMEOUT 120)
add_gtest(state_transfer_bounds_test SOURCES state_transfer_bounds_test.cc DEPENDS solver solver_test_main
  LABELS unit MPI_RANKS 2 TIMEOUT 120)
add_gtest(state_transfer_rank_parity_test SOURCES state_transfer_rank_parity_test.cc DEPENDS solver
  solver_test_main LABELS unit MPI_RANKS 2 TIMEOUT 120)

# The blow in 3D against the axisymmetric model, at solver level: the first
# milliseconds in CI, blow 1 to rest as a study (ctest -L study).
add_gtest(penetration_3d_test SOURCES penetration_3d_test.cc DEPENDS app solver solver_test_main
  LABELS integration MPI_RANKS 2 TIMEOUT 900)
target_compile_definitions(penetration_3d_test PRIVATE PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME penetration_3d_study_test
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:penetration_3d_test>
    --gtest_also_run_disabled_tests --gtest_filter=*DISABLED_Study*)
set_tests_properties(penetration_3d_study_test PROPERTIES
  LABELS study TIMEOUT 3600 PROCESSORS 2 ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")
add_gtest(contact_flight_3d_test SOURCES contact_flight_3d_test.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(static_rest_test SOURCES static_rest_test.cc DEPENDS solver solver_test_main LABELS unit)
