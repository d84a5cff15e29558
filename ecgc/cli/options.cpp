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
      "no-warnings,w", po::bool_switch(&out.no_warnings), "do not report warnings")(
      "disable", po::value<std::vector<std::string>>(&out.disabled)->composing(),
      "do not report this check id (repeatable; see `ecgc checks`)")(
      "summary", po::bool_switch(&out.summary), "always print the error/warning counts");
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
      if (!find_check(id)) {
        std::cerr << "ecgc: unknown check id '" << id << "' (see `ecgc checks`)\n";
        return 2;
      }
    }
  }
  return -1;
}

void apply_severity_options(Diagnostics& diags, const OutputOptions& out) {
  auto& items = diags.items();
  items.erase(std::remove_if(items.begin(), items.end(),
                             [&](const Diagnostic& d) {
                               if (out.no_warnings && d.severity == Severity::Warning) return true;
                               return std::find(out.disabled.begin(), out.disabled.end(),
                                                d.check) != out.disabled.end();
                             }),
              items.end());
  if (out.warnings_as_errors) {
    for (Diagnostic& d : items)
      d.severity = Severity::Error;
  }
}

}  // namespace ecgc::cli
