// `ecg serve`: the workbench as a local web page and a JSON HTTP API (docs/serve.md).
//
//   ecg serve [[LANG=]PREFS ...] [--task NAME] [--port N] [--host ADDR --allow-remote]
//             [--corpus LANG=PATH] [--table LANG=FILE.ecgt] [-w STATE.json] [--poll MS]
//             [--no-watch]
//
// Each PREFS is a grammar, built with the ecgc beside this program and rebuilt when one of
// its files is saved; LANG defaults to the prefs name up to its first '-' (en-robot.prefs
// is "en"). With no grammar named, the project's own English and Spanish grammars of the
// task, and their corpora, are served. The sessions talk to the task's application.
#include <signal.h>
#include <stdlib.h>

#include <filesystem>
#include <iostream>

#include "common.hpp"
#include "construe/serve/http.hpp"
#include "construe/serve/workbench.hpp"
#include "construe/world/world_file.hpp"
#include "tasks.hpp"

namespace construe::cli {

namespace {

namespace fs = std::filesystem;
namespace po = boost::program_options;

constexpr const char* kUsage =
    "ecg serve [[LANG=]PREFS ...] [--task NAME] [--port N] [--host ADDR --allow-remote]\n"
    "          [--corpus LANG=PATH] [--table LANG=FILE.ecgt] [-w STATE.json] [--poll MS]\n"
    "          [--no-watch]";

// "en=path" -> {"en", "path"}; a bare path takes its language from its file name.
std::pair<std::string, std::string> lang_and_path(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq != std::string::npos && eq > 0 && arg.find('/') > eq)
    return {arg.substr(0, eq), arg.substr(eq + 1)};
  const std::string stem = fs::path(arg).stem().string();
  return {stem.substr(0, stem.find('-')), arg};
}

bool is_loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "::1" || host.rfind("127.", 0) == 0 || host == "localhost";
}

// The project's own grammars and corpora of the task, when this program runs from its
// build tree.
std::vector<serve::GrammarSpec> project_grammars(std::string_view task) {
  std::vector<serve::GrammarSpec> out;
  const fs::path source = CONSTRUE_SOURCE_DIR;
  for (const char* lang : {"en", "es"}) {
    const std::string name = std::string(lang) + "-" + std::string(task);
    serve::GrammarSpec g;
    g.lang = lang;
    if (fs::exists(source / "grammars" / name / (name + ".prefs"))) {
      g.prefs = source / "grammars" / name / (name + ".prefs");
      if (fs::exists(source / "corpora" / name)) g.corpus = source / "corpora" / name;
    } else {
      g.table = default_table_path(lang, task);
    }
    out.push_back(std::move(g));
  }
  return out;
}

// How the sessions' applications are made: from the state file (-w, else the task's
// starting state), or from a state a request brings.
serve::TaskSpec task_spec(const Task& task, fs::path state_file) {
  return {task.name,
          [&task, state_file = std::move(state_file)](
              const nlohmann::json& state, std::uint64_t seed) -> Result<app::Factory, Error> {
            if (state.is_null()) return task.open(state_file, seed);
            if (!task.open_json)
              return Error{"the task " + task.name + " takes no state from a request"};
            return task.open_json(state, "world", seed);
          }};
}

struct TempDir {
  fs::path path;
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) fs::remove_all(path, ec);
  }
};

}  // namespace

