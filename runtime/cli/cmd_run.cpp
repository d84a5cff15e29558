// `ecg run`: runs requests against a box world and prints one JSON record per request
// (reply, status, ntuple, actions, world). Today the requests are n-tuples:
//
//   ecg run [-w WORLD.json] [--seed N] [--pretty] --ntuple FILE.json
//
// FILE holds one n-tuple, a JSON array of them, or JSON lines ("-" reads stdin). They
// run in order against one world, so a clarification question is answered by the next
// n-tuple (a fragment). Sentences will come through the analyzer and the specializer and
// then take the same path: solver::run_ntuple() per utterance.
#include <boost/program_options.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "solver/run_loop.hpp"
#include "world/sim_world.hpp"
#include "world/world_file.hpp"

namespace construe::cli {

namespace {

namespace po = boost::program_options;

std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

bool read_text(const std::string& path, std::string& text) {
  std::ostringstream out;
  if (path == "-") {
    out << std::cin.rdbuf();
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    out << in.rdbuf();
  }
  text = out.str();
  return true;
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
  out << "usage: ecg run [-w WORLD.json] [--seed N] [--pretty] --ntuple FILE.json\n\n"
      << "Runs n-tuples (one, a JSON array, or JSON lines; '-' for stdin) in order against\n"
      << "one box world and prints one JSON record per n-tuple.\n\n"
      << opts;
}

}  // namespace

int run_run(Args args) {
  po::options_description opts("options");
  opts.add_options()("help,h", "print this help")(
      "world,w", po::value<std::string>()->default_value(""),
      "world file (default: the seed scene, share/worlds/default.json)")(
      "ntuple", po::value<std::string>(), "file of n-tuples")(
      "seed", po::value<std::uint64_t>()->default_value(1),
      "seed of the generator that picks among indefinite matches")(
      "pretty", "indent each record (one record is then several lines)");
  po::variables_map vm;
  try {
    std::vector<std::string> words(args.begin(), args.end());
    po::store(po::command_line_parser(words).options(opts).run(), vm);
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
  if (!vm.count("ntuple")) {
    std::cerr << "ecg run: --ntuple FILE is required (sentences are not supported yet)\n";
    return 2;
  }
  const std::string file = vm["ntuple"].as<std::string>();
  std::string text;
  if (!read_text(file, text)) {
    std::cerr << file << ": error: cannot open the file\n";
    return 2;
  }
  auto ntuples = solver::parse_ntuple_text(text);
  if (!ntuples) {
    std::cerr << file << ':' << ntuples.error().line << ": error: " << ntuples.error().message
              << '\n';
    return 2;
  }
  auto sim = open_world(vm["world"].as<std::string>());
  if (!sim) return 2;
  solver::Session session(vm["seed"].as<std::uint64_t>());
  const int indent = vm.count("pretty") ? 2 : -1;
  bool any_error = false;
  solver::run_ntuples(ntuples.value(), *sim, session, [&](const nlohmann::json& record) {
    any_error = any_error || record.at("status") == "error";
    std::cout << record.dump(indent) << '\n' << std::flush;
  });
  return any_error ? 1 : 0;
}

}  // namespace construe::cli
