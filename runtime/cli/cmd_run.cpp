// `ecg run`: runs requests against a task's state (the robot's: a box world) and prints one
// JSON record per request (reply, status, ntuple, and the task's details: the robot's
// actions and world). The requests are sentences or n-tuples:
//
//   ecg run [-t TABLE|--lang en|es] [--task NAME] [-w WORLD.json] [--seed N] [--pretty]
//           [SENTENCE ...]
//   ecg run [-w WORLD.json] [--seed N] [--pretty] --ntuple FILE.json
//
// Sentences come from the arguments or one per line of standard input; they go through a
// dialog session (analyzer, specializer, the task's application), so a clarification
// question is answered by the next line. N-tuples go to the robot's solver directly. FILE holds one
// n-tuple, a JSON array of them, or JSON lines ("-" reads stdin), run in order against one world, a
// fragment answering a clarification.
#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common.hpp"
#include "construe/dialog/session.hpp"
#include "construe/reply/reply.hpp"
#include "construe/solver/run_loop.hpp"
#include "construe/specializer/specializer.hpp"
#include "construe/world/located_json.hpp"
#include "construe/world/sim_world.hpp"
#include "construe/world/world_file.hpp"
#include "tasks.hpp"

namespace construe::cli {

namespace {

namespace po = boost::program_options;

// The n-tuple file's text, or why it cannot be read (bounded like every JSON input).
std::string read_text(const std::string& path, std::string& text) {
  if (path != "-") {
    auto read = world::read_json_file(path);
    if (!read) return read.error().message;
    text = std::move(read).value();
    return "";
  }
  text.assign(world::kMaxJsonBytes + 1, '\0');
  std::cin.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(std::cin.gcount()));
  if (text.size() > world::kMaxJsonBytes)
    return "more than " + std::to_string(world::kMaxJsonBytes) + " bytes on standard input";
  return "";
}

// The world to run in: -w FILE, or the default world.
std::optional<world::SimWorld> open_world(const std::string& file) {
  const std::filesystem::path path =
      file.empty() ? world::default_world_path(executable_dir()) : std::filesystem::path(file);
  auto spec = world::load_world(path);
  if (!spec) {
    std::cerr << spec.error().text() << '\n';
    return std::nullopt;
  }
  auto sim = world::SimWorld::create(spec.value());
  if (!sim) {
    std::cerr << path.string() << ": error: " << sim.error().pointer << ": " << sim.error().message
              << '\n';
    return std::nullopt;
  }
  return std::move(sim).value();
}

void print_usage(std::ostream& out, const po::options_description& opts) {
  out << "usage: ecg run [-t TABLE|--lang en|es] [--task NAME] [-w WORLD.json] [--seed N] "
         "[--pretty]\n"
      << "               [SENTENCE ...]\n"
      << "       ecg run [-w WORLD.json] [--seed N] [--pretty] --ntuple FILE.json\n\n"
      << "Runs sentences (the arguments, or one per line of standard input) or n-tuples (one,\n"
      << "a JSON array, or JSON lines; '-' for stdin) in order against one box world and\n"
      << "prints one JSON record per request.\n\n"
      << opts;
}

}  // namespace

// Sentences through a dialog session with the task's application; one record each.
int run_sentences(const std::vector<std::string>& sentences, const TableOptions& table_opts,
                  const app::Factory& make_application, int indent) {
  auto table = open_table(table_opts, "run");
  if (!table) return 2;
  auto application = make_application();
  if (!application) {
    std::cerr << "ecg run: " << application.error().message << '\n';
    return 2;
  }
  auto session = dialog::Session::create(*table, std::move(application).value());
  if (!session) {
    std::cerr << "ecg run: " << session.error().message << '\n';
    return 2;
  }
  bool any_error = false;
  for (const std::string& s : sentences) {
    nlohmann::json record = session.value().say(s).record();
    any_error = any_error || record.at("status") == "error";
    std::cout << json_text(record, indent) << '\n' << std::flush;
  }
  return any_error ? 1 : 0;
}

int run_run(Args args) {
  po::options_description opts("options");
  TableOptions table_opts;
  opts.add_options()("help,h", "print this help");
  add_table_options(opts, table_opts);
  opts.add_options()("world,w", po::value<std::string>()->default_value(""),
                     "world file (default: the seed scene, share/worlds/default.json)")(
      "ntuple", po::value<std::string>(), "file of n-tuples instead of sentences")(
      "seed", po::value<std::uint64_t>()->default_value(1),
      "seed of the generator that picks among indefinite matches")(
      "pretty", "indent each record (one record is then several lines)")(
      "sentence", po::value<std::vector<std::string>>(), "sentences (else standard input)");
  po::positional_options_description pos;
  pos.add("sentence", -1);
  po::variables_map vm;
  try {
    std::vector<std::string> words(args.begin(), args.end());
    po::store(po::command_line_parser(words).options(opts).positional(pos).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "ecg run: " << e.what() << '\n';
    print_usage(std::cerr, opts);
    return 2;
  }
  if (vm.count("help")) {
    print_usage(std::cout, opts);
    return 0;
  }
  const int indent = vm.count("pretty") ? 2 : -1;
  const std::uint64_t seed = vm["seed"].as<std::uint64_t>();
  if (!vm.count("ntuple")) {
    if (!check_task(table_opts, "run")) return 2;
    const Task& task = *find_task(table_opts.task).value();
    const std::string file = vm["world"].as<std::string>();
    auto factory = task.open(
        file.empty() ? task.default_state(executable_dir()) : std::filesystem::path(file), seed);
    if (!factory) {
      std::cerr << factory.error().message << '\n';
      return 2;
    }
    std::vector<std::string> given;
    if (vm.count("sentence")) given = vm["sentence"].as<std::vector<std::string>>();
    std::vector<std::string> sentences = read_sentences(given, std::cin);
    if (sentences.empty()) {
      std::cerr << "ecg run: nothing to run: give sentences as arguments, one per line on "
                   "standard input, or --ntuple FILE\n";
      return 2;
    }
    return run_sentences(sentences, table_opts, factory.value(), indent);
  }
  auto sim = open_world(vm["world"].as<std::string>());
  if (!sim) return 2;
  const std::string file = vm["ntuple"].as<std::string>();
  std::string text;
  if (std::string why = read_text(file, text); !why.empty()) {
    std::cerr << file << ": error: " << why << '\n';
    return 2;
  }
  auto ntuples = solver::parse_ntuple_text(text);
  if (!ntuples) {
    std::cerr << file << ':' << ntuples.error().line << ": error: " << ntuples.error().message
              << '\n';
    return 2;
  }
  // The replies are worded in the table's language.
  auto table = open_table(table_opts, "run");
  if (!table) return 2;
  const reply::Replies replies = reply::load_replies(*table);
  // The units the n-tuples may name are the grammar's (its templates).
  auto specializer = Specializer::create(*table);
  if (!specializer) {
    std::cerr << "ecg run: " << specializer.error().message << '\n';
    return 2;
  }
  solver::Session session(seed);
  bool any_error = false;
  const request::Units& units = specializer.value().task().units;
  solver::run_ntuples(
      ntuples.value(), units, *sim, session,
      [&](solver::Outcome o) {
        any_error = any_error || o.status == solver::Status::error;
        o.reply = reply::render(replies, o.said);
        std::cout << json_text(solver::to_json(o), indent) << '\n' << std::flush;
      },
      dialog::make_oracle(*table));
  return any_error ? 1 : 0;
}

}  // namespace construe::cli
