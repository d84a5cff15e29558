// Reading a dialog line by line: through libedit (line editing, history with the arrow
// keys) when standard input is a terminal, else plainly from a stream (pipes, scripts).
#pragma once

#include <istream>
#include <memory>
#include <optional>
#include <string>

namespace construe::dialog {

class LineReader {
 public:
  virtual ~LineReader() = default;
  // The next line without its newline; nothing at the end of the input (Ctrl-D).
  virtual std::optional<std::string> read(const std::string& prompt) = 0;
};

// libedit on the terminal; call only when standard input and output are terminals.
std::unique_ptr<LineReader> terminal_reader();
// Lines of a stream, no prompt.
std::unique_ptr<LineReader> stream_reader(std::istream& in);

}  // namespace construe::dialog
