// Klondike games: deals from seeds (against a committed layout), undo, snapshots, and a whole
// game played to a win by a small depth-first search.
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "construe/solitaire/picture.hpp"
#include "construe/solitaire/state_json.hpp"
#include "test_solitaire_support.hpp"

using namespace solitaire_test;

namespace {

const std::string kDataDir = std::string(CONSTRUE_SOURCE_DIR) + "/tests/data/solitaire/";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Compares with a committed file; a mismatch leaves the actual text in the build folder.
void check_golden(const std::string& name, const std::string& actual) {
  const std::string expected = read_file(kDataDir + name);
  if (expected != actual) {
    const std::string out = std::string(CONSTRUE_BINARY_DIR) + "/solitaire_actual_" + name;
    std::ofstream(out, std::ios::binary) << actual;
    FAIL_CHECK(name << " differs from the committed layout; the actual one is in " << out);
  }
}

std::string key(const State& s) {
  const Snapshot snap = snapshot(s);
  return std::string(snap.bytes.begin(), snap.bytes.end());
}

// The number of face-up cards on top of a column.
std::size_t face_up_run(const Pile& p) {
  std::size_t n = 0;
  while (n < p.size() && p[p.size() - 1 - n].face_up)
    ++n;
  return n;
}

// Moves worth trying, most promising first: turning a card over (then nothing else), cards
// home, whole face-up runs between columns (unless a king already at the bottom would only
// change columns), the waste to a column, and drawing last.
std::vector<Move> candidate_moves(const State& s) {
  std::vector<Move> turns, home, runs, waste, draws;
  for (const Move& m : legal_moves(s)) {
    if (m.kind == MoveKind::turn_over) {
      turns.push_back(m);
    } else if (m.kind == MoveKind::draw) {
      draws.push_back(m);
    } else if (m.to.kind == PileKind::foundation) {
      home.push_back(m);
    } else if (m.from.kind == PileKind::waste) {
      waste.push_back(m);
    } else if (m.from.kind == PileKind::tableau) {
      const Pile& from = pile(s, m.from);
      const bool whole_run = m.count == face_up_run(from);
      const bool king_at_bottom = m.count == from.size() && pile(s, m.to).empty();
      if (whole_run && !king_at_bottom) runs.push_back(m);
    }
  }
  if (!turns.empty()) return {turns.front()};
  std::vector<Move> out = home;
  out.insert(out.end(), runs.begin(), runs.end());
  out.insert(out.end(), waste.begin(), waste.end());
  out.insert(out.end(), draws.begin(), draws.end());
  return out;
}

// Depth-first search for a winning line, visiting each layout once within a budget. The
// path is kept on the heap: a line with many draws runs thousands of moves deep.
struct Search {
  std::unordered_set<std::string> seen;
  std::vector<Move> line;
  std::size_t budget = 0;

  struct Frame {
    State state;
    std::vector<Move> moves;
    std::size_t next = 0;
  };

  bool win_from(const State& start) {
    std::vector<Frame> path;
    seen.insert(key(start));
    path.push_back({start, candidate_moves(start)});
    while (!path.empty()) {
      Frame& top = path.back();
      if (top.next == top.moves.size()) {
        path.pop_back();
        if (!line.empty()) line.pop_back();
        continue;
      }
      const Move m = top.moves[top.next++];
      State child = apply(top.state, m).value();
      if (is_won(child)) {
        line.push_back(m);
        return true;
      }
      if (seen.size() >= budget || !seen.insert(key(child)).second) continue;
      line.push_back(m);
      std::vector<Move> moves = candidate_moves(child);
      path.push_back({std::move(child), std::move(moves)});
    }
    return false;
  }
};

// A seed the search wins after some backtracking (544 layouts), found by trying seeds in order.
constexpr std::uint64_t kWinningSeed = 14;

}  // namespace

TEST_CASE("solitaire deal: a seed gives the committed layout on every platform", "[solitaire]") {
  const State s = deal(2026);
  check_golden("deal_seed_2026.json", state_to_json(s).dump(1) + "\n");
  check_golden("deal_seed_2026.txt", text_picture(s));
  CHECK(deal(2026) == s);
  CHECK_FALSE(deal(2027) == s);
  CHECK(deal(2026, DrawCount::three).tableau == s.tableau);
}

