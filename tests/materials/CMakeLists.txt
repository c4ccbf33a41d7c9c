# Helpers shared by the materials tests (soils, rotations, constructed trial stresses).
add_library(materials_test_support STATIC material_test_support.cc)
target_link_libraries(materials_test_support materials)
deal_ii_setup_target(materials_test_support)

add_gtest(test_mohr_coulomb_elastic
  SOURCES
    test_mohr_coulomb_elastic.cc
  DEPENDS
    materials_test_support materials GTest::gtest_main
  LABELS unit)

add_gtest(test_mohr_coulomb_return
  SOURCES
    test_mohr_coulomb_return.cc
    closest_point_projection.cc
  DEPENDS
    materials_test_support materials GTest::gtest_main
  LABELS unit)

add_gtest(test_mohr_coulomb_parameters
  SOURCES
    test_mohr_coulomb_parameters.cc
  DEPENDS
    materials_test_support materials GTest::gtest_main
  LABELS unit)

add_gtest(test_triaxial_compression
  SOURCES
    test_triaxial_compression.cc
  DEPENDS
    materials_test_support materials GTest::gtest_main
  LABELS unit)

add_gtest(test_mohr_coulomb_update
  SOURCES
    test_mohr_coulomb_update.cc
  DEPENDS
    materials_test_support materials GTest::gtest_main
  LABELS unit)

add_gtest(test_consistent_tangent
  SOURCES
    test_consistent_tangent.cc
  DEPENDS
    materials_test_support materials GTest::gtest_main
  LABELS unit)
