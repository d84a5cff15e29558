// `ecg version [--task NAME] [--lang L | -t TABLE]`: the version of ecg and of the table
// format it reads, and which table the task's dialog in that language would open, with
// its own format and checksum (a table this program refuses says why).
#include <cinttypes>
#include <cstdio>
#include <iostream>

#include "common.hpp"
#include "construe/table/table.hpp"
#include "construe/table_format.hpp"
#include "construe/version.hpp"

namespace construe::cli {

int run_version(Args args) {
  namespace po = boost::program_options;
  TableOptions table;
  po::options_description opts("options");
  opts.add_options()("help,h", "print this help");
  add_table_options(opts, table);
  std::vector<std::string> rest;
  if (int rc = parse_args(args, opts, rest, "ecg version [--task NAME] [--lang L | -t TABLE]");
      rc >= 0) {
    return rc;
  }
  if (!rest.empty()) {
    std::cerr << "ecg version: takes no arguments\n";
    return 2;
  }
  if (!check_task(table, "version")) return 2;
  std::cout << "ecg " << construe::kVersion << "\ntable format " << format::kFormatVersion << '\n';
  const std::string path =
      table.table.empty() ? default_table_path(table.lang, table.task) : table.table;
  std::cout << "task " << table.task << ", table " << path << ": ";
  auto opened = Table::open(path);
  if (!opened) {
    std::cout << "cannot be used (" << opened.error().message << ")\n";
    return 0;
  }
  char checksum[17];
  std::snprintf(checksum, sizeof checksum, "%016" PRIx64, opened.value().checksum());
  // A table opens only in the format this program reads.
  std::cout << "format " << format::kFormatVersion << ", checksum " << checksum << '\n';
  return 0;
}

}  // namespace construe::cli
