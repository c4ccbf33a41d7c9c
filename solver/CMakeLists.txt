add_project_library(solver
  SOURCES
    atomic_file.cc
    binary_record.cc
    checkpoint_directory.cc
    explicit_dynamics.cc
    explicit_dynamics_parameters.cc
  DEPENDS
    geometry
    materials)

add_project_executable(benchmark_explicit_dynamics
  SOURCES
    benchmark_explicit_dynamics.cc
  DEPENDS
    solver)
set_target_properties(benchmark_explicit_dynamics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
