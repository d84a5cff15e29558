#include "lexer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <optional>
#include <string>

#include "ecgc/parse.hpp"

namespace ecgc {
namespace {

struct Keyword {
  std::string_view text;
  Tok kind;
};

constexpr std::array kKeywords{
    Keyword{"schema", Tok::KwSchema},
    Keyword{"feature", Tok::KwFeature},
    Keyword{"semantic", Tok::KwSemantic},
    Keyword{"construction", Tok::KwConstruction},
    Keyword{"general", Tok::KwGeneral},
    Keyword{"abstract", Tok::KwGeneral},
    Keyword{"map", Tok::KwMap},
    Keyword{"situation", Tok::KwSituation},
    Keyword{"subcase", Tok::KwSubcase},
    Keyword{"of", Tok::KwOf},
    Keyword{"roles", Tok::KwRoles},
    Keyword{"evokes", Tok::KwEvokes},
    Keyword{"as", Tok::KwAs},
    Keyword{"constructional", Tok::KwConstructional},
    Keyword{"constituents", Tok::KwConstituents},
    Keyword{"optional", Tok::KwOptional},
    Keyword{"extraposed", Tok::KwExtraposed},
    Keyword{"form", Tok::KwForm},
    Keyword{"meaning", Tok::KwMeaning},
    Keyword{"constraints", Tok::KwConstraints},
    Keyword{"ignore", Tok::KwIgnore},
    Keyword{"before", Tok::KwBefore},
    Keyword{"meets", Tok::KwMeets},
    Keyword{"package", Tok::KwPackage},
    Keyword{"import", Tok::KwImport},
};

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

Tok keyword_kind(std::string_view word) {
  for (const Keyword& k : kKeywords) {
    if (iequals(k.text, word)) return k.kind;
  }
  return Tok::Ident;
}

// Whether `t` starts a definition as grammar files are laid out: `schema` or `construction`
// first on its line, or after `general`/`abstract` or `feature`/`semantic`. Prose in a
// comment often says "schema" or "construction"; it should not count as a lost definition.
bool begins_definition(std::string_view text, const Token& t) {
  if (t.kind != Tok::KwSchema && t.kind != Tok::KwConstruction) return false;
  std::size_t line_start = t.span.begin;
  while (line_start > 0 && text[line_start - 1] != '\n' && text[line_start - 1] != '\r') {
    --line_start;
  }
  std::string_view before = text.substr(line_start, t.span.begin - line_start);
  std::size_t b = before.find_first_not_of(" \t");
  if (b == std::string_view::npos) return true;
  std::size_t e = before.find_last_not_of(" \t");
  std::string_view word = before.substr(b, e - b + 1);
  if (t.kind == Tok::KwConstruction) return iequals(word, "general") || iequals(word, "abstract");
  return iequals(word, "feature") || iequals(word, "semantic");
}

constexpr std::size_t kMaxLexErrorsPerFile = 50;

class Lexer {
 public:
  // `counting` lexers only look for the definitions an open comment hides: they read on
  // after an unterminated `/*` of their own instead of scanning its rest again (which made a
  // file of many `/*` quadratic and recursed once per `/*`).
  Lexer(FileId file, std::string_view text, Diagnostics& diags, bool counting = false)
      : file_(file), text_(text), diags_(diags), counting_(counting) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      skip_blanks_and_comments();
      if (pos_ >= text_.size()) break;
      Token t;
      if (lex_token(t)) out.push_back(t);
    }
    Token end;
    end.kind = Tok::End;
    end.span = Span{file_, static_cast<std::uint32_t>(text_.size()),
                    static_cast<std::uint32_t>(text_.size())};
    out.push_back(end);
    return out;
  }

 private:
  Span span(std::size_t b, std::size_t e) const {
    return Span{file_, static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(e)};
  }

  void error(CheckRef check, std::size_t b, std::size_t e, std::string message) {
    if (++errors_ > kMaxLexErrorsPerFile) {
      if (errors_ == kMaxLexErrorsPerFile + 1) {
        diags_.report(check, span(b, e), "too many lexical errors in this file; stopping here");
      }
      return;
    }
    diags_.report(check, span(b, e), std::move(message));
  }

  bool at(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }

