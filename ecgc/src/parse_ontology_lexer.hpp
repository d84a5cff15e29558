// The `.ont` lexer (ecg-language.md section 5.1): parentheses, names as in section 2.4,
// strings, case-insensitive keywords and the DEFS:/INSTS: markers; `//` and `/* */` comments;
// blanks include form feed. It pulls one token at a time. Private to parse_ontology.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "lexer.hpp"
#include "parse_text_files.hpp"

namespace ecgc::ontology {

using text_files::FileReporter;

enum class OntTok : std::uint8_t { End, LParen, RParen, Word, BadWord, String, Defs, Insts };

struct OntToken {
  OntTok kind = OntTok::End;
  std::string_view text;
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
};

enum class Keyword : std::uint8_t {
  None,
  Type,
  Sub,
  Rel,
  Fun,
  Eq,
  Persistent,
  Nonblocking,
  Package,
  Import,
  Ind,
  Inst,
  Fil,
  Rem,
  SetCurrentInterval,
};

inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i] >= 'A' && a[i] <= 'Z' ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (x != b[i]) return false;
  }
  return true;
}

inline Keyword keyword_of(std::string_view word) {
  struct Entry {
    std::string_view text;
    Keyword kw;
  };
  static constexpr std::array kKeywords{
      Entry{"type", Keyword::Type},
      Entry{"sub", Keyword::Sub},
      Entry{"rel", Keyword::Rel},
      Entry{"fun", Keyword::Fun},
      Entry{"eq", Keyword::Eq},
      Entry{"persistent", Keyword::Persistent},
      Entry{"nonblocking", Keyword::Nonblocking},
      Entry{"package", Keyword::Package},
      Entry{"import", Keyword::Import},
      Entry{"ind", Keyword::Ind},
      Entry{"inst", Keyword::Inst},
      Entry{"fil", Keyword::Fil},
      Entry{"rem", Keyword::Rem},
      Entry{"setcurrentinterval", Keyword::SetCurrentInterval},
  };
  for (const Entry& e : kKeywords) {
    if (iequals(word, e.text)) return e.kw;
  }
  return Keyword::None;
}

class OntologyLexer {
 public:
  OntologyLexer(FileReporter& out, std::string_view text) : out_(out), text_(text) {}

  OntToken next() {
    while (true) {
      skip_blanks_and_comments();
      if (pos_ >= text_.size()) return make(OntTok::End, pos_);
      std::size_t b = pos_;
      char c = text_[pos_];
      if (c == '(' || c == ')') {
        ++pos_;
        return make(c == '(' ? OntTok::LParen : OntTok::RParen, b);
      }
      if (c == '"') {
        if (lex_string()) return make(OntTok::String, b);
        continue;
      }
      if (starts_identifier(pos_)) return lex_word(b);
      if (c >= '0' && c <= '9') {
        while (pos_ < text_.size() && continues_identifier(pos_))
          advance_code_point();
        return make(OntTok::BadWord, b);
      }
      skip_unknown_character();
    }
  }

 private:
  OntToken make(OntTok kind, std::size_t b) const {
    return OntToken{kind, text_.substr(b, pos_ - b), static_cast<std::uint32_t>(b),
                    static_cast<std::uint32_t>(pos_)};
  }

  bool at(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }

  void skip_blanks_and_comments() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f') {
        ++pos_;
      } else if (at("//")) {
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r')
          ++pos_;
      } else if (at("/*")) {
        std::size_t close = text_.find("*/", pos_ + 2);
        if (close == std::string_view::npos) {
          out_.report("unterminated-comment", out_.span(pos_, pos_ + 2),
                      "block comment is never closed: the rest of the ontology is ignored");
          pos_ = text_.size();
        } else {
          pos_ = close + 2;
        }
      } else {
        return;
      }
    }
  }

  bool starts_identifier(std::size_t p) const {
    char32_t cp = 0;
    return decode_utf8(text_, p, cp) > 0 && is_identifier_start(cp);
  }
  bool continues_identifier(std::size_t p) const {
    char32_t cp = 0;
    return decode_utf8(text_, p, cp) > 0 && is_identifier_continue(cp);
  }
  void advance_code_point() {
    char32_t cp = 0;
    std::size_t n = decode_utf8(text_, pos_, cp);
    pos_ += n == 0 ? 1 : n;
  }

  OntToken lex_word(std::size_t b) {
    advance_code_point();
    while (pos_ < text_.size() && continues_identifier(pos_))
      advance_code_point();
    std::string_view word = text_.substr(b, pos_ - b);
    if (pos_ < text_.size() && text_[pos_] == ':' &&
        (iequals(word, "defs") || iequals(word, "insts"))) {
      ++pos_;
      return make(iequals(word, "defs") ? OntTok::Defs : OntTok::Insts, b);
    }
    return make(OntTok::Word, b);
  }

  // Strings end at the next unescaped quote on the same line.
  bool lex_string() {
    std::size_t b = pos_++;
    while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
        pos_ += 2;
      } else if (text_[pos_++] == '"') {
        return true;
      }
    }
    out_.report("unterminated-string", out_.span(b, pos_), "string is not closed on its line");
    return false;
  }

  void skip_unknown_character() {
    std::size_t b = pos_;
    char32_t cp = 0;
    std::size_t n = decode_utf8(text_, pos_, cp);
    if (n == 0) {
      pos_ += text_files::invalid_utf8_run(text_, pos_);
      out_.report("invalid-utf8", out_.span(b, pos_), "bytes that are not valid UTF-8");
      return;
    }
    pos_ += n;
    if (out_.full()) return;
    out_.report("ontology-unknown-character", out_.span(b, pos_),
                "unknown character " + text_files::describe_character(cp, text_.substr(b, n)) +
                    " in an ontology; the ICSI reader skips it, and so does ecgc");
  }

  FileReporter& out_;
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace ecgc::ontology
