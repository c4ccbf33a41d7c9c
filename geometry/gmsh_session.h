#pragma once

#include <mutex>
#include <stdexcept>
#include <string>

namespace penetrator::geometry
{
  /**
   * Exclusive use of gmsh for the lifetime of the object.
   *
   * gmsh keeps one global model and is not thread-safe, so every generator of
   * this folder holds a GmshSession while it talks to gmsh: the first session
   * of the process initialises gmsh (without reading the user's gmshrc, so that
   * meshes do not depend on who runs the program), a process-wide mutex
   * serialises sessions, and gmsh is finalised once at process exit. Each
   * session starts from an empty model and resets the mesh options this
   * project sets, because gmsh options outlive models.
   *
   * Under MPI the generators are called on one rank only (see
   * generate_on_root_and_broadcast() in soil_mesh.h); a GmshSession itself
   * involves no communication.
   */
  class GmshSession
  {
  public:
    explicit GmshSession(const std::string &model_name);
    ~GmshSession();

    GmshSession(const GmshSession &) = delete;
    GmshSession &operator=(const GmshSession &) = delete;

  private:
    std::unique_lock<std::mutex> lock_;
  };

  /**
   * Calls @p call and turns gmsh's errors, which its C++ API throws as plain
   * std::string, into std::runtime_error, so that callers (and
   * generate_on_root_and_broadcast()) can catch them as std::exception.
   */
  template <typename Call>
  auto rethrowing_gmsh_errors(const Call &call) -> decltype(call())
  {
    try
      {
        return call();
      }
    catch (const std::string &message)
      {
        throw std::runtime_error("gmsh: " + message);
      }
  }
} // namespace penetrator::geometry
