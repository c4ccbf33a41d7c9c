# The closed-form soil-failure model (docs/closed_form_model.md): it needs the
# nose profile and the soil coefficients only, neither the solver nor gmsh.
add_project_library(closed_form
  SOURCES
    closed_form_calibration.cc
    closed_form_failure_mechanism.cc
    closed_form_model.cc
    elastic_quake.cc
    closed_form_outputs.cc
    numerics/adaptive_quadrature.cc
    numerics/bracketed_root.cc
    numerics/cubic_polynomial.cc
    numerics/least_squares_fit.cc
    numerics/sin_cos_power_integral.cc
  DEPENDS
    base
    nose_profile
    soil_mechanics_coefficients)
