// Helpers shared by the line-oriented readers (.tokens, .ecgmorph, .morph, .mappings, .prefs)
// and the .ont reader: line splitting with every line-end convention, Java's trim(), spans
// from views into the file text, a per-file cap on diagnostics, and the value/chain fields
// that token and inflection-table entries share. Private to ecgc.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ecgc/ast.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/parse.hpp"
#include "ecgc/source.hpp"
#include "lexer.hpp"

namespace ecgc::text_files {

// One physical line without its terminator; `number` is 1-based.
struct Line {
  std::string_view text;
  std::uint32_t number = 0;
};

// Splits text at LF, CR and CR LF, as Java's BufferedReader.readLine does. A final line
// without a terminator is a line; a terminator at the very end does not start another one.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  bool next(Line& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = pos_;
    while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r')
      ++end;
    line.text = text_.substr(pos_, end - pos_);
    line.number = ++number_;
    bool crlf = end + 1 < text_.size() && text_[end] == '\r' && text_[end + 1] == '\n';
    pos_ = end + (crlf ? 2 : end < text_.size() ? 1 : 0);
    return true;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::uint32_t number_ = 0;
};

// Java's String.trim(): every character up to U+0020 counts as blank.
inline bool is_trim_blank(char c) {
  return static_cast<unsigned char>(c) <= 0x20;
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_trim_blank(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && is_trim_blank(s.back()))
    s.remove_suffix(1);
  return s;
}

inline bool is_blank_char(char c) {
  return c == ' ' || c == '\t';
}

inline bool contains(std::string_view s, std::string_view what) {
  return s.find(what) != std::string_view::npos;
}

// Splits `s` at every occurrence of `sep` and trims the pieces (the ICSI readers split at a
// separator with optional blanks around it). `out` is reused to avoid allocations per line.
inline void split_trimmed(std::string_view s, std::string_view sep,
                          std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    std::size_t at = s.find(sep, start);
    if (at == std::string_view::npos) {
      out.push_back(trim(s.substr(start)));
      return;
    }
    out.push_back(trim(s.substr(start, at - start)));
    start = at + sep.size();
  }
}

// Splits at runs of blanks (space, tab and the other characters trim() removes).
inline void split_words(std::string_view s, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_trim_blank(s[i]))
      ++i;
    std::size_t b = i;
    while (i < s.size() && !is_trim_blank(s[i]))
      ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
}

// Offset of the first byte of an invalid UTF-8 sequence, or npos.
inline std::size_t find_invalid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    if (static_cast<unsigned char>(s[i]) < 0x80) {
      ++i;
      continue;
    }
    char32_t cp = 0;
    std::size_t n = decode_utf8(s, i, cp);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

// The length of the invalid run starting at `pos`, so that one report covers it.
inline std::size_t invalid_utf8_run(std::string_view s, std::size_t pos) {
  std::size_t end = pos;
  char32_t cp = 0;
  while (end < s.size() && static_cast<unsigned char>(s[end]) >= 0x80 &&
         decode_utf8(s, end, cp) == 0) {
    ++end;
  }
  return end > pos ? end - pos : 1;
}

// `s` with every byte of an invalid UTF-8 sequence replaced by U+FFFD, which is what Java's
// UTF-8 reader (and so every ICSI reader) makes of such bytes.
inline std::string replace_invalid_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 8);
  std::size_t i = 0;
  while (i < s.size()) {
    char32_t cp = 0;
    std::size_t n = static_cast<unsigned char>(s[i]) < 0x80 ? 1 : decode_utf8(s, i, cp);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
      continue;
    }
    out.append(s.substr(i, n));
    i += n;
  }
  return out;
}

// Reports for one file: spans from views into its text, and at most `limit` diagnostics so
// that a binary or garbage file yields a readable report instead of one line per byte.
class FileReporter {
 public:
  FileReporter(FileId file, std::string_view text, Diagnostics& diags, std::size_t limit = 100)
      : file_(file), text_(text), diags_(diags), limit_(limit) {}

  FileId file() const { return file_; }
  std::string_view text() const { return text_; }

