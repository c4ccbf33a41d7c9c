add_project_library(solver
  SOURCES
    atomic_file.cc
    explicit_dynamics.cc
    explicit_dynamics_parameters.cc
  DEPENDS
    geometry
    materials)
