// Shared by the hostile-input tests (tests/test_*_hostile.cpp): a fresh scratch folder per
// test, reading a file whole, and the tools run through the test process helper
// (support/process.hpp: an argument vector, no shell, so hostile paths and text reach the
// program as they are).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.hpp"
#include "support/process.hpp"

namespace hostile {

namespace fs = std::filesystem;
using test_support::binary;
using test_support::Ran;

using test_support::slurp;

// A fresh, empty folder for one test.
inline fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("construe_hostile_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// argv[0] (a path, or a name found in PATH) with the rest as its arguments.
inline Ran run(const std::vector<std::string>& argv, const std::string& input = "") {
  return test_support::run(argv.front(), std::vector<std::string>(argv.begin() + 1, argv.end()),
                           input);
}

}  // namespace hostile
