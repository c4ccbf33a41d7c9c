// write_file_atomically: a reader sees the old complete file or the new
// complete one, never a part, and a failed write leaves nothing behind.

#include "base/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;
using penetrator::base::write_file_atomically;

namespace
{
  std::string read(const fs::path &path)
  {
    std::ifstream file(path);
    std::ostringstream content;
    content << file.rdbuf();
    return content.str();
  }

  fs::path scratch_directory()
  {
    const fs::path directory = fs::temp_directory_path() / ("atomic_file_test_" + std::to_string(::getpid()));
    fs::remove_all(directory);
    fs::create_directories(directory);
    return directory;
  }
} // namespace

TEST(AtomicFile, ReplacesTheFileWhole)
{
  const fs::path directory = scratch_directory();
  const fs::path path = directory / "curve.csv";
  write_file_atomically(path.string(), [](std::ostream &out) { out << "old\n"; });
  write_file_atomically(path.string(), [](std::ostream &out) { out << "new\n"; });
  EXPECT_EQ(read(path), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(directory), fs::directory_iterator()), 1);
  fs::remove_all(directory);
}

TEST(AtomicFile, AWriterThatFailsLeavesThePreviousFileAndNoTemporary)
{
  const fs::path directory = scratch_directory();
  const fs::path path = directory / "curve.csv";
  write_file_atomically(path.string(), [](std::ostream &out) { out << "complete\n"; });
  EXPECT_THROW(write_file_atomically(path.string(),
                                     [](std::ostream &out) {
                                       out << "half";
                                       throw std::runtime_error("interrupted");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read(path), "complete\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(directory), fs::directory_iterator()), 1);
  fs::remove_all(directory);
}

TEST(AtomicFile, NamesAnUnwritableFile)
{
  const fs::path path = fs::path("/nonexistent_directory_for_atomic_file_test") / "curve.csv";
  try
    {
      write_file_atomically(path.string(), [](std::ostream &out) { out << "x"; });
      ADD_FAILURE() << "no error";
    }
  catch (const std::runtime_error &error)
    {
      EXPECT_NE(std::string(error.what()).find("curve.csv"), std::string::npos) << error.what();
    }
}
