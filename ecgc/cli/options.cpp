#include "options.hpp"

#include <algorithm>
#include <iostream>

#include "construe/options/options.hpp"
#include "ecgc/checks.hpp"

namespace ecgc::cli {
namespace po = boost::program_options;

void add_output_options(po::options_description& opts, OutputOptions& out) {
  opts.add_options()("help,h", "show this help")(
      "format",
      po::value<std::string>()->default_value("text")->notifier([&](const std::string& f) {
        if (f != "text" && f != "json") {
          throw po::validation_error(po::validation_error::invalid_option_value, "format", f);
        }
        out.json = f == "json";
      }),
      "diagnostics as text (on stderr) or json (on stdout)")(
      "Werror", po::bool_switch(&out.warnings_as_errors), "treat warnings as errors")(
      "strict", po::bool_switch(&out.strict),
      "treat as errors the warnings for input the ICSI reader tolerates")(
      "no-warnings,w", po::bool_switch(&out.no_warnings), "do not report warnings")(
      "disable", po::value<std::vector<std::string>>(&out.disabled)->composing(),
      "do not report this warning's check id (repeatable; see `ecgc checks`; errors cannot be "
      "disabled)")("summary", po::bool_switch(&out.summary),
                   "always print the error/warning counts");
}

int parse_command(Args args, po::options_description& opts, const char* positional_name,
                  std::string& positional) {
  po::variables_map vm;
  const construe::options::Command command{"ecgc", "", positional_name, 1};
  if (auto status = construe::options::parse(command, args, opts, vm)) return *status;
  if (vm.count(positional_name) != 0) positional = vm[positional_name].as<std::string>();
  if (positional.empty()) {
    std::cerr << "ecgc: missing " << positional_name << " argument\n" << opts;
    return 2;
  }
  if (vm.count("disable")) {
    for (const auto& id : vm["disable"].as<std::vector<std::string>>()) {
      const CheckInfo* check = find_check(id);
      if (!check) {
        std::cerr << "ecgc: unknown check id '" << id << "' (see `ecgc checks`)\n";
        return 2;
      }
      // An error means the grammar cannot be built as written; hiding it would leave no
      // table, or a table that does not say what the files say.
      if (check->severity == Severity::Error) {
        std::cerr << "ecgc: '" << id << "' is an error and cannot be disabled; only warnings "
                  << "can (see `ecgc checks`)\n";
        return 2;
      }
    }
  }
  return -1;
}

namespace {

// A warning that --strict makes an error is reported whatever -w says.
bool promoted(const Diagnostic& d, const OutputOptions& out) {
  return out.strict && check_info(d.check).icsi_tolerates;
}

}  // namespace

void apply_severity_options(Diagnostics& diags, const OutputOptions& out) {
  // parse_command has refused ids the catalogue lacks.
  std::vector<CheckId> disabled;
  for (const std::string& id : out.disabled) {
    if (std::optional<CheckId> c = find_check_id(id)) disabled.push_back(*c);
  }
  auto& items = diags.items();
  items.erase(std::remove_if(items.begin(), items.end(),
                             [&](const Diagnostic& d) {
                               if (d.severity == Severity::Error || promoted(d, out)) {
                                 return false;
                               }
                               if (out.no_warnings) return true;
                               return std::find(disabled.begin(), disabled.end(), d.check) !=
                                      disabled.end();
                             }),
              items.end());
  for (Diagnostic& d : items) {
    if (out.warnings_as_errors || promoted(d, out)) d.severity = Severity::Error;
  }
}

}  // namespace ecgc::cli
