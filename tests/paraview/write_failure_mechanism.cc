// Writes the closed form's failure mechanism series into an existing run
// directory, from the run's parameter file and its depth_vs_impact.csv
// (impact::write_failure_mechanism_series), for a run made before the blow
// sequence wrote the series itself.
//
//   write_failure_mechanism PARAMETER_FILE RUN_DIRECTORY

#include "impact/finite_element_outputs.h"
#include "impact/parameter_file.h"
#include "impact/run_parameters.h"

#include <deal.II/base/parameter_handler.h>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  using namespace penetrator;

  // The blow and tip depth (its first two columns) of each row of depth_vs_impact.csv.
  std::vector<impact::BlowRecord> read_blows(const std::string &path)
  {
    std::ifstream table(path);
    std::string line;
    if (!std::getline(table, line) || line.rfind("blow,depth_m,", 0) != 0)
      throw std::runtime_error(path + " is missing or is not a depth_vs_impact.csv (blow,depth_m,...)");
    std::vector<impact::BlowRecord> records;
    while (std::getline(table, line))
      {
        std::istringstream fields(line);
        std::string blow, depth;
        std::getline(fields, blow, ',');
        std::getline(fields, depth, ',');
        impact::BlowRecord record;
        record.blow = std::stoul(blow);
        record.depth = std::stod(depth);
        records.push_back(record);
      }
    return records;
  }
} // namespace

int main(int argc, char **argv)
{
  if (argc != 3)
    {
      std::cerr << "usage: " << argv[0] << " PARAMETER_FILE RUN_DIRECTORY\n";
      return 2;
    }
  try
    {
      dealii::ParameterHandler prm;
      impact::declare_run_parameters(prm);
      impact::read_parameter_file(prm, argv[1]);
      impact::RunParameters parameters = impact::parse_run_parameters(prm);
      parameters.output.directory = argv[2];
      impact::write_failure_mechanism_series(parameters,
                                             read_blows(std::string(argv[2]) + "/depth_vs_impact.csv"));
      std::cout << "write_failure_mechanism: wrote " << argv[2] << "/closed_form_failure_mechanism.pvd\n";
      return 0;
    }
  catch (const std::exception &error)
    {
      std::cerr << "write_failure_mechanism: " << impact::one_line_message(error) << "\n";
      return 1;
    }
}
