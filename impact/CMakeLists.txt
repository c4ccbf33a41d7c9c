add_project_library(impact
  SOURCES
    adaptive_quadrature.cc
    blow_sequence.cc
    blow_sequence_parameters.cc
    bracketed_root.cc
    closed_form_calibration.cc
    closed_form_calibration_run.cc
    closed_form_failure_mechanism.cc
    closed_form_model.cc
    closed_form_outputs.cc
    closed_form_study.cc
    command_line.cc
    cubic_polynomial.cc
    depth_curve_plot.cc
    gnuplot_plot.cc
    least_squares_fit.cc
    finite_element_checkpoint.cc
    finite_element_outputs.cc
    finite_element_penetration.cc
    finite_element_remeshing.cc
    parameter_file.cc
    parameter_range_check.cc
    plastic_zone_plot.cc
    remeshing_parameters.cc
    remeshing_table.cc
    resistance_curve_parameters.cc
    resume_parameters.cc
    run_checkpoint.cc
    resistance_curve_plot.cc
    resistance_curve_run.cc
    run_parameters.cc
    sin_cos_power_integral.cc
  DEPENDS
    geometry materials solver)

add_project_executable(penetrator SOURCES penetrator.cc DEPENDS impact)
set_target_properties(penetrator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
