// The text stage (runtime/text): UTF-8 decoding shared by ecgc and the runtime, case
// folding for lexical lookup, the markup escaper behind every SVG and HTML page, trim.
#include <catch2/catch.hpp>

#include <string>

#include "construe/text/markup.hpp"
#include "construe/text/strings.hpp"
#include "construe/text/utf8.hpp"

using namespace construe::text;

TEST_CASE("decode_utf8 takes well-formed sequences and refuses the rest", "[text]") {
  char32_t cp = 0;
  CHECK(decode_utf8("a", 0, cp) == 1);
  CHECK(cp == U'a');
  CHECK(decode_utf8("\xC3\xB1", 0, cp) == 2);  // ñ
  CHECK(cp == U'ñ');
  CHECK(decode_utf8("\xE2\x82\xAC", 0, cp) == 3);  // €
  CHECK(cp == U'€');
  CHECK(decode_utf8("\xF0\x9F\x98\x80", 0, cp) == 4);  // U+1F600
  CHECK(cp == 0x1F600);
  CHECK(decode_utf8("\xC0\xAF", 0, cp) == 0);          // overlong '/'
  CHECK(decode_utf8("\xED\xA0\x80", 0, cp) == 0);      // a surrogate
  CHECK(decode_utf8("\xF4\x90\x80\x80", 0, cp) == 0);  // past U+10FFFF
  CHECK(decode_utf8("\xE2\x82", 0, cp) == 0);          // cut short
  CHECK(decode_utf8("\x80", 0, cp) == 0);              // a lone continuation byte
  CHECK(decode_utf8("\xFF", 0, cp) == 0);
  CHECK(decode_utf8("", 0, cp) == 0);
}

TEST_CASE("append_utf8 is decode_utf8's inverse", "[text]") {
  for (char32_t cp : {U'a', U'ñ', U'€', char32_t{0x1F600}, char32_t{0x7FF}, char32_t{0xFFFF},
                      char32_t{0x10FFFF}}) {
    std::string s;
    append_utf8(s, cp);
    char32_t back = 0;
    CHECK(decode_utf8(s, 0, back) == s.size());
    CHECK(back == cp);
  }
}

TEST_CASE("first_invalid_utf8 names the offset of the first bad byte", "[text]") {
  CHECK(is_valid_utf8("muévete ¿dónde?"));
  CHECK(first_invalid_utf8("move \xff to") == 5);
  CHECK(first_invalid_utf8("caja \xc3") == 5);
  CHECK_FALSE(is_valid_utf8("\xed\xbf\xbf"));
}

TEST_CASE("fold_case lower-cases every script and composes first", "[text]") {
  CHECK(fold_case("Robot1") == "robot1");
  CHECK(fold_case("ÑANDÚ MUÉVETE") == "ñandú muévete");
  CHECK(fold_case("ΣΟΦΙΑ") == "σοφια");
  CHECK(fold_case("ÇA") == "ça");
  CHECK(fold_case("MUE\xCC\x81VETE") == "muévete");  // E + combining acute, composed to é
  CHECK(fold_case("box\xff") == "box\xff");          // not UTF-8: unchanged
}

TEST_CASE("is_letter follows Unicode's letter and mark categories", "[text]") {
  CHECK(is_letter(U'a'));
  CHECK(is_letter(U'ñ'));
  CHECK(is_letter(U'語'));
  CHECK(is_letter(0x301));  // combining acute accent
  CHECK_FALSE(is_letter(U'1'));
  CHECK_FALSE(is_letter(U'¿'));
  CHECK_FALSE(is_letter(0x2014));  // em dash
  CHECK_FALSE(is_letter(0xFEFF));  // byte-order mark
}

TEST_CASE("escape_markup makes hostile text inert in XML and HTML", "[text]") {
  CHECK(escape_markup("a<b>&'\"") == "a&lt;b&gt;&amp;&#39;&quot;");
  CHECK(escape_markup("<script>alert(1)</script>") == "&lt;script&gt;alert(1)&lt;/script&gt;");
  CHECK(escape_markup("\" onload=\"x") == "&quot; onload=&quot;x");
  CHECK(escape_markup("]]><!--") == "]]&gt;&lt;!--");
  CHECK(escape_markup("muévete ¿dónde?") == "muévete ¿dónde?");
  // Control characters XML 1.0 forbids are dropped; tab, newline and CR stay.
  CHECK(escape_markup(std::string("a\x01\x1b[31mb\x7f", 9) + '\0' + "c") == "a[31mbc");
  CHECK(escape_markup("a\tb\nc\rd") == "a\tb\nc\rd");
  CHECK(escape_markup("\xEF\xBF\xBE") == "");  // U+FFFE is not a character
  // Bytes that are not UTF-8 become U+FFFD, one each.
  CHECK(escape_markup("a\xff\xfe b \xc3") == "a\xEF\xBF\xBD\xEF\xBF\xBD b \xEF\xBF\xBD");
  CHECK(escape_markup("&amp;") == "&amp;amp;");  // entities are escaped, not passed through
}

TEST_CASE("trim strips ASCII white space at both ends only", "[text]") {
  CHECK(trim("  push it \t\r\n") == "push it");
  CHECK(trim("") == "");
  CHECK(trim(" \t ") == "");
  CHECK(trim("a  b") == "a  b");
}
