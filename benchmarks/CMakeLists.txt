# Benchmark executables: each prints its own figures (docs/measurements.md).
# They land in the build directory's top level, beside `penetrator`.
function(add_benchmark name)
  add_project_executable(${name} SOURCES ${name}.cc DEPENDS ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

add_benchmark(benchmark_mohr_coulomb materials)
add_benchmark(benchmark_rigid_surface geometry)
add_benchmark(soil_mesh_report geometry)
add_benchmark(benchmark_explicit_dynamics solver)
add_benchmark(benchmark_penetrator_contact solver)
add_benchmark(benchmark_revolved_contact solver)
target_include_directories(benchmark_rigid_surface PRIVATE ${GMSH_INCLUDE_DIR})
