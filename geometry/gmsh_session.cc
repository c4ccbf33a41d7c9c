#include "geometry/gmsh_session.h"

#include <gmsh.h>

namespace penetrator::geometry
{
  namespace
  {
    std::mutex gmsh_mutex;

    // Function-local static: gmsh is initialised on first use and finalised
    // when the process exits, after every session has ended.
    class GmshLibrary
    {
    public:
      GmshLibrary() { gmsh::initialize(0, nullptr, false); }
      ~GmshLibrary() { gmsh::finalize(); }
    };

    void ensure_gmsh_initialised()
    {
      static GmshLibrary library;
    }

    void reset_mesh_options()
    {
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::option::setNumber("General.Verbosity", 1);
      gmsh::option::setNumber("General.NumThreads", 1);
      gmsh::option::setNumber("Mesh.MeshSizeMin", 0.0);
      gmsh::option::setNumber("Mesh.MeshSizeMax", 1e22);
      gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 1);
      gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);
      gmsh::option::setNumber("Mesh.Algorithm", 6);
      gmsh::option::setNumber("Mesh.RecombineAll", 0);
      gmsh::option::setNumber("Mesh.RecombinationAlgorithm", 1);
      gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 0);
      gmsh::option::setNumber("Mesh.ElementOrder", 1);
      gmsh::option::setNumber("Mesh.RandomSeed", 1);
    }
  } // namespace

  GmshSession::GmshSession(const std::string &model_name)
      : lock_(gmsh_mutex)
  {
    ensure_gmsh_initialised();
    gmsh::clear();
    reset_mesh_options();
    gmsh::model::add(model_name);
  }

  GmshSession::~GmshSession()
  {
    gmsh::clear();
  }
} // namespace penetrator::geometry
