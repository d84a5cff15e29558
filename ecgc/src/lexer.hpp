// The `.grm` lexer (ecg-language.md section 2): case-insensitive keywords, identifiers with
// hyphens and Unicode letters, slot chains as one token, `@names`, strings that keep their
// quotes, probabilities, and the operators. Lexical errors are reported and skipped.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "construe/text/utf8.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/source.hpp"

namespace ecgc {

enum class Tok : std::uint8_t {
  End,
  Ident,
  Chain,      // a.b.c
  ExtIdent,   // @name (text excludes '@')
  String,     // text includes the quotes
  Number,     // digits and dots; the parser checks the PROB form
  Identify,   // <--> or <->
  Assign,     // <--
  UniAssign,  // <=
  Negate,     // #
  Colon,
  Comma,
  LBracket,
  RBracket,
  Dot,  // a '.' that is not part of a chain or number (an error the parser explains)
  // keywords
  KwSchema,
  KwFeature,
  KwSemantic,
  KwConstruction,
  KwGeneral,  // also `abstract`
  KwMap,
  KwSituation,
  KwSubcase,
  KwOf,
  KwRoles,
  KwEvokes,
  KwAs,
  KwConstructional,
  KwConstituents,
  KwOptional,
  KwExtraposed,
  KwForm,
  KwMeaning,
  KwConstraints,
  KwIgnore,
  KwBefore,
  KwMeets,
  KwPackage,
  KwImport,
};

struct Token {
  Tok kind = Tok::End;
  std::string_view text;  // view into the source text
  Span span;
};

// Lexes the whole file. The result always ends with a Tok::End token.
std::vector<Token> lex_grammar(FileId file, const SourceManager& sources, Diagnostics& diags);

bool is_keyword(Tok t);
std::string_view token_description(Tok t);  // "':'", "identifier", "keyword 'form'", ...

// Identifier rules shared by every file kind (docs/ecg-language.md, "Identifiers").
bool is_identifier(std::string_view text);
using construe::text::decode_utf8;
bool is_identifier_start(char32_t cp);
bool is_identifier_continue(char32_t cp);

}  // namespace ecgc
