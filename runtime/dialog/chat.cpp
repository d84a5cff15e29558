#include "construe/dialog/chat.hpp"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include "construe/dialog/explain.hpp"
#include "construe/reply/reply.hpp"
#include "construe/text/strings.hpp"
#include "html.hpp"

namespace construe::dialog {

using construe::text::trim;

using nlohmann::json;

namespace {

// Writes a file whole, through a temporary name so that a reader never sees half of it.
// Returns "" or why it could not, in the words of `replies` (the system's reason inside);
// a failed write leaves no temporary file behind.
std::string write_file(const reply::Replies& replies, const std::filesystem::path& path,
                       const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return chat_text(replies, "is_folder", {{"file", path.string()}});
  const std::filesystem::path tmp = path.string() + ".tmp";
  bool written = false;
  int error = 0;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out << text;
      written = static_cast<bool>(out.flush());
    }
    if (!written) error = errno != 0 ? errno : EIO;
  }
  if (written) std::filesystem::rename(tmp, path, ec);
  if (written && !ec) return "";
  const std::string why = written ? ec.message() : std::generic_category().message(error);
  std::filesystem::remove(tmp, ec);
  return chat_text(replies, "cannot_write_file", {{"file", path.string()}, {"why", why}});
}

}  // namespace

struct Chat::State {
  ChatConfig config;
  std::map<std::string, std::unique_ptr<Table>> tables;  // by path; sessions refer to them
  std::string lang;
  const Table* table = nullptr;
  std::optional<Session> session;
  std::optional<Turn> last;
  const Table* last_table = nullptr;
  std::vector<std::string> script;
  std::vector<std::filesystem::path> pictures;
  std::optional<HtmlTranscript> html;
  std::string write_error;  // the first picture or page that could not be written
  int turns = 0;
  bool quit = false;
};

