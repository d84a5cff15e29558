#include "lexicon/tokenizer.hpp"

#include <algorithm>
#include <array>

namespace construe {
namespace {

bool is_space(char32_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == 0xA0 || c == 0x2009 ||
         c == 0x202F || c == 0x3000 || (c >= 0x2000 && c <= 0x200A);
}

// Marks that are tokens of their own. `.` inside a number and `'`/`-` inside a word are not.
bool is_punctuation(char32_t c) {
  static constexpr std::array<char32_t, 20> marks{
      ',',          '.',    '!',    '?',    ';',          ':',          '"',
      '(',          ')',    '[',    ']',    0xBF /* ¿ */, 0xA1 /* ¡ */, 0xAB /* « */,
      0xBB /* » */, 0x201C, 0x201D, 0x2018, 0x2019,       0x2026 /* … */};
  return std::find(marks.begin(), marks.end(), c) != marks.end();
}

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

bool looks_numeric(std::string_view w) {
  std::size_t i = (w.size() > 1 && (w[0] == '-' || w[0] == '+')) ? 1 : 0;
  bool digits = false, dot = false;
  for (; i < w.size(); ++i) {
    if (is_digit(w[i])) {
      digits = true;
    } else if (w[i] == '.' && !dot) {
      dot = true;
    } else {
      return false;
    }
  }
  return digits && w.back() != '.';
}

}  // namespace

std::size_t utf8_decode(std::string_view s, std::size_t pos, char32_t& cp) {
  if (pos >= s.size()) return 0;
  auto b0 = static_cast<unsigned char>(s[pos]);
  if (b0 < 0x80) {
    cp = b0;
    return 1;
  }
  std::size_t n = 0;
  char32_t min = 0;
  if ((b0 & 0xE0u) == 0xC0u) {
    n = 2, cp = b0 & 0x1Fu, min = 0x80;
  } else if ((b0 & 0xF0u) == 0xE0u) {
    n = 3, cp = b0 & 0x0Fu, min = 0x800;
  } else if ((b0 & 0xF8u) == 0xF0u) {
    n = 4, cp = b0 & 0x07u, min = 0x10000;
  } else {
    return 0;
  }
  if (pos + n > s.size()) return 0;
  for (std::size_t i = 1; i < n; ++i) {
    auto b = static_cast<unsigned char>(s[pos + i]);
    if ((b & 0xC0u) != 0x80u) return 0;
    cp = (cp << 6) | (b & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

void utf8_append(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

namespace {

char32_t lower(char32_t c) {
  if (c >= 'A' && c <= 'Z') return c + 32;
  if ((c >= 0xC0 && c <= 0xDE && c != 0xD7)) return c + 32;  // Latin-1
  if (c == 0x178) return 0xFF;                               // Ÿ
  if (c >= 0x100 && c <= 0x17F && c != 0x130 && c != 0x138 && c != 0x149 && c != 0x17F) {
    bool odd_upper = (c >= 0x139 && c <= 0x148) || (c >= 0x179 && c <= 0x17E);
    if (odd_upper) return (c % 2 == 1) ? c + 1 : c;  // Latin Extended-A
    return (c % 2 == 0) ? c + 1 : c;
  }
  if (c >= 0x391 && c <= 0x3AB && c != 0x3A2) return c + 32;  // Greek
  if (c >= 0x410 && c <= 0x42F) return c + 32;                // Cyrillic
  if (c >= 0x400 && c <= 0x40F) return c + 80;
  return c;
}

}  // namespace

std::string fold_case(std::string_view word) {
  std::string out;
  out.reserve(word.size());
  std::size_t pos = 0;
  while (pos < word.size()) {
    char32_t cp = 0;
    std::size_t n = utf8_decode(word, pos, cp);
    if (n == 0) return std::string(word);
    utf8_append(out, lower(cp));
    pos += n;
  }
  return out;
}

Result<std::vector<Token>, Error> tokenize(std::string_view text) {
  std::vector<Token> out;
  std::size_t pos = 0, word_begin = std::string_view::npos;
  auto flush = [&](std::size_t end) {
    if (word_begin == std::string_view::npos) return;
    std::string_view w = text.substr(word_begin, end - word_begin);
    Token t;
    t.text = std::string(w);
    t.begin = word_begin;
    t.end = end;
    t.kind = looks_numeric(w) ? Token::Kind::Number : Token::Kind::Word;
    out.push_back(std::move(t));
    word_begin = std::string_view::npos;
  };
  while (pos < text.size()) {
    char32_t cp = 0;
    std::size_t n = utf8_decode(text, pos, cp);
    if (n == 0) {
      return Error{"the input is not valid UTF-8 (at byte " + std::to_string(pos) + ")"};
    }
    if (cp < 0x20 && !is_space(cp)) {
      return Error{"the input holds a control character (at byte " + std::to_string(pos) + ")"};
    }
    bool numeric_dot = cp == '.' && word_begin != std::string_view::npos && pos + 1 < text.size() &&
                       is_digit(text[pos + 1]) &&
                       looks_numeric(text.substr(word_begin, pos - word_begin));
    if (is_space(cp)) {
      flush(pos);
    } else if (is_punctuation(cp) && !numeric_dot) {
      flush(pos);
      out.push_back(
          Token{Token::Kind::Punctuation, std::string(text.substr(pos, n)), pos, pos + n});
    } else if (word_begin == std::string_view::npos) {
      word_begin = pos;
    }
    pos += n;
  }
  flush(text.size());
  return out;
}

}  // namespace construe
