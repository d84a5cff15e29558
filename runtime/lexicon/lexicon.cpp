#include "construe/lexicon/lexicon.hpp"

#include <cmath>
#include <cstdlib>

#include "construe/text/utf8.hpp"

namespace construe {
namespace {

bool has_usable_instance(const Table& t, ConstructionIndex c) {
  return t.construction(c).nodes_count > 0;
}

void add_orths(const Table& t, std::string_view word, std::uint32_t pos, bool folded,
               std::vector<LexicalCandidate>& out) {
  for (const format::OrthRecord& o : t.orths(word)) {
    const format::ConstructionRecord& c = t.construction(o.construction);
    if (!has_usable_instance(t, o.construction)) continue;
    LexicalCandidate k;
    k.begin = pos;
    k.end = pos + 1;
    k.construction = o.construction;
    k.nodes_begin = c.nodes_begin;
    k.nodes_count = c.nodes_count;
    k.folded = folded;
    out.push_back(std::move(k));
  }
}

void add_forms(const Table& t, std::string_view word, std::uint32_t begin, std::uint32_t end,
               bool folded, std::vector<LexicalCandidate>& out) {
  const format::FormRecord* f = t.form(word);
  if (!f) return;
  for (const format::AnalysisRecord& a : t.analyses(*f)) {
    for (const format::LexEntryRecord& e : t.entries(t.str(a.lemma), a.inflection)) {
      LexicalCandidate k;
      k.begin = begin;
      k.end = end;
      k.construction = e.construction;
      k.nodes_begin = e.nodes_begin;
      k.nodes_count = e.nodes_count;
      k.entry = static_cast<std::uint32_t>(&e - t.all_entries().data());
      k.lemma = std::string(t.str(a.lemma));
      k.inflection = std::string(t.str(t.inflections()[a.inflection].key));
      k.folded = folded;
      out.push_back(std::move(k));
    }
  }
}

void add_number(const Table& t, const Token& tok, std::uint32_t pos,
                std::vector<LexicalCandidate>& out) {
  const format::ParametersRecord& p = t.parameters();
  double v = std::strtod(tok.text.c_str(), nullptr);
  std::uint32_t entry = v == 1.0 ? p.number_singular : p.number_plural;
  if (entry == format::kNone) entry = v == 1.0 ? p.number_plural : p.number_singular;
  if (entry == format::kNone) return;
  const format::LexEntryRecord& e = t.all_entries()[entry];
  LexicalCandidate k;
  k.begin = pos;
  k.end = pos + 1;
  k.construction = e.construction;
  k.nodes_begin = e.nodes_begin;
  k.nodes_count = e.nodes_count;
  k.value_node = e.value_node;
  k.value = tok.text;
  k.entry = entry;
  out.push_back(std::move(k));
}

void lookup_word(const Table& t, std::string_view word, std::uint32_t pos, bool folded,
                 std::vector<LexicalCandidate>& out) {
  add_orths(t, word, pos, folded, out);
  add_forms(t, word, pos, pos + 1, folded, out);
}

}  // namespace

Lexicalized lexicalize(const Table& t, const std::vector<Token>& tokens) {
  Lexicalized lex;
  lexicalize(t, tokens, lex);
  return lex;
}

void lexicalize(const Table& t, const std::vector<Token>& tokens, Lexicalized& lex) {
  for (auto& at : lex.by_start)
    at.clear();
  lex.by_start.resize(tokens.size());
  lex.unknown.clear();
  std::string joined;  // `w1_w2`, one buffer for the whole sentence
  for (std::uint32_t i = 0; i < tokens.size(); ++i) {
    auto& out = lex.by_start[i];
    const Token& tok = tokens[i];
    lookup_word(t, tok.text, i, false, out);
    if (tok.kind == Token::Kind::Number) add_number(t, tok, i, out);
    if (out.empty()) {
      std::string folded = text::fold_case(tok.text);
      if (folded != tok.text) lookup_word(t, folded, i, true, out);
    }
    if (i + 1 < tokens.size()) {  // two-word items, `w1_w2` in the dictionary
      joined.assign(tok.text).append("_").append(tokens[i + 1].text);
      add_forms(t, joined, i, i + 2, false, out);
    }
    bool covered = !out.empty();
    for (std::uint32_t k = 0; k < i && !covered; ++k) {
      for (const LexicalCandidate& c : lex.by_start[k])
        covered = covered || c.end > i;
    }
    if (covered) continue;
    lex.unknown.push_back(i);
    std::uint32_t u = t.parameters().unknown_word;
    if (u != format::kNone && has_usable_instance(t, u)) {
      LexicalCandidate k;
      k.begin = i;
      k.end = i + 1;
      k.construction = u;
      k.nodes_begin = t.construction(u).nodes_begin;
      k.nodes_count = t.construction(u).nodes_count;
      k.unknown = true;
      out.push_back(std::move(k));
    }
  }
}

}  // namespace construe
