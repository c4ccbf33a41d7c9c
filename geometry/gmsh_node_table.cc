#include "geometry/gmsh_node_table.h"

#include <gmsh.h>
#include <stdexcept>

namespace penetrator::geometry
{
  GmshNodeTable::GmshNodeTable()
  {
    std::vector<std::size_t> tags;
    std::vector<double> coordinates;
    std::vector<double> parametric_coordinates;
    gmsh::model::mesh::getNodes(tags, coordinates, parametric_coordinates, -1, -1, false, false);
    coordinates_by_tag_.reserve(tags.size());
    for (std::size_t i = 0; i < tags.size(); ++i)
      coordinates_by_tag_[tags[i]] = {{coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]}};
  }

  unsigned int GmshNodeTable::index(const std::size_t tag)
  {
    const auto known = index_by_tag_.find(tag);
    if (known != index_by_tag_.end())
      return known->second;
    const auto node = coordinates_by_tag_.find(tag);
    if (node == coordinates_by_tag_.end())
      throw std::logic_error("gmsh element refers to a node the mesh does not have");
    const auto new_index = static_cast<unsigned int>(used_coordinates_.size());
    index_by_tag_.emplace(tag, new_index);
    used_coordinates_.push_back(node->second);
    return new_index;
  }
} // namespace penetrator::geometry