int run_serve(Args args) {
  std::string host = "127.0.0.1", world_file, task_name(kDefaultTask);
  unsigned short port = 8080;
  bool allow_remote = false, no_watch = false;
  int poll_ms = 300;
  std::vector<std::string> corpora, tables, prefs;
  serve::WorkbenchConfig config;
  po::options_description opts("options");
  opts.add_options()("help,h", "show this help")("port", po::value(&port)->default_value(port),
                                                 "TCP port (0: any free one)")(
      "host", po::value(&host)->default_value(host), "address to listen on (loopback by default)")(
      "allow-remote", po::bool_switch(&allow_remote),
      "allow a --host other than loopback: anyone who reaches it can use the workbench")(
      "corpus", po::value(&corpora)->composing(), "LANG=PATH: the corpus of that grammar")(
      "table", po::value(&tables)->composing(), "LANG=FILE.ecgt: serve a prebuilt table")(
      "task", po::value(&task_name)->default_value(task_name), "the task the sessions talk to")(
      "world,w", po::value(&world_file),
      "the sessions' starting state (default: the task's; the robot's seed scene)")(
      "poll", po::value(&poll_ms)->default_value(poll_ms),
      "milliseconds between looks at the files")("no-watch", po::bool_switch(&no_watch),
                                                 "do not rebuild grammars when their files change")(
      "max-words", po::value(&config.analyzer.max_words)->default_value(config.analyzer.max_words),
      "refuse longer sentences")(
      "timeout", po::value(&config.analyzer.timeout_ms)->default_value(config.analyzer.timeout_ms),
      "milliseconds an analysis may take");
  if (int rc = parse_args(args, opts, prefs, kUsage); rc >= 0) return rc;
  if (!is_loopback(host) && !allow_remote) {
    std::cerr << "ecg serve: --host " << host
              << " is not a loopback address; add --allow-remote to listen there anyway\n";
    return 2;
  }
  if (!is_loopback(host)) {
    std::cerr << "ecg serve: warning: listening on " << host
              << ": anyone who can reach it can analyse sentences, run corpora and read the "
                 "grammar's files\n";
  }
  for (const std::string& p : prefs) {
    auto [lang, path] = lang_and_path(p);
    config.grammars.push_back({lang, fs::absolute(path), {}, {}});
  }
  for (const std::string& t : tables) {
    auto [lang, path] = lang_and_path(t);
    config.grammars.push_back({lang, {}, fs::absolute(path), {}});
  }
  auto task = find_task(task_name);
  if (!task) {
    std::cerr << "ecg serve: " << task.error().message << '\n';
    return 2;
  }
  if (config.grammars.empty()) config.grammars = project_grammars(task_name);
  for (const std::string& c : corpora) {
    auto [lang, path] = lang_and_path(c);
    bool found = false;
    for (serve::GrammarSpec& g : config.grammars)
      if (g.lang == lang) g.corpus = fs::absolute(path), found = true;
    if (!found) {
      std::cerr << "ecg serve: --corpus " << c << ": no grammar for '" << lang << "'\n";
      return 2;
    }
  }
  const fs::path state_path =
      world_file.empty() ? task.value()->default_state(executable_dir()) : fs::path(world_file);
  // The starting state is checked once here, so that a bad file stops the server at once.
  if (auto start = task.value()->open(state_path, 1); !start) {
    std::cerr << "ecg serve: " << start.error().message << '\n';
    return 2;
  }
  config.task = task_spec(*task.value(), state_path);
  // The corpus runs (ecg eval's machinery) run in the starting state when it is a world,
  // else in the robot's seed scene.
  auto world = world::load_world(state_path);
  if (!world) world = world::load_world(world::default_world_path(executable_dir()));
  if (world) config.world = std::move(world).value();
  config.ecgc = fs::path(executable_dir()) / "ecgc";  // beside ecg, never linked
  config.assets = fs::path(executable_dir()) / ".." / "share" / "serve";
  std::string pattern = (fs::temp_directory_path() / "ecg-serve-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) {
    std::cerr << "ecg serve: cannot make a folder for the tables in " << fs::temp_directory_path()
              << '\n';
    return 2;
  }
  TempDir work{pattern};
  config.work_dir = work.path;

  // The signals that stop the server are taken by sigwait below, on this thread only.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  std::cerr << "ecg serve: building the grammars...\n";
  auto bench = serve::Workbench::open(config);
  if (!bench) {
    std::cerr << "ecg serve: " << bench.error().message << '\n';
    return 1;
  }
  serve::Workbench& w = *bench.value();
  if (!no_watch) w.watch(std::chrono::milliseconds(std::max(poll_ms, 20)));
  serve::HttpOptions http;
  http.host = host;
  http.port = port;
  auto server =
      serve::HttpServer::start(http, [&w](const serve::Request& r) { return w.handle(r); });
  if (!server) {
    std::cerr << "ecg serve: " << server.error().message << '\n';
    return 1;
  }
  const bool v6 = host.find(':') != std::string::npos;
  std::cout << "ecg serve: open http://" << (v6 ? "[" + host + "]" : host) << ':'
            << server.value()->port() << "/ (Ctrl-C stops)" << std::endl;
  for (const serve::GrammarSpec& g : config.grammars) {
    std::cout << "  " << g.lang << ": " << (g.prefs.empty() ? g.table : g.prefs).string()
              << (g.corpus.empty() ? "" : ", corpus " + g.corpus.string()) << '\n';
  }
  std::cout << std::flush;
  int sig = 0;
  sigwait(&stop_signals, &sig);
  std::cerr << "ecg serve: stopping\n";
  server.value()->stop();
  return 0;
}

}  // namespace construe::cli
