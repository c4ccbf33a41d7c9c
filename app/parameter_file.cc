#include "app/parameter_file.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace penetrator::app
{
  namespace
  {
    std::string fold_white_space(const std::string &text)
    {
      std::string folded;
      bool in_space = true; // drops leading white space
      for (const char c : text)
        {
          if (std::isspace(static_cast<unsigned char>(c)))
            {
              if (!in_space)
                folded += ' ';
              in_space = true;
            }
          else
            {
              folded += c;
              in_space = false;
            }
        }
      if (!folded.empty() && folded.back() == ' ')
        folded.pop_back();
      return folded;
    }
  } // namespace

  void read_parameter_file(dealii::ParameterHandler &prm, const std::string &path)
  {
    std::ifstream file(path);
    if (!file)
      throw std::invalid_argument("cannot read the parameter file '" + path + "': " + std::strerror(errno));
    // A directory opens like a file but has no content to read.
    if (std::filesystem::is_directory(path))
      throw std::invalid_argument("cannot read the parameter file '" + path + "': it is a directory");
    std::ostringstream content;
    content << file.rdbuf();
    try
      {
        std::istringstream input(content.str());
        prm.parse_input(input, path);
      }
    catch (const dealii::ExceptionBase &error)
      {
        throw std::invalid_argument("in the parameter file: " + one_line_message(error));
      }
  }

  std::string one_line_message(const std::exception &error)
  {
    if (const auto *deal_ii_error = dynamic_cast<const dealii::ExceptionBase *>(&error))
      {
        std::ostringstream description;
        deal_ii_error->print_info(description);
        return fold_white_space(description.str());
      }
    return fold_white_space(error.what());
  }
} // namespace penetrator::app
