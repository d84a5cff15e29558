#include "common.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "construe/options/options.hpp"

namespace construe::cli {
namespace po = boost::program_options;

std::string executable_dir() {
  std::error_code ec;
  auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : self.parent_path().string();
}

void add_table_options(po::options_description& opts, TableOptions& t) {
  opts.add_options()("table,t", po::value<std::string>(&t.table),
                     "the construction table (.ecgt) to use")(
      "lang", po::value<std::string>(&t.lang)->default_value("en"),
      "en or es: the default robot grammar of that language");
}

std::string default_table_path(const std::string& lang) {
  return (std::filesystem::path(executable_dir()) / ".." / "share" / (lang + "-robot.ecgt"))
      .lexically_normal()
      .string();
}

std::optional<Table> open_table(const TableOptions& t, std::string_view command) {
  std::string path = t.table;
  if (path.empty()) {
    if (t.lang != "en" && t.lang != "es") {
      std::cerr << "ecg " << command << ": --lang must be en or es (or give a table with -t)\n";
      return std::nullopt;
    }
    path = default_table_path(t.lang);
  }
  auto table = Table::open(path);
  if (!table) {
    std::cerr << "ecg " << command << ": " << table.error().message << '\n';
    return std::nullopt;
  }
  return std::move(table).value();
}

int parse_args(Args args, po::options_description& opts, std::vector<std::string>& positional,
               std::string_view usage) {
  po::variables_map vm;
  const options::Command command{"ecg", usage, "positional", -1};
  if (auto status = options::parse(command, args, opts, vm)) return *status;
  if (vm.count("positional") != 0) positional = vm["positional"].as<std::vector<std::string>>();
  return -1;
}

std::vector<std::string> read_sentences(const std::vector<std::string>& positional,
                                        std::istream& in) {
  if (!positional.empty()) return positional;
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(line);
  }
  return out;
}

}  // namespace construe::cli
