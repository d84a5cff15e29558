// The dialog loop behind `ecg chat`, without the terminal: one line in (an utterance, a
// `:command` or a `# comment`), one event out with what to show. It keeps the session,
// the tables by language, the application's starting state, the script so far (for
// `:save`), and writes the pictures (--svg) and the HTML transcript (--html) as it goes.
// corpora/demo/README.md describes the commands and the script format.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "construe/app/application.hpp"
#include "construe/dialog/session.hpp"

namespace construe::dialog {

struct ChatConfig {
  std::string lang = "en";  // the language to start in
  std::string table;        // a table file for it instead of the default ("" none)
  // The default table of a language (en, es); the CLI knows where the build put them.
  std::function<std::string(const std::string& lang)> default_table;
  // A fresh application in the task's starting state (at the start, :reset, :lang).
  app::Factory application;
  std::string task;  // the task's name when not the default one, for the replay line
  std::filesystem::path state_file;  // the file the starting state is read from
  bool default_state = true;         // the task's own starting state: the replay line omits it
  std::uint64_t seed = 1;            // the seed the factory was made with, for the replay line
  std::filesystem::path svg_dir;     // write a picture after each command ("" none)
  std::filesystem::path html_file;   // write an HTML transcript ("" none)
};

struct ChatEvent {
  enum class Kind { turn, command, comment };
  Kind kind = Kind::turn;
  std::string line;       // as given
  std::string speaker;    // turns: who answers ("" nobody: the application has no speaker)
  std::string text;       // turns: the reply; commands: what they print; comments: the line
  nlohmann::json record;  // turns: Turn::record(); commands: {"command", "output"}
  std::string picture;    // the SVG file written after this line, if any
};

class Chat {
 public:
  static Result<Chat, Error> create(ChatConfig config);
  ~Chat();
  Chat(Chat&&) noexcept;
  Chat& operator=(Chat&&) noexcept;

  ChatEvent handle(std::string_view line);
  bool finished() const;  // after :quit
  // The lines so far that replay this dialog: a header comment, then every line except
  // :save, :quit and :help.
  std::string script() const;
  // A greeting for people at a terminal: language, state file, objects, how to get help.
  std::string banner() const;
  // The pictures written so far.
  const std::vector<std::filesystem::path>& pictures() const;
  // The first picture or HTML page that could not be written, or "".
  const std::string& write_error() const;
  Session& session();

  struct State;  // opaque: defined in chat.cpp

 private:
  explicit Chat(std::unique_ptr<State> s);
  std::unique_ptr<State> state_;
};

// What `:help` prints, in the words of `replies` (the reply file's `chat help`).
std::string chat_help(const reply::Replies& replies);

}  // namespace construe::dialog
