// Mesh quality report of the soil meshes (and sizes of the penetrator's
// surface meshes) for the "Soil domain" and "Mesh" subsections of a
// parameter file, or the defaults, with generation times:
//   build/soil_mesh_report [file.prm]
// The penetrator is the reference one (R = 17.5 mm, psi = 2, 325 mm).

#include "geometry/mesh_quality.h"
#include "geometry/penetrator_surface_mesh.h"
#include "geometry/soil_mesh.h"

#include <chrono>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/tria.h>
#include <iostream>

namespace
{
  using namespace penetrator::geometry;

  template <typename Generate>
  auto timed(const Generate &generate, double &seconds)
  {
    const auto start = std::chrono::steady_clock::now();
    auto result = generate();
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  template <int dim>
  void report(const char *name, const SoilMesh<dim> &mesh, const double seconds)
  {
    dealii::Triangulation<dim> triangulation;
    create_triangulation(mesh, triangulation);
    std::cout << name << ": " << compute_mesh_quality(triangulation) << "; gmsh " << seconds << " s\n";
  }
} // namespace

namespace
{
  void run(const int argc, char **argv)
  {
    dealii::ParameterHandler prm;
    SoilDomain::declare_parameters(prm);
    SoilMeshParameters::declare_parameters(prm);
    if (argc > 1)
      prm.parse_input(argv[1], "", true);
    SoilDomain domain;
    domain.parse_parameters(prm);
    SoilMeshParameters sizes;
    sizes.parse_parameters(prm);
    const PenetratorShape shape(0.0175, 2.0, 0.325);

    double seconds = 0.0;
    const auto axisymmetric =
        timed([&] { return mesh_axisymmetric_soil(domain, sizes, shape.nose.shell_radius()); }, seconds);
    report("axisymmetric soil", axisymmetric, seconds);
    const auto quarter_cylinder =
        timed([&] { return mesh_quarter_cylinder_soil(domain, sizes, shape.nose.shell_radius()); }, seconds);
    report("quarter-cylinder soil", quarter_cylinder, seconds);

    const auto meridian =
        timed([&] { return mesh_penetrator_meridian(shape, sizes.penetrator_surface_size); }, seconds);
    std::cout << "penetrator meridian: " << meridian.elements.size() << " segments; gmsh " << seconds
              << " s\n";
    const auto surface =
        timed([&] { return mesh_penetrator_surface(shape, sizes.penetrator_surface_size); }, seconds);
    std::cout << "penetrator surface: " << surface.elements.size() << " triangles; gmsh " << seconds
              << " s\n";
  }
} // namespace

int main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  try
    {
      run(argc, argv);
    }
  catch (const dealii::ExceptionBase &error)
    {
      std::cerr << "soil_mesh_report: error:";
      error.print_info(std::cerr);
      return 1;
    }
  catch (const std::exception &error)
    {
      std::cerr << "soil_mesh_report: error: " << error.what() << std::endl;
      return 1;
    }
  return 0;
}
