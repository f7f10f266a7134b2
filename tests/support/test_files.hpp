#pragma once
// Files a test writes go into a directory of the test's own: ctest runs the
// tests in parallel, and two tests writing one file would race.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace test_files {

inline std::string dir() {
  const std::string d =
      ::testing::TempDir() + "kitewake_" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "/";
  std::filesystem::create_directories(d);
  return d;
}

// Writes `text` to `name` in this test's directory and returns the path.
inline std::string write(const std::string& name, const std::string& text) {
  std::ofstream(dir() + name) << text;
  return dir() + name;
}

}  // namespace test_files
