add_gtest(test_mohr_coulomb_elastic
  SOURCES
    test_mohr_coulomb_elastic.cc
  DEPENDS
    materials GTest::gtest_main
  LABELS unit)
