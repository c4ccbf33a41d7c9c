#include "base/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace penetrator::base
{
  void write_file_atomically(const std::string &path,
                             const std::function<void(std::ostream &)> &write_content)
  {
    const std::string temporary_path = path + ".partial." + std::to_string(::getpid());
    {
      std::ofstream stream(temporary_path, std::ios::binary | std::ios::trunc);
      if (!stream)
        throw std::runtime_error("cannot open '" + temporary_path + "' for writing");
      try
        {
          write_content(stream);
          stream.flush();
          if (!stream)
            throw std::runtime_error("writing '" + temporary_path + "' failed");
        }
      catch (...)
        {
          stream.close();
          std::remove(temporary_path.c_str());
          throw;
        }
    }
    if (std::rename(temporary_path.c_str(), path.c_str()) != 0)
      {
        std::remove(temporary_path.c_str());
        throw std::runtime_error("cannot rename '" + temporary_path + "' to '" + path + "'");
      }
  }
} // namespace penetrator::base
