#pragma once

// Running the penetrator executable as a user does, for the tests of whole
// runs: a scratch directory per test, the command's exit status and output.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace penetrator::testing
{
  namespace fs = std::filesystem;

  inline std::string read(const fs::path &path)
  {
    std::ifstream file(path);
    std::ostringstream content;
    content << file.rdbuf();
    return content.str();
  }

  inline void write(const fs::path &path, const std::string &content)
  {
    std::ofstream(path) << content;
  }

  /** A CSV file as its header and its rows: numbers (NaN for a text field) and the fields as written. */
  struct Table
  {
    std::string header;
    std::vector<std::map<std::string, double>> rows;
    std::vector<std::map<std::string, std::string>> text;
  };

  /**
   * Two tables of the same rows write @p columns alike in every row, to the
   * last digit written (e.g. two runs' depth_vs_impact.csv, row N blow N).
   */
  inline void expect_same_fields(const Table &a, const Table &b, std::initializer_list<const char *> columns)
  {
    ASSERT_EQ(a.text.size(), b.text.size());
    for (std::size_t row = 0; row < a.text.size(); ++row)
      for (const char *column : columns)
        EXPECT_EQ(a.text[row].at(column), b.text[row].at(column)) << "row " << row << ", " << column;
  }

  inline Table read_table(const fs::path &path)
  {
    std::istringstream csv(read(path));
    Table table;
    std::getline(csv, table.header);
    std::vector<std::string> columns;
    {
      std::istringstream names(table.header);
      std::string name;
      while (std::getline(names, name, ','))
        columns.push_back(name);
    }
    std::string line;
    while (std::getline(csv, line))
      {
        std::istringstream fields(line);
        std::string field;
        std::map<std::string, double> row;
        std::map<std::string, std::string> text;
        for (const std::string &column : columns)
          {
            std::getline(fields, field, ',');
            text[column] = field;
            try
              {
                row[column] = std::stod(field);
              }
            catch (const std::invalid_argument &)
              {
                row[column] = std::numeric_limits<double>::quiet_NaN();
              }
          }
        table.rows.push_back(row);
        table.text.push_back(text);
      }
    return table;
  }

  struct RunResult
  {
    int exit_status;
    std::string standard_output;
    std::string standard_error;
  };

  /** A scratch directory per test, removed afterwards, and the executable run in it. */
  class PenetratorRun : public ::testing::Test
  {
  protected:
    void SetUp() override
    {
      const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
      scratch = fs::temp_directory_path() /
                ("penetrator_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
      fs::remove_all(scratch);
      fs::create_directories(scratch);
    }
    void TearDown() override { fs::remove_all(scratch); }

    /** Runs `launcher executable arguments`; launcher is e.g. "mpirun -np 2" or empty. */
    RunResult run(const std::string &arguments, const std::string &launcher = "") const
    {
      const std::string command = launcher + " '" + std::string(PENETRATOR_EXECUTABLE) + "' " + arguments +
                                  " > '" + (scratch / "stdout").string() + "' 2> '" +
                                  (scratch / "stderr").string() + "'";
      const int status = std::system(command.c_str());
      return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(scratch / "stdout"),
              read(scratch / "stderr")};
    }

    /** Writes `content` to scratch/NAME.prm and runs it with its output in scratch/NAME. */
    RunResult run_file(const std::string &content, const std::string &name,
                       const std::string &launcher = "") const
    {
      write(scratch / (name + ".prm"), content);
      return run("--output-directory '" + (scratch / name).string() + "' '" +
                     (scratch / (name + ".prm")).string() + "'",
                 launcher);
    }

    fs::path scratch;
  };
} // namespace penetrator::testing
