// The JSON forms of a Klondike state (docs/solitaire.md, "State files"), read back with
// every check of validate(): a file that could not arise in a game is refused; and of a move.
#pragma once

#include <nlohmann/json.hpp>
#include <string_view>

#include "construe/solitaire/klondike.hpp"

namespace construe::solitaire {

inline constexpr std::string_view kStateFormat = "construe-klondike-state";
inline constexpr int kStateVersion = 1;
inline constexpr std::size_t kMaxStateBytes = 64 * 1024;

nlohmann::json state_to_json(const State& s);
// The state a JSON value describes, or what is wrong with it (naming the place).
Result<State, Error> state_from_json(const nlohmann::json& j);
// The state of a JSON text of at most kMaxStateBytes bytes.
Result<State, Error> parse_state(std::string_view text);

// A move as data: {"move": "draw"}, {"move": "turn_over", "column": 3} or
// {"move": "cards", "from": "column:2", "to": "foundation:H", "count": 1} (pile_id names).
nlohmann::json move_to_json(const Move& m);
// The move a JSON value describes, or what is wrong with it. Legality is check()'s business.
Result<Move, Error> move_from_json(const nlohmann::json& j);

}  // namespace construe::solitaire
