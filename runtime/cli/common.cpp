#include "common.hpp"

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "construe/options/options.hpp"
#include "construe/text/utf8.hpp"
#include "tasks.hpp"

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
      "en or es: the default grammar of that language for the task")(
      "task", po::value<std::string>(&t.task)->default_value(std::string(kDefaultTask)),
      "the task the dialog is for (robot)");
}

std::string default_table_path(const std::string& lang, std::string_view task) {
  const std::string file = lang + "-" + std::string(task) + ".ecgt";
  return (std::filesystem::path(executable_dir()) / ".." / "share" / file)
      .lexically_normal()
      .string();
}

bool check_task(const TableOptions& t, std::string_view command) {
  auto task = find_task(t.task);
  if (!task) std::cerr << "ecg " << command << ": " << task.error().message << '\n';
  return static_cast<bool>(task);
}

std::optional<Table> open_table(const TableOptions& t, std::string_view command) {
  if (!check_task(t, command)) return std::nullopt;
  std::string path = t.table;
  if (path.empty()) {
    if (t.lang != "en" && t.lang != "es") {
      std::cerr << "ecg " << command << ": --lang must be en or es (or give a table with -t)\n";
      return std::nullopt;
    }
    path = default_table_path(t.lang, t.task);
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

std::string not_utf8(std::string_view text) {
  const std::size_t pos = construe::text::first_invalid_utf8(text);
  if (pos == std::string_view::npos) return "";
  std::string shown;
  for (const char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b >= 0x20 && b < 0x7f) {
      shown += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", b);
      shown += hex;
    }
  }
  char at[80];
  std::snprintf(at, sizeof at, " is not valid UTF-8 (byte %zu is 0x%02x)", pos,
                static_cast<unsigned>(static_cast<unsigned char>(text[pos])));
  return "'" + shown + "'" + at;
}

std::string terminal_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t pos = 0; pos < text.size();) {
    char32_t cp = 0;
    const std::size_t n = construe::text::decode_utf8(text, pos, cp);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      ++pos;
      continue;
    }
    if ((cp < 0x20 && cp != '\n' && cp != '\t') || (cp >= 0x7f && cp < 0xa0)) {
      char hex[12];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(cp));
      out += hex;
    } else {
      out.append(text.substr(pos, n));
    }
    pos += n;
  }
  return out;
}

std::string json_text(const nlohmann::json& j, int indent) {
  // Input text is kept as given, so a sentence that is not UTF-8 reaches the JSON: its bad
  // bytes are printed as U+FFFD (the record's error names the byte) instead of throwing.
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace construe::cli
