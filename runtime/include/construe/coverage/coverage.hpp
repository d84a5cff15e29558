// Grammar coverage of a set of sentences: how often each construction, schema, token and
// morphological word form of a table takes part in the sentences' best analyses, which
// never do (dead grammar; a general construction or a parent schema counts the uses of those
// below it), and for each sentence whether it is covered completely, only partially (with
// the words no analysis covers) or not at all (with its unknown words).
#pragma once

#include <string>
#include <vector>

#include "construe/analyzer/analyzer.hpp"
#include "construe/table/table.hpp"

namespace construe::coverage {

struct Sentence {
  std::string text;
  std::string source;                  // "file:line" or "example N"
  std::string kind;                    // complete, partial, none
  std::vector<std::string> uncovered;  // partial: the words no multi-word root covers
  std::vector<std::string> unknown;    // words the lexicon does not know
  std::string error;                   // why there is no analysis at all
  double cost = 0;
};

struct Use {
  std::string name;
  std::string kind;       // constructions: lexical, phrasal, general, morph; schemas: schema; ...
  std::size_t count = 0;  // occurrences in the best analyses
  std::size_t sentences = 0;  // sentences it occurs in
};

struct Report {
  std::string title, table;  // what was measured, with which table
  std::vector<Sentence> sentences;
  std::vector<Use> constructions, schemas, tokens, forms;  // every one of the table's
};

struct Input {
  std::string text, source;
};

// Analyses every sentence with the table and counts. General (abstract) constructions
// count what their concrete subtypes count, and schemas what the schemas below them count,
// so that one is dead only when all of those below it are; their `sentences` is the number
// of sentences that use something below them.
Report measure(const Table& table, const std::vector<Input>& sentences,
               AnalyzerOptions options = {});

// The table's example sentences (the prefs file's EXAMPLE_SENTENCES).
std::vector<Input> examples(const Table& table);

struct Counts {
  std::size_t used = 0, total = 0;
};
Counts counts(const std::vector<Use>& uses);

// Plain text: the per-sentence lines, the most used and the unused entries of each kind.
// `all` lists every unused word form too (there are often thousands).
std::string format_text(const Report& r, bool all);
// One self-contained HTML page: no script, no external style sheet, font or image.
std::string format_html(const Report& r);

}  // namespace construe::coverage
