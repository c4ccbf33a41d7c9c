# The run's figures, drawn by gnuplot (Debian: gnuplot-nox).
add_project_library(plots
  SOURCES
    depth_curve_plot.cc
    gnuplot_plot.cc
    plastic_zone_plot.cc
    resistance_curve_plot.cc
  DEPENDS
    base)
