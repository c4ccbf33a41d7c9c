# Fails the configuration when the deal.II found lacks a feature this project
# relies on, naming the feature and the Debian package that provides a deal.II
# built with it.
function(require_deal_ii_features)
  set(missing "")
  foreach(feature MPI P4EST PETSC TRILINOS GMSH HDF5)
    if(NOT DEAL_II_WITH_${feature})
      list(APPEND missing ${feature})
    endif()
  endforeach()
  if(missing)
    string(REPLACE ";" ", " missing_text "${missing}")
    message(FATAL_ERROR
      "The deal.II at ${DEAL_II_PATH} was built without: ${missing_text}.\n"
      "This project needs deal.II with MPI, p4est, PETSc, Trilinos, gmsh and HDF5.\n"
      "Debian's libdeal.ii-dev (9.4, bookworm) is built with all of them:\n"
      "  apt-get install libdeal.ii-dev gmsh libgmsh-dev libhdf5-openmpi-dev")
  endif()
  message(STATUS "deal.II ${DEAL_II_PACKAGE_VERSION} with MPI, p4est, PETSc, Trilinos, gmsh and HDF5")
endfunction()
