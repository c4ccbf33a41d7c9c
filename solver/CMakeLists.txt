add_project_library(solver
  SOURCES
    atomic_file.cc
    contact_parameters.cc
    current_mesh_quality.cc
    binary_record.cc
    checkpoint_directory.cc
    explicit_dynamics.cc
    explicit_dynamics_carried_state.cc
    explicit_dynamics_checkpoint.cc
    explicit_dynamics_output.cc
    explicit_dynamics_parameters.cc
    penetrator_contact.cc
    penetrator_surface_output.cc
    plastic_zone.cc
    rank_failure.cc
    state_transfer.cc
  DEPENDS
    geometry
    materials)

add_project_executable(benchmark_explicit_dynamics
  SOURCES
    benchmark_explicit_dynamics.cc
  DEPENDS
    solver)
set_target_properties(benchmark_explicit_dynamics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_project_executable(benchmark_penetrator_contact
  SOURCES
    benchmark_penetrator_contact.cc
  DEPENDS
    solver)
set_target_properties(benchmark_penetrator_contact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_project_executable(benchmark_revolved_contact
  SOURCES
    benchmark_revolved_contact.cc
  DEPENDS
    solver)
set_target_properties(benchmark_revolved_contact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