namespace {

using State = Chat::State;

Result<const Table*, Error> table_for(State& s, const std::string& lang) {
  std::string path;
  if (lang == s.config.lang && !s.config.table.empty()) {
    path = s.config.table;
  } else if (lang == "en" || lang == "es") {
    path = s.config.default_table ? s.config.default_table(lang) : std::string();
  } else {
    return Error{"unknown language '" + lang + "' (en or es)"};
  }
  auto found = s.tables.find(path);
  if (found != s.tables.end()) return found->second.get();
  auto table = Table::open(path);
  if (!table) return Error{table.error().message};
  auto owned = std::make_unique<Table>(std::move(table).value());
  const Table* t = owned.get();
  s.tables.emplace(path, std::move(owned));
  return t;
}

// A new session in `table`; the application starts afresh, or from `keep` when given.
Result<bool, Error> start_session(State& s, const Table* table, const app::Snapshot* keep) {
  if (!s.config.application) return Error{"a chat needs an application"};
  auto application = s.config.application();
  if (!application) return application.error();
  if (keep) application.value()->restore(*keep);
  auto session = Session::create(*table, std::move(application).value());
  if (!session) return session.error();
  s.session.emplace(std::move(session).value());
  s.table = table;
  return true;
}

// Who answers, as the application says, for the request acted on.
std::string speaker_of(const Turn& t, const app::Application& a) {
  const json& nt = t.outcome.ntuple.is_object() ? t.outcome.ntuple : t.ntuple;
  return a.speaker(t.outcome, nt);
}

// The application's picture of its state now; written when --svg is on.
std::string picture(State& s, const std::string& name, const app::PictureText& text,
                    ChatEvent* ev) {
  if (s.config.svg_dir.empty() && s.config.html_file.empty()) return {};
  std::string svg = s.session->application().picture(s.session->replies(), text);
  if (!s.config.svg_dir.empty()) {
    const std::filesystem::path file = s.config.svg_dir / (name + ".svg");
    if (std::string e = write_file(s.session->replies(), file, svg); e.empty()) {
      s.pictures.push_back(file);
      if (ev) ev->picture = file.string();
    } else if (s.write_error.empty()) {
      s.write_error = e;
    }
  }
  return svg;
}

std::string turn_name(int turn, const char* suffix = "") {
  char buf[48];
  std::snprintf(buf, sizeof buf, "turn-%03d%s", turn, suffix);
  return buf;
}

void save_html(State& s) {
  if (!s.html || s.config.html_file.empty()) return;
  if (std::string e = write_file(s.session->replies(), s.config.html_file, s.html->page());
      !e.empty() && s.write_error.empty()) {
    s.write_error = e;
  }
}

ChatEvent say(State& s, const std::string& line) {
  ChatEvent ev;
  ev.kind = ChatEvent::Kind::turn;
  ev.line = line;
  Turn turn = s.session->say(line);
  ++s.turns;
  ev.speaker = speaker_of(turn, s.session->application());
  ev.text = turn.outcome.reply;
  ev.record = turn.record();
  std::string svg;
  if (turn.outcome.status == app::Status::done) {
    const std::string who = ev.speaker.empty() ? "" : ev.speaker + ": ";
    app::PictureText text{chat_text(s.session->replies(), "turn_caption",
                                    {{"n", std::to_string(s.turns)}, {"line", line}}),
                          who + ev.text};
    svg = picture(s, turn_name(s.turns), text, &ev);
  }
  if (s.html) s.html->add_turn(*s.table, turn, s.session->replies(), ev.speaker, svg);
  s.last = std::move(turn);
  s.last_table = s.table;
  return ev;
}

// A change of the state that is not a turn (:undo, :reset): a picture of the result.
void state_changed(State& s, ChatEvent& ev, const char* suffix, const std::string& what) {
  const std::string caption = chat_text(s.session->replies(), "after_turn",
                                        {{"n", std::to_string(s.turns)}, {"what", what}});
  std::string svg = picture(s, turn_name(s.turns, suffix), {caption, ""}, &ev);
  if (s.html) s.html->add_command(s.session->replies(), ev.line, ev.text);
  if (s.html && !svg.empty()) s.html->add_scene(what, svg);
}

// What the chat says to one of its commands, in the words of the session's table.
std::string said(const State& s, outcome::Kind k, std::string detail = "",
                 std::vector<std::string> names = {}) {
  app::Phrase p;
  p.kind = k;
  p.detail = std::move(detail);
  p.names = std::move(names);
  return reply::render(s.session->replies(), {p});
}

// Switches the table; the reply is in the new table's language.
std::string do_lang(State& s, const std::string& lang) {
  auto table = table_for(s, lang);
  if (!table) return said(s, outcome::Kind::chat_cannot_switch, table.error().message, {lang});
  const app::Snapshot now = s.session->application().snapshot();
  auto started = start_session(s, table.value(), &now);
  if (!started) return said(s, outcome::Kind::chat_cannot_switch, started.error().message, {lang});
  s.lang = lang;
  return said(s, outcome::Kind::chat_switched);
}

std::string script_of(const State& s) {
  std::string out = "# ecg chat script (replay: ecg chat --script FILE";
  if (!s.config.task.empty()) out += " --task " + s.config.task;
  if (!s.config.default_state) out += " -w " + s.config.state_file.string();
  if (!s.config.table.empty()) out += " -t " + s.config.table;
  if (s.config.seed != 1) out += " --seed " + std::to_string(s.config.seed);
  out += ")\n";
  if (s.config.lang != "en" && s.config.table.empty()) out += ":lang " + s.config.lang + "\n";
  for (const std::string& l : s.script)
    out += l + "\n";
  return out;
}

ChatEvent command(State& s, const std::string& line) {
  using K = outcome::Kind;
  ChatEvent ev;
  ev.kind = ChatEvent::Kind::command;
  ev.line = line;
  std::istringstream words(line);
  std::string name, arg;
  words >> name;
  std::getline(words, arg);
  arg = trim(arg);
  bool html_done = false;
  if (name == ":why") {
    ev.text = s.last ? why_text(*s.last_table, *s.last) : said(s, K::chat_nothing_said);
  } else if (name == ":world") {
    ev.text = s.session->application().state_table(s.session->replies());
  } else if (name == ":undo") {
    if (s.session->undo()) {
      ev.text = said(s, K::chat_undone);
      state_changed(s, ev, "-undo", "undone");
      html_done = true;
    } else {
      ev.text = said(s, K::chat_nothing_to_undo);
    }
  } else if (name == ":save") {
    if (arg.empty()) {
      ev.text = said(s, K::chat_which_file);
    } else if (write_file(s.session->replies(), arg, script_of(s)).empty()) {
      ev.text = said(s, K::chat_saved, arg);
    } else {
      ev.text = said(s, K::chat_cannot_write, arg);
    }
  } else if (name == ":help" || name == ":?") {
    ev.text = chat_help(s.session->replies());
  } else if (name == ":quit" || name == ":q" || name == ":exit") {
    ev.text = said(s, K::chat_bye);
    s.quit = true;
  } else if (name == ":lang") {
    ev.text = arg.empty() ? said(s, K::chat_speaking) : do_lang(s, arg);
  } else if (name == ":reset") {
    auto started = start_session(s, s.table, nullptr);
    ev.text =
        started ? said(s, K::chat_reset) : said(s, K::chat_cannot_reset, started.error().message);
    if (started) {
      state_changed(s, ev, "-reset", chat_text(s.session->replies(), "reset_scene"));
      html_done = true;
    }
  } else {
    ev.text = said(s, K::chat_unknown_command, "", {name});
  }
  ev.record = json{{"command", line}, {"output", ev.text}};
  if (s.html && !html_done) s.html->add_command(s.session->replies(), line, ev.text);
  return ev;
}

}  // namespace

