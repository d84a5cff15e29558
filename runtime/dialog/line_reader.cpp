#include "construe/dialog/line_reader.hpp"

#include <editline/readline.h>

#include <clocale>
#include <cstdlib>

namespace construe::dialog {

namespace {

class TerminalReader final : public LineReader {
 public:
  TerminalReader() {
    // libedit reads multibyte input (muévete, ñ) only under a UTF-8 character type;
    // LC_CTYPE alone leaves number formatting alone.
    std::setlocale(LC_CTYPE, "");
    using_history();
  }
  std::optional<std::string> read(const std::string& prompt) override {
    char* raw = readline(prompt.c_str());
    if (!raw) return std::nullopt;
    std::string line(raw);
    std::free(raw);
    // Recalling the same line twice in a row with the up arrow is noise.
    if (line.find_first_not_of(" \t") != std::string::npos) {
      HIST_ENTRY* last =
          history_length > 0 ? history_get(history_base + history_length - 1) : nullptr;
      if (!last || line != last->line) add_history(line.c_str());
    }
    return line;
  }
};

class StreamReader final : public LineReader {
 public:
  explicit StreamReader(std::istream& in) : in_(in) {}
  std::optional<std::string> read(const std::string&) override {
    std::string line;
    if (!std::getline(in_, line)) return std::nullopt;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
  }

 private:
  std::istream& in_;
};

}  // namespace

std::unique_ptr<LineReader> terminal_reader() {
  return std::make_unique<TerminalReader>();
}
std::unique_ptr<LineReader> stream_reader(std::istream& in) {
  return std::make_unique<StreamReader>(in);
}

}  // namespace construe::dialog