  Span span(std::size_t begin, std::size_t end) const {
    return Span{file_, static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)};
  }
  // `part` must be a view into the file text.
  Span span(std::string_view part) const {
    auto begin = static_cast<std::size_t>(part.data() - text_.data());
    return span(begin, begin + part.size());
  }
  // An empty view still has a position; an empty span at the end of `line` otherwise.
  Span span_at_end(std::string_view line) const { return span(line.substr(line.size())); }
  // The end of the text, on its last line rather than past its final line break.
  Span end_of_text() const {
    std::size_t end = text_.size();
    while (end > 0 && (text_[end - 1] == '\n' || text_[end - 1] == '\r'))
      --end;
    return span(end, end);
  }
  // True once the cap is reached: callers can skip building messages nobody will see.
  bool full() const { return count_ > limit_; }

  // Returns nullptr once the cap is reached (the caller must then not add notes).
  Diagnostic* report(CheckRef check, Span where, std::string message) {
    if (count_ == limit_) {
      ++count_;
      return &diags_.report(check, where,
                            "too many problems in this file; the rest are not reported");
    }
    if (count_ > limit_) return nullptr;
    ++count_;
    return &diags_.report(check, where, std::move(message));
  }
  Diagnostic* report(CheckRef check, std::string_view part, std::string message) {
    return report(check, span(part), std::move(message));
  }

  // Reports invalid UTF-8 in `line`; true when the line is clean.
  bool check_utf8(std::string_view line) {
    std::size_t bad = find_invalid_utf8(line);
    if (bad == std::string_view::npos) return true;
    report("invalid-utf8", line.substr(bad, invalid_utf8_run(line, bad)),
           "bytes that are not valid UTF-8; the line is skipped");
    return false;
  }

  // A byte-order mark is not skipped by the ICSI readers: it becomes part of the first line
  // (a prefs key, a lemma, a section name), which then silently means something else.
  void check_bom() {
    if (!text_.starts_with("\xEF\xBB\xBF")) return;
    report("unknown-character", span(0, 3),
           "a byte-order mark (U+FEFF) starts the file; the ICSI readers take it as part of the "
           "first line: save the file as UTF-8 without BOM");
  }

  // A file holding NUL bytes is not text: one diagnostic instead of one per line.
  bool check_not_binary() {
    std::size_t nul = text_.find('\0');
    if (nul == std::string_view::npos) return true;
    report("unknown-character", span(nul, nul + 1),
           "NUL byte: this is not a text file; nothing is read from it");
    return false;
  }

 private:
  FileId file_;
  std::string_view text_;
  Diagnostics& diags_;
  std::size_t limit_;
  std::size_t count_ = 0;
};

// Refuses a file with a line longer than kMaxLineBytes: one error at the first such line, and
// the caller reads nothing of the file. True when every line is within the bound.
inline bool check_line_lengths(FileId file, const SourceManager& sources, Diagnostics& diags) {
  std::string_view text = sources.text(file);
  std::size_t start = find_overlong_line(text);
  if (start == std::string_view::npos) return true;
  std::size_t end = std::min(text.find_first_of("\r\n", start), text.size());
  auto at = static_cast<std::uint32_t>(start + kMaxLineBytes);
  diags.report("line-too-long", Span{file, at, at + 1},
               "this line is " + std::to_string(end - start) + " bytes long; a line is at most " +
                   std::to_string(kMaxLineBytes) +
                   " bytes (kMaxLineBytes), so nothing of this file is read");
  return false;
}

// is_identifier() with a fast path for plain ASCII names, which is what the large word-form
// dictionaries hold (one call per inflection name, 150,000 calls for the CELEX one).
inline bool is_name(std::string_view s) {
  auto ascii_start = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  auto ascii_continue = [&](char c) {
    return ascii_start(c) || (c >= '0' && c <= '9') || c == '-';
  };
  if (s.empty() || !ascii_start(s.front())) return is_identifier(s);
  for (char c : s.substr(1)) {
    if (!ascii_continue(c)) return is_identifier(s);
  }
  return true;
}

// How to name a character in a message: invisible ones by their code point.
inline std::string describe_character(char32_t cp, std::string_view as_written) {
  if (cp == 0xFEFF) return "a byte-order mark (U+FEFF)";
  if (cp == 0xA0) return "a non-breaking space (U+00A0)";
  if (cp < 0x20 || cp == 0x7F) {
    const char* hex = "0123456789ABCDEF";
    return std::string("control character U+00") + hex[(cp >> 4) & 0xF] + hex[cp & 0xF];
  }
  return "'" + std::string(as_written) + "'";
}

inline std::string in_quotes(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '\'';
  out.append(s.size() > 80 ? s.substr(0, 77) : s);
  if (s.size() > 80) out += "...";
  out += '\'';
  return out;
}

// A slot chain field of a token or inflection-table entry; false (nothing reported) when it
// is not one.
inline bool read_chain(std::string_view field, const FileReporter& where, ast::SlotChain& out) {
  if (!parse_chain_text(field, out.parts)) return false;
  out.span = where.span(field);
  return true;
}

// A value field (`@type`, `"string"`, a schema name), as in a grammar's `<--`. Slot chains
// are refused: the ICSI analyzer crashes on them (ecg-language.md section 10.6, A12).
enum class ValueProblem { None, Malformed, Chain };

inline ValueProblem read_value(std::string_view field, const FileReporter& where, ast::Value& out) {
  if (!parse_value_text(field, out)) return ValueProblem::Malformed;
  if (out.kind == ast::Value::Kind::Chain) return ValueProblem::Chain;
  out.span = where.span(field);
  return ValueProblem::None;
}

inline std::string value_problem_text(ValueProblem p, std::string_view field) {
  if (p == ValueProblem::Chain) {
    return "the value " + in_quotes(field) +
           " is a slot chain; only @type, \"string\" or a schema name can be assigned";
  }
  return "the value " + in_quotes(field) + " is not an @type, a \"string\" or a schema name";
}

}  // namespace ecgc::text_files
