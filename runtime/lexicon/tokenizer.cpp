#include "construe/lexicon/tokenizer.hpp"

#include <algorithm>
#include <array>

#include "construe/text/utf8.hpp"

namespace construe {

using text::decode_utf8;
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

Result<std::vector<Token>, Error> tokenize(std::string_view text) {
  std::vector<Token> out;
  // Room for a token per space and one more, so that a sentence does not grow its list by
  // doubling; capped, so that a long run of spaces does not reserve memory it never uses.
  constexpr std::size_t kReserveCap = 128;
  const auto spaces = static_cast<std::size_t>(std::count(text.begin(), text.end(), ' '));
  out.reserve(std::min(spaces + 2, kReserveCap));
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
    std::size_t n = decode_utf8(text, pos, cp);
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
