#include "transport.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace ecgc::lsp {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Reads one header line without its CR LF; false at the end of the stream. A line longer
// than kMaxHeaderLine is cut there (the rest is read as further lines).
bool read_line(std::istream& in, std::string& line) {
  line.clear();
  int c = 0;
  while ((c = in.get()) != std::char_traits<char>::eof()) {
    if (c == '\n') break;
    line += static_cast<char>(c);
    if (line.size() >= kMaxHeaderLine) return true;
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return c != std::char_traits<char>::eof() || !line.empty();
}

// The value of a `Content-Length:` header anywhere in `line`, or -1.
long long content_length(const std::string& line) {
  static const std::string kName = "content-length:";
  std::string l = lower(line);
  std::size_t at = l.rfind(kName);
  if (at == std::string::npos) return -1;
  std::size_t i = at + kName.size();
  while (i < l.size() && l[i] == ' ')
    ++i;
  long long value = -1;
  auto [end, ec] = std::from_chars(l.data() + i, l.data() + l.size(), value);
  if (ec != std::errc() || value < 0) return -1;
  while (end != l.data() + l.size() && *end == ' ')
    ++end;
  return end == l.data() + l.size() ? value : -1;
}

void discard(std::istream& in, std::size_t n) {
  char buffer[65536];
  while (n > 0 && in) {
    std::size_t chunk = std::min(n, sizeof buffer);
    in.read(buffer, static_cast<std::streamsize>(chunk));
    n -= static_cast<std::size_t>(in.gcount());
  }
}

}  // namespace

Incoming read_message(std::istream& in, std::size_t max_bytes) {
  Incoming r;
  long long length = -1;
  std::string line;
  std::size_t garbage = 0;
  while (true) {
    if (!read_line(in, line)) {
      r.status = Incoming::Status::End;
      if (garbage > 0) r.problem = std::to_string(garbage) + " line(s) that are not headers";
      return r;
    }
    if (line.empty()) {
      if (length >= 0) break;
      continue;  // a blank line before any Content-Length: skipped
    }
    long long value = content_length(line);
    if (value >= 0) {
      length = value;
    } else if (line.find(':') == std::string::npos || !line.starts_with("Content-")) {
      ++garbage;
    }
  }
  if (static_cast<unsigned long long>(length) > max_bytes) {
    discard(in, static_cast<std::size_t>(length));
    r.status = Incoming::Status::Skipped;
    r.problem = "a message of " + std::to_string(length) + " bytes, over the limit of " +
                std::to_string(max_bytes);
    return r;
  }
  r.body.resize(static_cast<std::size_t>(length));
  in.read(r.body.data(), length);
  if (in.gcount() != length) {
    r.status = Incoming::Status::End;
    r.problem = "the stream ended inside a message (" + std::to_string(in.gcount()) + " of " +
                std::to_string(length) + " bytes)";
    r.body.clear();
    return r;
  }
  r.status = Incoming::Status::Message;
  if (garbage > 0) r.problem = std::to_string(garbage) + " line(s) that are not headers skipped";
  return r;
}

bool nests_deeper_than(std::string_view body, int limit) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < body.size(); ++i) {
    char c = body[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

void write_message(std::ostream& out, const nlohmann::json& message) {
  // Invalid UTF-8 from a file must not make dump() throw: it is replaced.
  std::string body = message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

}  // namespace ecgc::lsp
