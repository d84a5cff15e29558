// JSON with source lines: nlohmann-json parses the text, and every value's line is
// recorded by JSON pointer so that a semantic error can name the line of the field.
// The text is untrusted (world files, n-tuples given to `ecg run`, corpus expectations), so
// the parse is bounded: at most kMaxJsonBytes of text and kMaxJsonDepth levels of nesting,
// checked while reading so that a hostile file fails at once; a key given twice in one
// object is refused (nlohmann would keep the last one silently).
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "construe/world/result.hpp"

namespace construe::world {

inline constexpr std::size_t kMaxJsonBytes = 4 * 1024 * 1024;
inline constexpr int kMaxJsonDepth = 64;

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

// Reads a JSON file whole, refusing at once what is not a regular file (a FIFO would block)
// and what is over kMaxJsonBytes; the error says why ("cannot open the file", ...).
Result<std::string, Error> read_json_file(const std::filesystem::path& path);

// The 1-based line and column of a byte offset in text.
std::pair<int, int> line_and_column(std::string_view text, std::size_t offset);

}  // namespace construe::world