  void skip_blanks_and_comments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (at("//")) {
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r')
          ++pos_;
      } else if (at("/*")) {
        skip_block_comment();
      } else {
        return;
      }
    }
  }

  void skip_block_comment() {
    std::size_t start = pos_;
    pos_ += 2;
    if (counting_ && start > unclosed_from_) return;  // no `*/` follows: known already
    while (pos_ < text_.size()) {
      if (at("*/")) {
        pos_ += 2;
        return;
      }
      if (at("/*")) {
        error("nested-comment", pos_, pos_ + 2,
              "'/*' inside a block comment: comments do not nest, the first '*/' ends it");
      }
      ++pos_;
    }
    if (!counting_) {
      report_unterminated_comment(start);
    } else {
      pos_ = start + 2;  // counting what an open comment hides: read on past a second `/*`
      unclosed_from_ = start;
    }
  }

  // An open comment hides everything after it; say how much, and whether definitions hide
  // there. The ICSI reader refuses the file ("Unclosed comment") only when a hidden line ends
  // with `*`; otherwise it silently drops the rest of the file, and so does ecgc, warning.
  // Reported past the per-file limit too: it is at most one, and the one that matters.
  void report_unterminated_comment(std::size_t start) {
    std::string_view rest = text_.substr(start);
    std::size_t lines = static_cast<std::size_t>(std::count(rest.begin(), rest.end(), '\n'));
    std::vector<Token> hidden;
    {
      Diagnostics scratch;
      Lexer inner(file_, rest.substr(2), scratch, true);
      hidden = inner.run();
    }
    std::size_t definitions = 0;
    std::string_view inner_text = rest.substr(2);
    for (const Token& t : hidden) {
      if (begins_definition(inner_text, t)) ++definitions;
    }
    std::string lost = std::to_string(lines) + (lines == 1 ? " line, " : " lines, ") +
                       std::to_string(definitions) +
                       (definitions == 1 ? " definition" : " definitions");
    if (std::optional<std::size_t> star = line_ending_in_star(inner_text)) {
      auto& d = diags_.report("unterminated-comment", span(start, start + 2),
                              "unterminated block comment swallows the rest of the file (" + lost +
                                  "); the ICSI reader refuses the file (\"Unclosed "
                                  "comment\") because a line inside it ends with '*'");
      std::size_t at = start + 2 + *star;
      d.notes.push_back({span(at, at + 1), "this line inside the comment ends with '*'"});
    } else if (definitions > 0) {
      diags_.report("comment-swallows-definitions", span(start, start + 2),
                    "unterminated block comment swallows the rest of the file (" + lost +
                        " lost, as the ICSI reader loses them); close it with '*/'");
    } else {
      diags_.report("unterminated-comment-at-eof", span(start, start + 2),
                    "block comment is never closed; it runs to the end of the file");
    }
  }

  // The offset in `text` of the last character of the first line that ends with `*`.
  static std::optional<std::size_t> line_ending_in_star(std::string_view text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      bool line_end = text[i] == '\n' || text[i] == '\r';
      if (line_end && i > 0 && text[i - 1] == '*') return i - 1;
    }
    if (!text.empty() && text.back() == '*') return text.size() - 1;
    return std::nullopt;
  }

  bool lex_token(Token& t) {
    std::size_t b = pos_;
    auto c = static_cast<unsigned char>(text_[pos_]);
    t.kind = Tok::End;
    if (c == '"') return lex_string(t);
    if (c == '@') return lex_ext_ident(t);
    if (std::isdigit(c) || (c == '.' && pos_ + 1 < text_.size() &&
                            std::isdigit(static_cast<unsigned char>(text_[pos_ + 1])))) {
      while (pos_ < text_.size() &&
             (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) {
        ++pos_;
      }
      // A number glued to letters (`1st`) is one bad token, not a number and a name.
      while (pos_ < text_.size() && ident_continue_at(pos_))
        advance_code_point();
      return finish(t, Tok::Number, b);
    }
    if (ident_start_at(pos_)) return lex_word(t);
    if (at("<-->")) return fixed(t, Tok::Identify, 4);
    if (at("<->")) return fixed(t, Tok::Identify, 3);
    if (at("<--")) return fixed(t, Tok::Assign, 3);
    if (at("<=")) return fixed(t, Tok::UniAssign, 2);
    switch (c) {
      case '#':
        return fixed(t, Tok::Negate, 1);
      case ':':
        return fixed(t, Tok::Colon, 1);
      case ',':
        return fixed(t, Tok::Comma, 1);
      case '[':
        return fixed(t, Tok::LBracket, 1);
      case ']':
        return fixed(t, Tok::RBracket, 1);
      case '.':
        return fixed(t, Tok::Dot, 1);
      default:
        break;
    }
    unknown_character();
    return false;
  }

  void unknown_character() {
    std::size_t b = pos_;
    char32_t cp = 0;
    std::size_t n = decode_utf8(text_, pos_, cp);
    if (n == 0) {
      while (pos_ < text_.size() && decode_utf8(text_, pos_, cp) == 0)
        ++pos_;
      error("invalid-utf8", b, pos_, "bytes that are not valid UTF-8");
      return;
    }
    pos_ += n;
    if (errors_ > kMaxLexErrorsPerFile) return;  // past the limit: skip without a message
    std::string what;
    if (cp == 0xFEFF) {
      what = "a byte-order mark (U+FEFF); save the file as UTF-8 without BOM";
    } else if (cp == 0xA0) {
      what = "a non-breaking space (U+00A0)";
    } else if (cp < 0x20 || cp == 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "%02X", static_cast<unsigned>(cp));
      what = std::string("control character U+00") + buf;
    } else {
      what = "'" + std::string(text_.substr(b, n)) + "'";
    }
    error("unknown-character", b, pos_, "unknown character " + what);
  }

  bool fixed(Token& t, Tok kind, std::size_t n) {
    std::size_t b = pos_;
    pos_ += n;
    return finish(t, kind, b);
  }

  bool finish(Token& t, Tok kind, std::size_t b) {
    t.kind = kind;
    t.text = text_.substr(b, pos_ - b);
    t.span = span(b, pos_);
    return true;
  }

  bool ident_start_at(std::size_t p) const {
    char32_t cp = 0;
    return decode_utf8(text_, p, cp) > 0 && is_identifier_start(cp);
  }
  bool ident_continue_at(std::size_t p) const {
    char32_t cp = 0;
    return decode_utf8(text_, p, cp) > 0 && is_identifier_continue(cp);
  }
  void advance_code_point() {
    char32_t cp = 0;
    std::size_t n = decode_utf8(text_, pos_, cp);
    pos_ += n == 0 ? 1 : n;
  }

  void scan_identifier() {
    advance_code_point();
    while (pos_ < text_.size() && ident_continue_at(pos_))
      advance_code_point();
  }

  // An identifier, a keyword, or a slot chain `a.b.c` (no blanks around the dots).
  bool lex_word(Token& t) {
    std::size_t b = pos_;
    scan_identifier();
    std::size_t parts = 1;
    while (pos_ + 1 < text_.size() && text_[pos_] == '.' && ident_start_at(pos_ + 1)) {
      ++pos_;
      scan_identifier();
      ++parts;
    }
    if (parts > 1) return finish(t, Tok::Chain, b);
    finish(t, Tok::Ident, b);
    t.kind = keyword_kind(t.text);
    return true;
  }

  bool lex_ext_ident(Token& t) {
    std::size_t b = pos_;
    ++pos_;
    if (!ident_start_at(pos_)) {
      // `@ cup`: report the blank, and read the name as meant so that it is not taken for a
      // schema name further on.
      std::size_t name = pos_;
      while (name < text_.size() && (text_[name] == ' ' || text_[name] == '\t'))
        ++name;
      error("unexpected-token", b, b + 1,
            "'@' must be followed immediately by an ontology type name");
      if (name == pos_ || !ident_start_at(name)) return false;
      pos_ = name;
    }
    std::size_t name_begin = pos_;
    scan_identifier();
    t.kind = Tok::ExtIdent;
    t.text = text_.substr(name_begin, pos_ - name_begin);
    t.span = span(b, pos_);
    return true;
  }

  // Strings keep their quotes; `\"` does not close; `\` blanks/line breaks `\` continues.
  bool lex_string(Token& t) {
    std::size_t b = pos_;
    ++pos_;
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '"') {
        ++pos_;
        return finish(t, Tok::String, b);
      }
      if (c == '\\' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
        pos_ += 2;
        continue;
      }
      if (c == '\\' && continuation_at(pos_)) continue;
      if (c == '\n' || c == '\r') break;
      if (static_cast<unsigned char>(c) >= 0x80) {
        string_character();
        continue;
      }
      ++pos_;
    }
    error("unterminated-string", b, pos_, "string literal is not closed on its line");
    // Still a string (up to the line end), so that the parser does not report its absence.
    return finish(t, Tok::String, b);
  }

  // A non-ASCII character inside a string literal: the table stores the literal's bytes and
  // the runtime prints them as JSON, so bytes that are not UTF-8 are an error here.
  void string_character() {
    const std::size_t b = pos_;
    char32_t cp = 0;
    if (const std::size_t n = decode_utf8(text_, pos_, cp); n > 0) {
      pos_ += n;
      return;
    }
    while (pos_ < text_.size() && static_cast<unsigned char>(text_[pos_]) >= 0x80 &&
           decode_utf8(text_, pos_, cp) == 0) {
      ++pos_;
    }
    error("invalid-utf8", b, pos_, "bytes that are not valid UTF-8 in a string literal");
  }

  // `\`, then blanks or line breaks, then `\`: consumed, and stays part of the string.
  bool continuation_at(std::size_t p) {
    std::size_t q = p + 1;
    bool any = false;
    while (q < text_.size() &&
           (text_[q] == ' ' || text_[q] == '\t' || text_[q] == '\n' || text_[q] == '\r')) {
      ++q;
      any = true;
    }
    if (!any || q >= text_.size() || text_[q] != '\\') return false;
    pos_ = q + 1;
    return true;
  }

  FileId file_;
  std::string_view text_;
  Diagnostics& diags_;
  bool counting_ = false;
  std::size_t unclosed_from_ = std::string_view::npos;  // counting: no `*/` after this `/*`
  std::size_t pos_ = 0;
  std::size_t errors_ = 0;
};

}  // namespace

