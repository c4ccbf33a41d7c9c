# gmsh's C++ API (Debian: libgmsh-dev) builds every mesh of the project.
find_path(GMSH_INCLUDE_DIR gmsh.h)
find_library(GMSH_LIBRARY gmsh)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  message(FATAL_ERROR
    "The gmsh C++ API (gmsh.h and libgmsh) was not found. On Debian install it with\n"
    "  apt-get install libgmsh-dev\n"
    "or set GMSH_INCLUDE_DIR and GMSH_LIBRARY.")
endif()

# The nose profile alone, for the closed-form model, which needs no mesh.
add_project_library(nose_profile SOURCES concave_arc_nose.cc)

add_project_library(geometry
  SOURCES
    axial_clearance.cc
    contact_boundary_snap.cc
    gmsh_node_table.cc
    gmsh_session.cc
    penetrator_surface_mesh.cc
    revolved_surface.cc
    rigid_surface.cc
    soil_domain.cc
    soil_mesh.cc
    innermost_radius.cc
    mesh_quality.cc
  DEPENDS
    base
    nose_profile)
target_include_directories(geometry PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(geometry ${GMSH_LIBRARY})
