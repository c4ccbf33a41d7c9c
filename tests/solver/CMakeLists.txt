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
add_gtest(test_time_step_and_bulk_viscosity SOURCES test_time_step_and_bulk_viscosity.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_nodal_force_callback SOURCES test_nodal_force_callback.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_circular_punch_limit_load SOURCES test_circular_punch_limit_load.cc DEPENDS solver solver_test_main
  LABELS integration TIMEOUT 600)

# Long verification runs of the same executables (ctest -L study): their
# DISABLED_Study* tests, skipped in the default runs.
foreach(name test_p_wave_column test_circular_punch_limit_load)
  add_test(NAME ${name}_study
    COMMAND ${name} --gtest_also_run_disabled_tests --gtest_filter=*DISABLED_Study*)
  set_tests_properties(${name}_study PROPERTIES
    LABELS study TIMEOUT 3600 ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")
endforeach()
add_gtest(test_energy_audit_plastic SOURCES test_energy_audit_plastic.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_state_transfer SOURCES test_state_transfer.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_mesh_checks SOURCES test_mesh_checks.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_atomic_file SOURCES test_atomic_file.cc DEPENDS solver GTest::gtest_main LABELS unit)
add_gtest(test_energy_audit_variable_step SOURCES test_energy_audit_variable_step.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_inverted_element_mpi SOURCES test_inverted_element_mpi.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2 TIMEOUT 60)
add_gtest(test_contact_sliding_block SOURCES test_contact_sliding_block.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_contact_energy SOURCES test_contact_energy.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_contact_prescribed_velocity SOURCES test_contact_prescribed_velocity.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_contact_refusals SOURCES test_contact_refusals.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_contact_mpi SOURCES test_contact_mpi.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2 TIMEOUT 120)
add_gtest(test_contact_flat_punch SOURCES test_contact_flat_punch.cc DEPENDS solver solver_test_main LABELS integration)
add_gtest(test_contact_nose_indentation SOURCES test_contact_nose_indentation.cc DEPENDS solver solver_test_main LABELS integration)
add_gtest(test_checkpoint_engine SOURCES test_checkpoint_engine.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_checkpoint_engine_mpi SOURCES test_checkpoint_engine_mpi.cc DEPENDS solver solver_test_main LABELS unit MPI_RANKS 2 TIMEOUT 120)
add_gtest(test_checkpoint_contact SOURCES test_checkpoint_contact.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_checkpoint_directory SOURCES test_checkpoint_directory.cc DEPENDS solver GTest::gtest_main LABELS unit)
add_gtest(test_checkpoint_kill SOURCES test_checkpoint_kill.cc DEPENDS solver GTest::gtest LABELS unit)
add_gtest(test_current_mesh_quality SOURCES test_current_mesh_quality.cc DEPENDS solver solver_test_main LABELS unit
  MPI_RANKS 2 TIMEOUT 60)
add_gtest(test_far_field_springs SOURCES test_far_field_springs.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_local_damping SOURCES test_local_damping.cc DEPENDS solver solver_test_main LABELS unit)
add_gtest(test_state_transfer_projection SOURCES test_state_transfer_projection.cc DEPENDS solver solver_test_main
  LABELS unit MPI_RANKS 2 TIMEOUT 120)

# The blow in 3D against the axisymmetric model, at solver level: the first
# milliseconds in CI, blow 1 to rest as a study (ctest -L study).
add_gtest(test_penetration_3d SOURCES test_penetration_3d.cc DEPENDS impact solver solver_test_main
  LABELS integration MPI_RANKS 2 TIMEOUT 900)
target_compile_definitions(test_penetration_3d PRIVATE PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_penetration_3d_study
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:test_penetration_3d>
    --gtest_also_run_disabled_tests --gtest_filter=*DISABLED_Study*)
set_tests_properties(test_penetration_3d_study PROPERTIES
  LABELS study TIMEOUT 3600 PROCESSORS 2 ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")
add_gtest(test_contact_flight_3d SOURCES test_contact_flight_3d.cc DEPENDS solver solver_test_main LABELS unit)
