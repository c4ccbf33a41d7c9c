add_gtest(geometry_unit_tests
  SOURCES
    nose_profile_test.cc
    penetrator_surface_mesh_test.cc
    rigid_surface_test.cc
    revolved_surface_test.cc
    contact_boundary_snap_test.cc
    soil_mesh_test.cc
    bad_input_test.cc
    geo_files_test.cc
    cell_quality_test.cc
  DEPENDS geometry GTest::gtest_main
  LABELS unit
  TIMEOUT 120)
# The .geo sources are tested through the gmsh program, as a user runs them.
find_program(GMSH_EXECUTABLE gmsh REQUIRED)
target_compile_definitions(geometry_unit_tests PRIVATE
  PENETRATOR_MESHES_DIR="${PROJECT_SOURCE_DIR}/meshes"
  PENETRATOR_GMSH_EXECUTABLE="${GMSH_EXECUTABLE}")

add_gtest(geometry_distributed_soil_mesh_test
  SOURCES distributed_soil_mesh_test.cc
  DEPENDS geometry
  LABELS unit
  MPI_RANKS 2
  TIMEOUT 120)
