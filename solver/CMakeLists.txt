add_project_library(solver
  SOURCES
    atomic_file.cc
  DEPENDS
    geometry)
