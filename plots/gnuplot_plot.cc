#include "plots/gnuplot_plot.h"

#include "base/atomic_file.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace penetrator::plots
{
  namespace
  {
    // Single-quoted for the shell: directory names may hold spaces.
    std::string shell_quoted(const std::string &text)
    {
      std::string quoted = "'";
      for (const char c : text)
        quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
      return quoted + "'";
    }
  } // namespace

  std::string run_gnuplot_script(const std::string &output_directory, const std::string &name,
                                 const std::string &format,
                                 const std::function<void(std::ostream &)> &write_plot_commands)
  {
    if (format == "none")
      return "plot: not requested (Output/Plot format = none)";
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
      return "plot: skipped, gnuplot is not installed (Debian package gnuplot-nox; scripts/setup.sh installs "
             "it)";

    const std::filesystem::path directory(output_directory);
    const std::string image = name + "." + format, partial_image = image + ".partial";
    const std::string script = name + ".gp", log = name + "_gnuplot.log";
    const std::string terminal = format == "svg" ? "svg size 900,600 dynamic" : "pngcairo size 900,600";
    base::write_file_atomically((directory / script).string(), [&](std::ostream &out) {
      out << "# Regenerate with: gnuplot " << script << "\n"
          << "set terminal " << terminal << "\n"
          << "if (!exists('output_file')) output_file = '" << image << "'\n"
          << "set output output_file\n"
          << "set datafile separator ','\n";
      write_plot_commands(out);
    });

    const std::string command = "cd " + shell_quoted(output_directory) + " && gnuplot -e \"output_file='" +
                                partial_image + "'\" " + script + " > " + log + " 2>&1";
    if (std::system(command.c_str()) != 0)
      throw std::runtime_error("gnuplot failed on " + (directory / script).string() + ", see " +
                               (directory / log).string());
    std::filesystem::remove(directory / log);
    std::filesystem::rename(directory / partial_image, directory / image);
    return "plot: " + (directory / image).string();
  }
} // namespace penetrator::plots
