#include "construe/text/markup.hpp"

#include "construe/text/utf8.hpp"

namespace construe::text {

namespace {

bool allowed_in_xml(char32_t cp) {
  if (cp < 0x20) return cp == '\t' || cp == '\n' || cp == '\r';
  return cp != 0x7F && cp != 0xFFFE && cp != 0xFFFF;
}

}  // namespace

std::string escape_markup(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t pos = 0;
  while (pos < text.size()) {
    char32_t cp = 0;
    const std::size_t n = decode_utf8(text, pos, cp);
    if (n == 0) {  // not UTF-8: shown as the replacement character
      out += "\xEF\xBF\xBD";
      ++pos;
      continue;
    }
    switch (cp) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        if (allowed_in_xml(cp)) out.append(text.substr(pos, n));
    }
    pos += n;
  }
  return out;
}

}  // namespace construe::text
