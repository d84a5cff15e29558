// Pieces the ecg subcommands share: finding and opening a table, reading the sentences to
// work on, argument parsing, and the JSON shapes of analyses.
#pragma once

#include <boost/program_options.hpp>
#include <istream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "construe/analyzer/analysis_json.hpp"
#include "construe/analyzer/analyzer.hpp"
#include "construe/dialog/understand.hpp"
#include "construe/specializer/discourse.hpp"
#include "construe/specializer/specializer.hpp"
#include "construe/table/table.hpp"

namespace construe::cli {

// -t TABLE / --lang en|es / --task NAME, resolved to a path: an explicit -t wins; otherwise
// the table the build installed for the task and language, next to the executable
// (build/share/<lang>-<task>.ecgt). The task is one of cli/tasks.hpp's.
struct TableOptions {
  std::string table;
  std::string lang = "en";
  std::string task = "robot";
};
void add_table_options(boost::program_options::options_description& opts, TableOptions& t);
std::string default_table_path(const std::string& lang, std::string_view task = "robot");
// Whether the task is known; if not, prints why (with the known ones) and returns false.
bool check_task(const TableOptions& t, std::string_view command);
// Opens the table (after check_task); on failure prints the reason and returns nothing.
std::optional<Table> open_table(const TableOptions& t, std::string_view command);

// Parses `args` (options plus free positional words collected in `positional`). Returns -1
// to go on, or the exit status (0 after --help, 2 after a usage error).
int parse_args(Args args, boost::program_options::options_description& opts,
               std::vector<std::string>& positional, std::string_view usage);

// The sentences to process: the positional words, each one sentence, or else one per line
// of standard input (blank lines kept, so that line numbers match).
std::vector<std::string> read_sentences(const std::vector<std::string>& positional,
                                        std::istream& in);

// "" for valid UTF-8; else a description naming the first bad byte, printable as it is
// ("'caf\xe9.txt' is not valid UTF-8 (byte 4 is 0xe9)").
std::string not_utf8(std::string_view text);

// Text for a terminal: line breaks and tabs kept, other control characters (C0, DEL, C1)
// written as \xHH escapes and bytes that are not UTF-8 as U+FFFD, so that input cannot
// drive the terminal.
std::string terminal_text(std::string_view text);

// A JSON record as one line (indent -1) or indented; never throws on bytes that are not
// UTF-8 (they print as U+FFFD).
std::string json_text(const nlohmann::json& j, int indent);

// The records `ecg analyze` and `ecg ntuple` print (shared with `ecg serve`).
using construe::analysis_json;
using construe::tree_json;
using construe::dialog::understand;

// The executable's folder (for the default table and world).
std::string executable_dir();

}  // namespace construe::cli
