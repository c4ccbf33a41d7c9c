#include "solver/penetrator_surface_output.h"

#include "base/atomic_file.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/utilities.h>
#include <iomanip>
#include <limits>
#include <ostream>

namespace penetrator::solver
{
  namespace
  {
    /// VTK's cell types for a segment and a triangle.
    constexpr int vtk_line = 3, vtk_triangle = 5;

    template <int dim>
    void write_vtu(std::ostream &out, const geometry::PenetratorBoundaryMesh<dim> &surface,
                   const double time_value, const double tip_height)
    {
      out << std::setprecision(std::numeric_limits<double>::max_digits10);
      out << "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
             "<UnstructuredGrid>\n"
             "<FieldData>\n"
             "<DataArray type=\"Float64\" Name=\"tip_height_m\" NumberOfTuples=\"1\" format=\"ascii\">"
          << tip_height
          << "</DataArray>\n"
             "<DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
          << time_value << "</DataArray>\n</FieldData>\n";
      out << "<Piece NumberOfPoints=\"" << surface.vertices.size() << "\" NumberOfCells=\""
          << surface.elements.size() << "\">\n";
      out << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const dealii::Point<dim> &vertex : surface.vertices)
        {
          // Moving along the axis, the last coordinate.
          for (unsigned int d = 0; d + 1 < dim; ++d)
            out << vertex[d] << ' ';
          out << vertex[dim - 1] + tip_height << (dim == 2 ? " 0\n" : "\n");
        }
      out << "</DataArray>\n</Points>\n<Cells>\n"
             "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (const auto &element : surface.elements)
        {
          for (const unsigned int vertex : element)
            out << vertex << ' ';
          out << '\n';
        }
      out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t e = 1; e <= surface.elements.size(); ++e)
        out << e * dim << '\n';
      out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
      for (std::size_t e = 0; e < surface.elements.size(); ++e)
        out << (dim == 2 ? vtk_line : vtk_triangle) << '\n';
      out << "</DataArray>\n</Cells>\n<CellData Scalars=\"part\">\n"
             "<DataArray type=\"Int32\" Name=\"part\" format=\"ascii\">\n";
      for (const geometry::PenetratorPart part : surface.element_parts)
        out << static_cast<int>(part) << '\n';
      out << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    }
  } // namespace

  template <int dim>
  PenetratorSurfaceOutput<dim>::PenetratorSurfaceOutput(geometry::PenetratorBoundaryMesh<dim> surface,
                                                        const MPI_Comm communicator)
      : surface(std::move(surface))
      , communicator(communicator)
  {
  }

  template <int dim>
  void PenetratorSurfaceOutput<dim>::write(const std::string &directory, const std::string &basename,
                                           const unsigned int frame, const double time_value,
                                           const double tip_height)
  {
    const std::string name = basename + "_" + dealii::Utilities::int_to_string(frame, 4) + ".vtu";
    pvd_records.emplace_back(time_value, name);
    int rank = 0;
    MPI_Comm_rank(communicator, &rank);
    if (rank != 0)
      return;
    base::write_file_atomically(directory + "/" + name,
                                [&](std::ostream &out) { write_vtu(out, surface, time_value, tip_height); });
    base::write_file_atomically(directory + "/" + basename + ".pvd", [&](std::ostream &out) {
      dealii::DataOutBase::write_pvd_record(out, pvd_records);
    });
  }

  template class PenetratorSurfaceOutput<2>;
  template class PenetratorSurfaceOutput<3>;
} // namespace penetrator::solver
