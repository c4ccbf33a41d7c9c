# Test registration shared by every component's test folder.
#
# Labels (docs/conventions.md): unit (seconds), integration (minutes, in CI),
# study (long verification runs, not in CI: ctest -L study).

# Open MPI refuses to run as root without these; CI runs as root.
set(PENETRATOR_TEST_ENVIRONMENT
  OMPI_ALLOW_RUN_AS_ROOT=1
  OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  OMPI_MCA_rmaps_base_oversubscribe=1
  OMP_NUM_THREADS=1)

# A GoogleTest executable registered as one ctest test.
#   add_gtest(name SOURCES a.cc b.cc DEPENDS lib... [LABELS unit] [MPI_RANKS n] [TIMEOUT s])
function(add_gtest name)
  cmake_parse_arguments(ARG "" "MPI_RANKS;TIMEOUT" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  deal_ii_setup_target(${name})
  # Shared test helpers are included as "support/...".
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  target_link_libraries(${name} ${ARG_DEPENDS} GTest::gtest)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  if(ARG_MPI_RANKS)
    add_test(NAME ${name}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ARG_MPI_RANKS} $<TARGET_FILE:${name}>)
    set_tests_properties(${name} PROPERTIES PROCESSORS ${ARG_MPI_RANKS})
  else()
    add_test(NAME ${name} COMMAND ${name})
  endif()
  set_tests_properties(${name} PROPERTIES
    LABELS "${ARG_LABELS}"
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "${PENETRATOR_TEST_ENVIRONMENT}")
endfunction()

find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec)
set(MPIEXEC_NUMPROC_FLAG -np)

# What a test that runs the penetrator executable as a user does needs: the
# executable built and its path, the source tree's parameter files, mpirun,
# and the shared run helpers (tests/support/penetrator_run_support.h).
function(use_penetrator_executable test)
  target_compile_definitions(${test} PRIVATE
    PENETRATOR_EXECUTABLE="$<TARGET_FILE:penetrator>"
    PENETRATOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")
  add_dependencies(${test} penetrator)
  target_include_directories(${test} PRIVATE ${PROJECT_SOURCE_DIR})
endfunction()

# The GoogleTest main of tests that use MPI (deal.II's MPI initialisation).
add_library(solver_test_main STATIC solver/gtest_mpi_main.cc)
deal_ii_setup_target(solver_test_main)
target_link_libraries(solver_test_main GTest::gtest)

# One folder of tests per source folder (docs/verification_manual.md).
foreach(component base geometry materials solver closed_form plots impact app paraview docs scripts)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