Chat::Chat(std::unique_ptr<State> s) : state_(std::move(s)) {}
Chat::~Chat() = default;
Chat::Chat(Chat&&) noexcept = default;
Chat& Chat::operator=(Chat&&) noexcept = default;

Result<Chat, Error> Chat::create(ChatConfig config) {
  auto s = std::make_unique<State>();
  s->config = std::move(config);
  s->lang = s->config.lang;
  auto table = table_for(*s, s->lang);
  if (!table) return table.error();
  if (auto started = start_session(*s, table.value(), nullptr); !started) return started.error();
  if (!s->config.svg_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(s->config.svg_dir, ec);
    if (ec)
      return Error{"cannot make the folder " + s->config.svg_dir.string() + ": " + ec.message()};
  }
  const reply::Replies& words = s->session->replies();
  const TextFields state{{"world", s->config.state_file.filename().string()}};
  if (!s->config.html_file.empty()) s->html.emplace(chat_text(words, "page_title", state));
  app::PictureText start{chat_text(words, "start_caption", state), ""};
  std::string svg = picture(*s, "scene-000", start, nullptr);
  if (s->html && !svg.empty()) s->html->add_scene(chat_text(words, "start_scene"), svg);
  save_html(*s);
  // The first picture and page are written before the dialog starts: a folder or file that
  // cannot be written is an error now, not an empty result at the end.
  if (!s->write_error.empty()) return Error{s->write_error};
  return Chat(std::move(s));
}

ChatEvent Chat::handle(std::string_view raw) {
  State& s = *state_;
  std::string line(raw);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string t(trim(line));
  ChatEvent ev;
  if (!t.empty() && t.front() == '#') {
    ev.kind = ChatEvent::Kind::comment;
    ev.line = line;
    ev.text = line;
    if (s.html) s.html->add_comment(t.substr(1));
  } else if (!t.empty() && t.front() == ':') {
    ev = command(s, t);
  } else {
    ev = say(s, line);
  }
  const std::string name = t.substr(0, t.find_first_of(" \t"));
  const bool replayable =
      ev.kind != ChatEvent::Kind::command || !(name == ":save" || name == ":quit" || name == ":q" ||
                                               name == ":exit" || name == ":help" || name == ":?");
  if (replayable) s.script.push_back(ev.kind == ChatEvent::Kind::command ? t : line);
  save_html(s);
  return ev;
}

bool Chat::finished() const {
  return state_->quit;
}

std::string Chat::script() const {
  return script_of(*state_);
}

std::string Chat::banner() const {
  const State& s = *state_;
  const reply::Replies& words = s.session->replies();
  std::ostringstream o;
  o << chat_text(
           words, "banner",
           {{"language", chat_text(words, "language")}, {"world", s.config.state_file.string()}})
    << '\n';
  for (const std::string& line : s.session->application().banner_lines(words))
    o << line << '\n';
  o << chat_text(words, "hint") << '\n';
  return o.str();
}

const std::vector<std::filesystem::path>& Chat::pictures() const {
  return state_->pictures;
}
const std::string& Chat::write_error() const {
  return state_->write_error;
}
Session& Chat::session() {
  return *state_->session;
}

std::string chat_help(const reply::Replies& replies) {
  return chat_text(replies, "help");
}

}  // namespace construe::dialog
