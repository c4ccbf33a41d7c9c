add_project_library(materials
  SOURCES
    mohr_coulomb.cc
    mohr_coulomb_parameters.cc
    mohr_coulomb_return.cc
    single_point_driver.cc
    objective_rotation.cc)

add_project_executable(benchmark_mohr_coulomb
  SOURCES
    benchmark_mohr_coulomb.cc
  DEPENDS
    materials)
set_target_properties(benchmark_mohr_coulomb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
