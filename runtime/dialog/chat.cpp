#include "construe/dialog/chat.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "construe/dialog/explain.hpp"
#include "construe/dialog/recorder.hpp"
#include "construe/dialog/scene_svg.hpp"
#include "construe/reply/reply.hpp"
#include "construe/text/strings.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "html.hpp"

namespace construe::dialog {

using construe::text::trim;

using nlohmann::json;

namespace {

// For the banner of an interactive chat.
std::string language_name(const std::string& lang) {
  if (lang == "en") return "English";
  if (lang == "es") return "Spanish";
  return lang;
}

std::string pos_text(double x, double y) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.1f, %.1f)", x, y);
  return buf;
}

// Writes a file whole, through a temporary name so that a reader never sees half of it.
// Returns "" or why it could not; a failed write leaves no temporary file behind.
std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return path.string() + " is a folder";
  const std::filesystem::path tmp = path.string() + ".tmp";
  bool written = false;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) {
      out << text;
      written = static_cast<bool>(out.flush());
    }
  }
  if (written) std::filesystem::rename(tmp, path, ec);
  if (written && !ec) return "";
  const std::string why = written ? ec.message() : "cannot write " + tmp.string();
  std::filesystem::remove(tmp, ec);
  return "cannot write " + path.string() + ": " + why;
}

}  // namespace

