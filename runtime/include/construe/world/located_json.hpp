// JSON with source lines: nlohmann-json parses the text, and every value's line is
// recorded by JSON pointer so that a semantic error can name the line of the field.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "construe/world/result.hpp"

namespace construe::world {

struct LocatedJson {
  nlohmann::json value;
  std::map<std::string, int> lines;  // JSON pointer -> 1-based line of its key or value

  // The line of `pointer`, or of its nearest recorded ancestor (1 when none is).
  int line_of(std::string pointer) const;
};

struct JsonSyntaxError {
  int line = 0;
  int column = 0;
  std::string message;  // nlohmann's explanation without its "[json.exception...]" prefix
};

Result<LocatedJson, JsonSyntaxError> parse_located_json(std::string_view text);

// The 1-based line and column of a byte offset in text.
std::pair<int, int> line_and_column(std::string_view text, std::size_t offset);

}  // namespace construe::world