bool is_identifier_start(char32_t cp) {
  if (cp < 0x80) return std::isalpha(static_cast<int>(cp)) || cp == '_';
  return construe::text::is_letter(cp);
}

bool is_identifier_continue(char32_t cp) {
  if (cp < 0x80) return std::isalnum(static_cast<int>(cp)) || cp == '_' || cp == '-';
  return construe::text::is_letter(cp);
}

bool is_identifier(std::string_view text) {
  if (text.empty()) return false;
  std::size_t pos = 0;
  bool first = true;
  while (pos < text.size()) {
    char32_t cp = 0;
    std::size_t n = decode_utf8(text, pos, cp);
    if (n == 0) return false;
    if (first ? !is_identifier_start(cp) : !is_identifier_continue(cp)) return false;
    first = false;
    pos += n;
  }
  return true;
}

std::vector<Token> lex_grammar(FileId file, const SourceManager& sources, Diagnostics& diags) {
  return Lexer(file, sources.text(file), diags).run();
}

bool is_keyword(Tok t) {
  return t >= Tok::KwSchema;
}

std::string_view token_description(Tok t) {
  switch (t) {
    case Tok::End:
      return "end of file";
    case Tok::Ident:
      return "identifier";
    case Tok::Chain:
      return "slot chain";
    case Tok::ExtIdent:
      return "@type";
    case Tok::String:
      return "string";
    case Tok::Number:
      return "number";
    case Tok::Identify:
      return "'<-->'";
    case Tok::Assign:
      return "'<--'";
    case Tok::UniAssign:
      return "'<='";
    case Tok::Negate:
      return "'#'";
    case Tok::Colon:
      return "':'";
    case Tok::Comma:
      return "','";
    case Tok::LBracket:
      return "'['";
    case Tok::RBracket:
      return "']'";
    case Tok::Dot:
      return "'.'";
    default:
      return "keyword";
  }
}

bool parse_chain_text(std::string_view text, std::vector<std::string>& parts) {
  parts.clear();
  std::size_t start = 0;
  while (true) {
    std::size_t dot = text.find('.', start);
    std::string_view part = text.substr(start, dot == std::string_view::npos ? dot : dot - start);
    if (!is_identifier(part)) return false;
    parts.emplace_back(part);
    if (dot == std::string_view::npos) return true;
    start = dot + 1;
  }
}

bool parse_value_text(std::string_view text, ast::Value& out) {
  out.text.clear();
  if (text.empty()) return false;
  if (text.front() == '@') {
    if (!is_identifier(text.substr(1))) return false;
    out.kind = ast::Value::Kind::Ontology;
    out.text = std::string(text.substr(1));
    return true;
  }
  if (text.front() == '"') {
    if (text.size() < 2 || text.back() != '"') return false;
    out.kind = ast::Value::Kind::String;
    out.text = std::string(text);
    return true;
  }
  std::vector<std::string> parts;
  if (!parse_chain_text(text, parts)) return false;
  out.kind = parts.size() == 1 ? ast::Value::Kind::Name : ast::Value::Kind::Chain;
  out.text = std::string(text);
  return true;
}

}  // namespace ecgc
