#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace penetrator::base
{
  /**
   * Writes a file so that a reader (or a run interrupted at any moment) sees
   * either the previous complete file or the new complete file, never a
   * partial one: the content goes to a temporary name in the same directory,
   * is flushed, and is then renamed over the target.
   *
   * Throws std::runtime_error naming the file when it cannot be written.
   */
  void write_file_atomically(const std::string &path,
                             const std::function<void(std::ostream &)> &write_content);
} // namespace penetrator::base
