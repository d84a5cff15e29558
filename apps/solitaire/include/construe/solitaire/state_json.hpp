// The JSON form of a Klondike state (docs/solitaire.md, "State files"), read back with
// every check of validate(): a file that could not arise in a game is refused.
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

}  // namespace construe::solitaire