struct Chat::State {
  ChatConfig config;
  world::WorldSpec spec;
  std::map<std::string, std::unique_ptr<Table>> tables;  // by path; sessions refer to them
  std::string lang;
  const Table* table = nullptr;
  std::optional<Session> session;
  RecordingWorld* recorder = nullptr;  // the session's world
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

// A new session in `table`; the world starts from the file, or from `keep` when given.
Result<bool, Error> start_session(State& s, const Table* table, const world::Snapshot* keep) {
  auto sim = world::SimWorld::create(s.spec);
  if (!sim) return Error{sim.error().pointer + ": " + sim.error().message};
  auto inner = std::make_unique<world::SimWorld>(std::move(sim).value());
  if (keep) inner->restore(*keep);
  auto recording = std::make_unique<RecordingWorld>(std::move(inner));
  RecordingWorld* recorder = recording.get();
  Options options;
  options.seed = s.config.seed;
  auto session = Session::create(*table, std::move(recording), options);
  if (!session) return session.error();
  s.session.emplace(std::move(session).value());
  s.recorder = recorder;
  s.table = table;
  return true;
}

std::string default_robot(world::RobotApi& w) {
  for (const world::ObjectInfo& o : w.objects()) {
    if (o.body == world::BodyKind::robot) return o.name;
  }
  return "robot";
}

// Who answers: the robot the request addressed, else the one that acted, else the first.
std::string speaker_of(const Turn& t, world::RobotApi& w) {
  const json& nt = t.outcome.ntuple.is_object() ? t.outcome.ntuple : t.ntuple;
  if (nt.is_object() && nt.contains("addressee")) {
    const json& a = nt["addressee"];
    if (a.is_object() && a.contains("referent") && a["referent"].is_string()) {
      std::string name = a["referent"].get<std::string>();
      if (w.object(name)) return name;
    }
  }
  if (!t.outcome.actions.empty()) return t.outcome.actions.front().robot;
  return default_robot(w);
}

// Draws the world now with the recorded tracks; writes it when --svg is on.
std::string picture(State& s, const std::string& name, const SceneText& text, ChatEvent* ev) {
  if (s.config.svg_dir.empty() && s.config.html_file.empty()) return {};
  world::RobotApi& w = s.session->world();
  std::string svg = scene_svg(w.room(), w.objects(), s.recorder->tracks(), text);
  if (!s.config.svg_dir.empty()) {
    const std::filesystem::path file = s.config.svg_dir / (name + ".svg");
    if (std::string e = write_file(file, svg); e.empty()) {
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
  if (std::string e = write_file(s.config.html_file, s.html->page());
      !e.empty() && s.write_error.empty()) {
    s.write_error = e;
  }
}

ChatEvent say(State& s, const std::string& line) {
  ChatEvent ev;
  ev.kind = ChatEvent::Kind::turn;
  ev.line = line;
  s.recorder->begin_turn();
  Turn turn = s.session->say(line);
  ++s.turns;
  ev.speaker = speaker_of(turn, s.session->world());
  ev.text = turn.outcome.reply;
  ev.record = turn.record();
  std::string svg;
  if (turn.outcome.status == solver::Status::done) {
    SceneText text{"Turn " + std::to_string(s.turns) + " · you: " + line,
                   ev.speaker + ": " + ev.text};
    svg = picture(s, turn_name(s.turns), text, &ev);
  }
  if (s.html) s.html->add_turn(*s.table, turn, ev.speaker, svg);
  s.last = std::move(turn);
  s.last_table = s.table;
  return ev;
}

// A change of the world that is not a turn (:undo, :reset): a picture of the result.
void world_changed(State& s, ChatEvent& ev, const char* suffix, const std::string& what) {
  std::string svg = picture(s, turn_name(s.turns, suffix),
                            {"After turn " + std::to_string(s.turns) + ": " + what, ""}, &ev);
  if (s.html) s.html->add_command(ev.line, ev.text);
  if (s.html && !svg.empty()) s.html->add_scene(what, svg);
}

// What the chat says to one of its commands, in the words of the session's table.
std::string said(const State& s, outcome::Kind k, std::string detail = "",
                 std::vector<std::string> names = {}) {
  solver::Phrase p = solver::phrase(k);
  p.detail = std::move(detail);
  p.names = std::move(names);
  return reply::render(s.session->replies(), {p});
}

// Switches the table; the reply is in the new table's language.
std::string do_lang(State& s, const std::string& lang) {
  auto table = table_for(s, lang);
  if (!table) return said(s, outcome::Kind::chat_cannot_switch, table.error().message, {lang});
  const world::Snapshot now = s.session->world().snapshot();
  auto started = start_session(s, table.value(), &now);
  if (!started) return said(s, outcome::Kind::chat_cannot_switch, started.error().message, {lang});
  s.lang = lang;
  return said(s, outcome::Kind::chat_switched);
}

std::string script_of(const State& s) {
  std::string out = "# ecg chat script (replay: ecg chat --script FILE";
  if (s.config.world.filename() != "default.json") out += " -w " + s.config.world.string();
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
    ev.text = world_table(s.session->world().objects(), s.session->replies());
  } else if (name == ":undo") {
    if (s.session->undo()) {
      ev.text = said(s, K::chat_undone);
      world_changed(s, ev, "-undo", "undone");
      html_done = true;
    } else {
      ev.text = said(s, K::chat_nothing_to_undo);
    }
  } else if (name == ":save") {
    if (arg.empty()) {
      ev.text = said(s, K::chat_which_file);
    } else if (write_file(arg, script_of(s)).empty()) {
      ev.text = said(s, K::chat_saved, arg);
    } else {
      ev.text = said(s, K::chat_cannot_write, arg);
    }
  } else if (name == ":help" || name == ":?") {
    ev.text = chat_help();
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
      world_changed(s, ev, "-reset", "the world from its file again");
      html_done = true;
    }
  } else {
    ev.text = said(s, K::chat_unknown_command, "", {name});
  }
  ev.record = json{{"command", line}, {"output", ev.text}};
  if (s.html && !html_done) s.html->add_command(line, ev.text);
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
  auto spec = world::load_world(s->config.world);
  if (!spec) return Error{spec.error().text()};
  s->spec = std::move(spec).value();
  auto table = table_for(*s, s->lang);
  if (!table) return table.error();
  if (auto started = start_session(*s, table.value(), nullptr); !started) return started.error();
  if (!s->config.svg_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(s->config.svg_dir, ec);
    if (ec)
      return Error{"cannot make the folder " + s->config.svg_dir.string() + ": " + ec.message()};
  }
  if (!s->config.html_file.empty()) {
    s->html.emplace("Talking to the robot: " + s->config.world.filename().string());
  }
  SceneText start{"The start: " + s->config.world.filename().string(), ""};
  std::string svg = picture(*s, "scene-000", start, nullptr);
  if (s->html && !svg.empty()) s->html->add_scene("The world at the start.", svg);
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
  std::ostringstream o;
  o << "Construe chat, speaking " << language_name(s.lang) << ", in the world "
    << s.config.world.string() << ":\n";
  for (const world::ObjectInfo& obj : s.recorder->objects()) {
    o << "  " << obj.name << ": ";
    if (obj.body == world::BodyKind::robot) {
      o << "robot at " << pos_text(obj.pose.x, obj.pose.y) << ", facing "
        << heading_text(obj.pose.yaw, s.session->replies()) << '\n';
    } else {
      char size[16];
      std::snprintf(size, sizeof size, "%.1f", obj.size);
      o << (obj.color.empty() ? "" : obj.color + " ") << obj.type << ", " << size << " m, at "
        << pos_text(obj.pose.x, obj.pose.y) << '\n';
    }
  }
  o << "Talk to the robot, e.g. \"Robot1, push the blue box East!\" or \"where is the green "
       "box?\".\n:help lists the commands; :quit or Ctrl-D leaves.\n";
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

std::string chat_help() {
  return "Say a request or ask a question, for example:\n"
         "  Robot1, move to the north side of the blue box!\n"
         "  Robot1, push the blue box East!\n"
         "  where is the green box?\n"
         "Commands:\n"
         "  :why         the last analysis: construction tree, SemSpec, n-tuple\n"
         "  :world       the world now, as a table\n"
         "  :undo        put the world back as it was before the last command\n"
         "  :save FILE   write the dialog so far as a script (ecg chat --script FILE replays it)\n"
         "  :lang en|es  speak English or Spanish from now on (the world goes on)\n"
         "  :reset       start again from the world file\n"
         "  :help        this list\n"
         "  :quit        leave (so does Ctrl-D)\n"
         "In a script, a line starting with # is a comment.";
}

}  // namespace construe::dialog
