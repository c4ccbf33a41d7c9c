add_project_library(materials
  SOURCES
    soil_mechanics_coefficients.cc)
