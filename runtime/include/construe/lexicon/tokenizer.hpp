// Splitting an utterance into tokens: words, numbers and punctuation marks (each its own
// token), over UTF-8 text. Case is kept; lexical lookup folds case where the grammar needs it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "construe/result.hpp"

namespace construe {

struct Token {
  enum class Kind { Word, Number, Punctuation };
  Kind kind = Kind::Word;
  std::string text;
  std::size_t begin = 0, end = 0;  // byte offsets in the input
};

// Fails (with the byte offset) on text that is not UTF-8 or that holds control characters.
Result<std::vector<Token>, Error> tokenize(std::string_view text);

}  // namespace construe
