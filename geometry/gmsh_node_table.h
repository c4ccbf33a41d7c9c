#pragma once

#include <array>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace penetrator::geometry
{
  /**
   * The nodes of the current gmsh mesh, renumbered compactly in the order the
   * elements that are extracted first use them, so that nodes no extracted
   * element touches (e.g. a circle's centre) never become vertices.
   * Internal to the gmsh-based generators of this folder.
   */
  class GmshNodeTable
  {
  public:
    /** Reads every node of the current gmsh model. Needs an open GmshSession. */
    GmshNodeTable();

    /** Compact index of the gmsh node @p tag, assigned on first use. */
    unsigned int index(std::size_t tag);

    /** Coordinates (x, y, z) of the used nodes, by compact index. */
    const std::vector<std::array<double, 3>> &used_coordinates() const { return used_coordinates_; }

  private:
    std::unordered_map<std::size_t, std::array<double, 3>> coordinates_by_tag_;
    std::unordered_map<std::size_t, unsigned int> index_by_tag_;
    std::vector<std::array<double, 3>> used_coordinates_;
  };
} // namespace penetrator::geometry
