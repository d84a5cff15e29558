// Measures the Klondike game model on the layouts of a game played forward from a fixed seed
// (each step the last legal move, as the state file tests do): microseconds per call of
// legal_moves, legal_moves and apply of the last legal move, snapshot + restore, the state's JSON
// round trip, and the text and SVG pictures. Prints the median and the 10th and 90th percentiles
// over the repeats of each figure (each repeat times every layout once).
//
//   bench_solitaire [--repeats N] [--seed S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "construe/bench/stats.hpp"
#include "construe/solitaire/klondike.hpp"
#include "construe/solitaire/picture.hpp"
#include "construe/solitaire/state_json.hpp"

namespace {

using namespace construe::solitaire;

std::vector<State> layouts(std::uint64_t seed, int steps) {
  Game g = new_game(seed);
  std::vector<State> out = {g.state};
  for (int i = 0; i < steps; ++i) {
    const std::vector<Move> moves = legal_moves(g.state);
    if (moves.empty() || play(g, moves.back())) break;
    out.push_back(g.state);
  }
  return out;
}

// Microseconds per layout for one pass of op over every layout.
double pass(const std::vector<State>& states, const std::function<std::size_t(const State&)>& op,
            std::size_t& sink) {
  const auto t0 = std::chrono::steady_clock::now();
  for (const State& s : states)
    sink += op(s);
  const std::chrono::duration<double, std::micro> took = std::chrono::steady_clock::now() - t0;
  return took.count() / static_cast<double>(states.size());
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 21;
  std::uint64_t seed = 21;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--seed") == 0) seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  const std::vector<State> states = layouts(seed, 200);
  const std::vector<std::pair<const char*, std::function<std::size_t(const State&)>>> ops = {
      {"legal_moves", [](const State& s) { return legal_moves(s).size(); }},
      {"legal_moves+apply",
       [](const State& s) { return apply(s, legal_moves(s).back()).value().waste.size(); }},
      {"snapshot+restore",
       [](const State& s) { return restore(snapshot(s)).value().stock.size(); }},
      {"json round trip",
       [](const State& s) { return parse_state(state_to_json(s).dump()).value().stock.size(); }},
      {"text_picture", [](const State& s) { return text_picture(s).size(); }},
      {"svg_picture", [](const State& s) { return svg_picture(s).size(); }},
  };
  std::printf("seed %llu, %zu layouts, %d repeats (us per call: median [p10, p90])\n",
              static_cast<unsigned long long>(seed), states.size(), repeats);
  std::size_t sink = 0;
  for (const auto& [name, op] : ops) {
    std::vector<double> us;
    for (int r = 0; r < repeats; ++r)
      us.push_back(pass(states, op, sink));
    std::printf("%-20s %8.2f [%8.2f, %8.2f]\n", name, construe::bench::quantile(us, 0.5),
                construe::bench::quantile(us, 0.1), construe::bench::quantile(us, 0.9));
  }
  std::printf("(checksum %zu)\n", sink);
  return 0;
}
