#include "text.hpp"

#include <algorithm>
#include <filesystem>

#include "construe/text/utf8.hpp"

namespace ecgc::lsp {
namespace {

// The length of the code point at `i` (a byte that does not start well-formed UTF-8 counts
// alone) and its UTF-16 units.
std::uint32_t sequence_length(std::string_view text, std::uint32_t i, std::uint32_t& units) {
  char32_t cp = 0;
  std::size_t len = construe::text::decode_utf8(text, i, cp);
  units = cp > 0xFFFF && len > 0 ? 2 : 1;
  return len == 0 ? 1 : static_cast<std::uint32_t>(len);
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

LineMap::LineMap(std::string_view text, Encoding encoding) : text_(text), encoding_(encoding) {
  starts_.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    if (text[i] == '\n' || text[i] == '\r') starts_.push_back(static_cast<std::uint32_t>(i + 1));
  }
}

std::uint32_t LineMap::line_end(std::uint32_t line) const {
  std::uint32_t end =
      line + 1 < starts_.size() ? starts_[line + 1] : static_cast<std::uint32_t>(text_.size());
  while (end > starts_[line] && (text_[end - 1] == '\n' || text_[end - 1] == '\r'))
    --end;
  return end;
}

Position LineMap::position(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  auto line = static_cast<std::uint32_t>(it - starts_.begin() - 1);
  std::uint32_t begin = starts_[line];
  if (encoding_ == Encoding::Utf8) return {line, offset - begin};
  std::uint32_t units = 0;
  for (std::uint32_t i = begin; i < offset;) {
    std::uint32_t u = 0;
    i += sequence_length(text_, i, u);
    units += u;
  }
  return {line, units};
}

std::uint32_t LineMap::offset(Position p) const {
  if (p.line >= starts_.size()) return static_cast<std::uint32_t>(text_.size());
  std::uint32_t i = starts_[p.line];
  std::uint32_t end = line_end(p.line);
  if (encoding_ == Encoding::Utf8) return std::min(i + p.character, end);
  std::uint32_t units = 0;
  while (i < end && units < p.character) {
    std::uint32_t u = 0;
    i = std::min(i + sequence_length(text_, i, u), end);
    units += u;
  }
  return i;
}

nlohmann::json to_json(Position p) {
  return {{"line", p.line}, {"character", p.character}};
}

nlohmann::json range_json(const LineMap& map, std::uint32_t begin, std::uint32_t end) {
  return {{"start", to_json(map.position(begin))}, {"end", to_json(map.position(end))}};
}

std::optional<Position> position_from_json(const nlohmann::json& j) {
  if (!j.is_object()) return std::nullopt;
  auto line = j.find("line");
  auto character = j.find("character");
  auto valid = [&](auto it) { return it != j.end() && it->is_number_integer() && *it >= 0; };
  if (!valid(line) || !valid(character)) return std::nullopt;
  auto clamp = [](const nlohmann::json& v) {
    return static_cast<std::uint32_t>(std::min<std::uint64_t>(v.get<std::uint64_t>(), 0xfffffff0u));
  };
  return Position{clamp(*line), clamp(*character)};
}

std::optional<std::string> path_from_uri(std::string_view uri) {
  constexpr std::string_view scheme = "file://";
  if (!uri.starts_with(scheme)) return std::nullopt;
  uri.remove_prefix(scheme.size());
  if (!uri.starts_with('/')) return std::nullopt;  // file://host/... is not a local file
  std::string path;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      path += uri[i];
      continue;
    }
    if (i + 2 >= uri.size() || hex_value(uri[i + 1]) < 0 || hex_value(uri[i + 2]) < 0) {
      return std::nullopt;
    }
    path += static_cast<char>(hex_value(uri[i + 1]) * 16 + hex_value(uri[i + 2]));
    i += 2;
  }
  if (path.find('\0') != std::string::npos) return std::nullopt;
  return path;
}

std::string uri_from_path(std::string_view path) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string uri = "file://";
  for (char c : path) {
    auto u = static_cast<unsigned char>(c);
    bool plain = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9') ||
                 std::string_view("-._~/").find(c) != std::string_view::npos;
    if (plain) {
      uri += c;
    } else {
      uri += '%';
      uri += kHex[u >> 4];
      uri += kHex[u & 15];
    }
  }
  return uri;
}

std::string normal_path(std::string_view path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(path), ec);
  if (ec) p = fs::path(path);
  fs::path canonical = fs::weakly_canonical(p, ec);
  return (ec ? p.lexically_normal() : canonical).string();
}

}  // namespace ecgc::lsp
