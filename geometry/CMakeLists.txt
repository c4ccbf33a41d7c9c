add_project_library(geometry
  SOURCES
    concave_arc_nose.cc)
