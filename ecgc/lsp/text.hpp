// Positions and file names as the Language Server Protocol speaks them: `file://` URIs, and
// line/character positions counted in UTF-16 code units (the protocol's default) or in
// bytes (when the client offers "utf-8"), converted to and from ecgc's byte offsets.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ecgc/source.hpp"

namespace ecgc::lsp {

enum class Encoding : std::uint8_t { Utf16, Utf8 };

struct Position {
  std::uint32_t line = 0;       // 0-based
  std::uint32_t character = 0;  // 0-based, in the negotiated encoding
};

// The line starts of one text, for converting offsets both ways.
class LineMap {
 public:
  LineMap(std::string_view text, Encoding encoding);
  Position position(std::uint32_t offset) const;
  // Past the end of a line: the line's end; past the last line: the end of the text.
  std::uint32_t offset(Position p) const;
  std::size_t line_count() const { return starts_.size(); }

 private:
  std::uint32_t line_end(std::uint32_t line) const;  // before the terminator
  std::string_view text_;
  Encoding encoding_;
  std::vector<std::uint32_t> starts_;
};

nlohmann::json to_json(Position p);
nlohmann::json range_json(const LineMap& map, std::uint32_t begin, std::uint32_t end);
// Reads {line, character}; nullopt when either is missing or not a non-negative number.
std::optional<Position> position_from_json(const nlohmann::json& j);

// `file:///a%20b/c.grm` -> `/a b/c.grm`; nullopt for other schemes or a malformed escape.
std::optional<std::string> path_from_uri(std::string_view uri);
std::string uri_from_path(std::string_view path);

// An absolute, normal form of a path, for comparing the names of one file.
std::string normal_path(std::string_view path);

}  // namespace ecgc::lsp
