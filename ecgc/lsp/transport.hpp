// The base protocol of LSP: messages framed by a `Content-Length` header, over a byte
// stream. Reading is bounded and resynchronises after garbage: a header line that is not a
// header is skipped (a `Content-Length:` inside it is still found, since a body shorter
// than its announced length leaves the next header glued to its tail), and a message
// announced larger than the limit is read past without being kept.
#pragma once

#include <cstddef>
#include <istream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>

namespace ecgc::lsp {

// The largest message body kept: a 4 MB word-form dictionary opened in an editor, escaped
// as JSON, fits; anything larger is skipped.
inline constexpr std::size_t kMaxMessageBytes = 24u << 20;
inline constexpr std::size_t kMaxHeaderLine = 4096;

struct Incoming {
  enum class Status : std::uint8_t { Message, Skipped, End };
  Status status = Status::End;
  std::string body;     // Message: the body
  std::string problem;  // Skipped (and End after garbage): what was wrong, for the log
};

Incoming read_message(std::istream& in, std::size_t max_bytes = kMaxMessageBytes);

// Messages nest far less deeply; a deeper one is refused before it is parsed (building and
// freeing a million nested arrays would overflow the stack).
inline constexpr int kMaxNesting = 128;

// Whether a JSON text nests arrays and objects deeper than `limit` (strings skipped).
bool nests_deeper_than(std::string_view body, int limit);

// Writes one framed message and flushes.
void write_message(std::ostream& out, const nlohmann::json& message);

}  // namespace ecgc::lsp
