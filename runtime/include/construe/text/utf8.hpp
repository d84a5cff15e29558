// UTF-8 decoding, encoding and validation, and the case folding that lexical lookup uses.
// The one implementation for the compiler (ecgc's lexers) and the runtime (tokenizer,
// markup output): both must agree on what a code point is and what a word folds to.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace construe::text {

// Decodes the code point at `pos` into `cp` and returns its length in bytes, or 0 when the
// bytes there are not well-formed UTF-8 (overlong forms, surrogates and values past U+10FFFF
// included) or `pos` is at the end.
std::size_t decode_utf8(std::string_view s, std::size_t pos, char32_t& cp);

// Appends the UTF-8 encoding of `cp` (a Unicode scalar value).
void append_utf8(std::string& out, char32_t cp);

// The byte offset of the first ill-formed sequence, or std::string_view::npos when `s` is
// well-formed UTF-8.
std::size_t first_invalid_utf8(std::string_view s);
inline bool is_valid_utf8(std::string_view s) {
  return first_invalid_utf8(s) == std::string_view::npos;
}

// Lower case by Unicode's simple case mapping, after canonical composition (NFC), so that
// "MUÉVETE" and "mue\u0301vete" both fold to "muévete". Text that is not UTF-8 comes back
// unchanged.
std::string fold_case(std::string_view word);

// Whether `cp` is a letter or a combining mark (Unicode categories L* and M*).
bool is_letter(char32_t cp);

}  // namespace construe::text