TEST_CASE("solitaire deal: the Klondike layout, every card once", "[solitaire]") {
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    const State s = deal(seed);
    REQUIRE(validate(s));
    CHECK(s.stock.size() == 24);
    CHECK(s.waste.empty());
    for (std::size_t c = 0; c < s.tableau.size(); ++c) {
      REQUIRE(s.tableau[c].size() == c + 1);
      for (std::size_t i = 0; i < c; ++i)
        CHECK_FALSE(s.tableau[c][i].face_up);
      CHECK(s.tableau[c].back().face_up);
    }
  }
}

TEST_CASE("solitaire shuffle: every card reaches every place about equally often", "[solitaire]") {
  std::array<int, kDeckSize> ace_of_clubs_at{};
  constexpr int kSeeds = 5200;  // 100 per place on average
  for (int seed = 0; seed < kSeeds; ++seed) {
    const auto deck = shuffled_deck(static_cast<std::uint64_t>(seed));
    for (std::size_t i = 0; i < deck.size(); ++i) {
      if (deck[i] == Card{Suit::clubs, Rank::ace}) ++ace_of_clubs_at[i];
    }
  }
  for (int count : ace_of_clubs_at) {
    CHECK(count > 55);
    CHECK(count < 145);
  }
  std::mt19937_64 gen(7);
  for (std::uint64_t bound : {1ULL, 2ULL, 3ULL, 52ULL, 1ULL << 63}) {
    for (int i = 0; i < 100; ++i)
      CHECK(bounded_draw(gen, bound) < bound);
  }
}

TEST_CASE("solitaire undo: any number of steps back restores each earlier state exactly",
          "[solitaire]") {
  Game g = new_game(11);
  std::vector<State> seen = {g.state};
  for (std::size_t step = 0; step < 60; ++step) {
    const std::vector<Move> moves = legal_moves(g.state);
    REQUIRE_FALSE(moves.empty());
    REQUIRE_FALSE(play(g, moves[(step * 7) % moves.size()]));
    seen.push_back(g.state);
  }
  REQUIRE(g.history.size() == 60);
  for (std::size_t back = seen.size() - 1; back > 0; --back) {
    REQUIRE(undo(g));
    CHECK(g.state == seen[back - 1]);
  }
  CHECK_FALSE(undo(g));
  CHECK(g.state == deal(11));
}

TEST_CASE("solitaire a refused move changes nothing and leaves nothing to undo", "[solitaire]") {
  Game g = new_game(5);
  const State before = g.state;
  const std::optional<Refusal> why = play(g, cards_move(waste_pile(), col(0)));
  CHECK(why == Refusal::empty_pile);
  CHECK(g.state == before);
  CHECK(g.history.empty());
}

TEST_CASE("solitaire snapshots: 66 bytes that restore the state, hostile bytes refused",
          "[solitaire]") {
  Game g = new_game(9, DrawCount::three);
  for (int i = 0; i < 5; ++i)
    REQUIRE_FALSE(play(g, draw_move()));
  const Snapshot snap = snapshot(g.state);
  CHECK(sizeof(snap.bytes) == 66);
  CHECK(restore(snap).value() == g.state);

  Snapshot sizes = snap;
  sizes.bytes[1] += 1;  // 53 cards
  CHECK_FALSE(restore(sizes));
  Snapshot twice = snap;
  twice.bytes[20] = twice.bytes[21];
  CHECK_FALSE(restore(twice));
  Snapshot no_card = snap;
  no_card.bytes[30] = 0x7F;
  CHECK(restore(no_card).error().message == "a snapshot byte names no card");
  State odd = g.state;
  odd.stock.front().card.rank = static_cast<Rank>(14);
  CHECK(validate(odd).error().message == "a card that is not in the deck");
  Snapshot draw = snap;
  draw.bytes[0] = 2;
  CHECK(restore(draw).error().message == "the draw count must be 1 or 3");
}

TEST_CASE("solitaire a whole game from a seed, played to a win and undone to the deal",
          "[solitaire]") {
  Search search;
  search.budget = 20000;
  REQUIRE(search.win_from(deal(kWinningSeed)));
  INFO("layouts searched: " << search.seen.size() << ", moves: " << search.line.size());

  Game g = new_game(kWinningSeed);
  for (const Move& m : search.line) {
    REQUIRE_FALSE(play(g, m));
    REQUIRE(validate(g.state));
  }
  CHECK(is_won(g.state));
  for (const Pile& f : g.state.foundations)
    CHECK(f.size() == 13);
  while (undo(g)) {
  }
  CHECK(g.state == deal(kWinningSeed));
}
