// `ecg chat`: talk to a task's application (the robot by default). On a terminal the lines are read
// with libedit (editing, history); otherwise (a pipe, --script FILE) the dialog is replayed and
// printed as a transcript, or as one JSON record per line with --json. The loop itself is
// dialog::Chat; this file is options and printing.
//
//   ecg chat [-t TABLE|--lang en|es] [--task NAME] [-w WORLD] [--seed N] [--script FILE]
//            [--json] [--svg DIR] [--html FILE]
#include <unistd.h>

#include <fstream>
#include <iostream>

#include "common.hpp"
#include "construe/dialog/chat.hpp"
#include "construe/dialog/explain.hpp"
#include "construe/dialog/line_reader.hpp"
#include "tasks.hpp"

namespace construe::cli {
namespace po = boost::program_options;

namespace {

struct ChatArgs {
  TableOptions table;
  std::string world, script, svg, html;
  std::uint64_t seed = 1;
  bool json = false;
};

// `you`: the prompt the line was typed at; `words`: the replies of the session's language
// now (after a :lang, the new one's).
void print_event(const dialog::ChatEvent& ev, const std::string& you, const reply::Replies& words,
                 bool echo, bool json) {
  using Kind = dialog::ChatEvent::Kind;
  if (json) {
    if (ev.kind != Kind::comment) std::cout << dialog::json_text(ev.record) << '\n';
  } else if (ev.kind == Kind::comment) {
    if (echo) std::cout << ev.text << '\n';
  } else {
    // The line and the reply (which may quote the user's words) reach a terminal: control
    // characters are shown as escapes, never sent as they are.
    if (echo) std::cout << you << ": " << terminal_text(ev.line) << '\n';
    if (ev.kind == Kind::turn && !ev.speaker.empty())
      std::cout << terminal_text(ev.speaker) << ": ";
    std::cout << terminal_text(ev.text);
    if (ev.text.empty() || ev.text.back() != '\n') std::cout << '\n';
    // At the terminal, say where the picture went; a transcript stays the dialog alone.
    if (!echo && !ev.picture.empty())
      std::cout << dialog::chat_text(words, "picture", {{"file", ev.picture}}) << '\n';
  }
  std::cout << std::flush;
}

int talk(dialog::Chat& chat, dialog::LineReader& reader, bool interactive, bool json) {
  if (interactive) std::cout << chat.banner() << std::flush;
  while (!chat.finished()) {
    const std::string you = dialog::chat_text(chat.session().replies(), "you");
    std::optional<std::string> line = reader.read(you + ": ");
    if (!line) break;
    const dialog::ChatEvent ev = chat.handle(*line);
    print_event(ev, you, chat.session().replies(), !interactive, json);
  }
  return 0;
}

}  // namespace

int run_chat(Args args) {
  ChatArgs a;
  po::options_description opts("options");
  opts.add_options()("help,h", "show this help");
  add_table_options(opts, a.table);
  opts.add_options()("world,w", po::value<std::string>(&a.world),
                     "world file (default: the seed scene, share/worlds/default.json)")(
      "seed", po::value<std::uint64_t>(&a.seed)->default_value(1),
      "seed of the generator that picks among indefinite matches")(
      "script", po::value<std::string>(&a.script), "replay the dialog in FILE ('-': stdin)")(
      "json", po::bool_switch(&a.json), "print one JSON record per line instead of a transcript")(
      "svg", po::value<std::string>(&a.svg),
      "write a picture of the room after each command to DIR")(
      "html", po::value<std::string>(&a.html),
      "write an HTML transcript with analyses and pictures");
  std::vector<std::string> positional;
  const char* usage =
      "ecg chat [-t TABLE|--lang en|es] [--task NAME] [-w WORLD] [--seed N] [--script FILE]\n"
      "                [--json] [--svg DIR] [--html FILE]\n"
      "Talk to the task, the robot by default (:help inside lists the commands). Without a\n"
      "terminal, or with --script, the lines are replayed and printed as a transcript.";
  if (int rc = parse_args(args, opts, positional, usage); rc >= 0) return rc;
  if (!positional.empty()) {
    std::cerr << "ecg chat: unexpected argument '" << positional.front()
              << "' (a dialog goes in a script: --script FILE)\n";
    return 2;
  }
  if (!check_task(a.table, "chat")) return 2;
  const Task& task = *find_task(a.table.task).value();
  dialog::ChatConfig config;
  config.lang = a.table.lang;
  config.table = a.table.table;
  config.default_table = [task = task.name](const std::string& lang) {
    return default_table_path(lang, task);
  };
  const std::filesystem::path default_state = task.default_state(executable_dir());
  config.state_file = a.world.empty() ? default_state : std::filesystem::path(a.world);
  config.default_state = config.state_file.filename() == default_state.filename();
  if (task.name != kDefaultTask) config.task = task.name;
  config.seed = a.seed;
  config.svg_dir = a.svg;
  config.html_file = a.html;
  if (config.table.empty() && config.lang != "en" && config.lang != "es") {
    std::cerr << "ecg chat: --lang must be en or es (or give a table with -t)\n";
    return 2;
  }
  // The script is opened before any table is loaded: that it cannot be is a diagnostic of
  // the tool, like a bad option.
  std::ifstream file;
  if (!a.script.empty() && a.script != "-") {
    file.open(a.script, std::ios::binary);
    if (!file) {
      std::cerr << "ecg chat: cannot open the script " << a.script << '\n';
      return 2;
    }
  }
  auto factory = task.open(config.state_file, a.seed);
  if (!factory) {
    std::cerr << "ecg chat: " << factory.error().message << '\n';
    return 2;
  }
  config.application = std::move(factory).value();
  auto chat = dialog::Chat::create(std::move(config));
  if (!chat) {
    std::cerr << "ecg chat: " << chat.error().message << '\n';
    return 2;
  }
  std::unique_ptr<dialog::LineReader> reader;
  const bool interactive = a.script.empty() && isatty(0) && isatty(1);
  if (interactive) {
    reader = dialog::terminal_reader();
  } else if (a.script.empty() || a.script == "-") {
    reader = dialog::stream_reader(std::cin);
  } else {
    reader = dialog::stream_reader(file);
  }
  const int rc = talk(chat.value(), *reader, interactive, a.json);
  if (!chat.value().write_error().empty()) {
    std::cerr << "ecg chat: " << chat.value().write_error() << '\n';
    return 1;
  }
  // What was written, in the words of the language spoken last.
  const reply::Replies& words = chat.value().session().replies();
  if (!a.svg.empty()) {
    const std::string count = std::to_string(chat.value().pictures().size());
    std::cerr << "ecg chat: "
              << dialog::chat_text(words, "pictures_written", {{"count", count}, {"folder", a.svg}})
              << '\n';
  }
  if (!a.html.empty())
    std::cerr << "ecg chat: " << dialog::chat_text(words, "page_written", {{"file", a.html}})
              << '\n';
  return rc;
}

}  // namespace construe::cli
