#include "construe/coverage/coverage.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace construe::coverage {
namespace {

std::string construction_kind(const format::ConstructionRecord& c) {
  if (c.flags & format::kGeneral) return "general";
  if (c.flags & format::kMorph) return "morph";
  if (c.flags & format::kLexical) return "lexical";
  return "phrasal";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return s;
}

std::vector<std::string> words_of(const AnalysisResult& r,
                                  const std::vector<std::uint32_t>& positions) {
  std::vector<std::string> out;
  for (std::uint32_t p : positions) {
    if (p < r.tokens.size()) out.push_back(r.tokens[p].text);
  }
  return out;
}

// Counts of one sentence, by index, merged into the report's afterwards (a sentence counts
// once in `sentences` however often it uses a thing).
struct Tally {
  std::map<std::size_t, std::size_t> constructions, schemas, tokens, forms;
};

void add(std::vector<Use>& uses, const std::map<std::size_t, std::size_t>& tally) {
  for (const auto& [index, n] : tally) {
    uses[index].count += n;
    ++uses[index].sentences;
  }
}

// The form record a lexical leaf came through, if the word is in the morphology.
const format::FormRecord* form_of(const Table& t, const AnalysisResult& r,
                                  const LexicalCandidate& c) {
  std::string word;
  for (std::uint32_t i = c.begin; i < c.end && i < r.tokens.size(); ++i)
    word += (i > c.begin ? "_" : "") + r.tokens[i].text;
  const format::FormRecord* f = t.form(word);
  return f ? f : t.form(lower(word));
}

void tally_analysis(const Table& t, const AnalysisResult& r, const Analysis& a,
                    const std::map<TypeId, std::size_t>& schema_index, Tally& tally) {
  for (const ConstructNode& n : a.tree) {
    if (n.construction < t.constructions().size()) ++tally.constructions[n.construction];
    if (n.candidate < 0) continue;
    const LexicalCandidate& c = r.candidates[static_cast<std::size_t>(n.candidate)];
    if (c.entry != format::kNone && c.entry < t.all_entries().size()) {
      const std::uint32_t token = t.all_entries()[c.entry].token;
      if (token != format::kNone && token < t.tokens().size()) ++tally.tokens[token];
    }
    if (c.unknown) continue;
    if (const format::FormRecord* f = form_of(t, r, c))
      ++tally.forms[static_cast<std::size_t>(f - t.forms().data())];
  }
  std::vector<const SemSpec*> specs{&a.semspec};
  for (const SemSpec& s : a.root_semspecs)
    specs.push_back(&s);
  std::set<const SemSpec*> seen;
  for (const SemSpec* s : specs) {
    if (s->empty() || !seen.insert(s).second) continue;
    for (std::uint32_t i = 0; i < s->size(); ++i) {
      auto it = schema_index.find(s->node(i).type);
      if (it != schema_index.end()) ++tally.schemas[it->second];
    }
  }
}

Sentence describe(const Input& in, const AnalysisResult& r) {
  Sentence s;
  s.text = in.text;
  s.source = in.source;
  s.kind = r.ok && !r.analyses.empty() ? "complete"
                                       : (r.partial && !r.analyses.empty() ? "partial" : "none");
  s.unknown = words_of(r, r.unknown_words);
  if (s.kind == "partial") s.uncovered = words_of(r, r.left_out);
  s.error = r.error;
  if (!r.analyses.empty()) s.cost = r.analyses.front().cost;
  return s;
}

// Within one sentence's tally: a general construction counts every use of a concrete
// construction below it, and a schema the uses of the schemas below it (so that a parent
// such as Process is not reported dead while Motion is used). Done per sentence, so that
// the parent's sentence count is the number of sentences that use something below it.
void roll_up(const Table& t, Tally& tally) {
  const auto cxns = t.constructions();
  std::map<std::size_t, std::size_t> general;
  for (std::size_t g = 0; g < cxns.size(); ++g) {
    if (!(cxns[g].flags & format::kGeneral)) continue;
    for (const auto& [c, n] : tally.constructions) {
      if (c == g || (cxns[c].flags & format::kGeneral)) continue;
      if (t.subtype(cxns[c].type, cxns[g].type)) general[g] += n;
    }
  }
  for (const auto& [g, n] : general)
    tally.constructions[g] += n;
  const auto schemas = t.schemas();
  const std::map<std::size_t, std::size_t> direct = tally.schemas;
  for (std::size_t p = 0; p < schemas.size(); ++p) {
    for (const auto& [c, n] : direct) {
      if (c != p && t.subtype(schemas[c].type, schemas[p].type)) tally.schemas[p] += n;
    }
  }
}

}  // namespace

std::vector<Input> examples(const Table& table) {
  std::vector<Input> out;
  std::size_t n = 0;
  for (std::uint32_t id : table.examples()) {
    out.push_back(Input{std::string(table.str(id)), "example " + std::to_string(++n)});
  }
  return out;
}

Report measure(const Table& table, const std::vector<Input>& sentences, AnalyzerOptions options) {
  Report rep;
  for (const format::ConstructionRecord& c : table.constructions()) {
    rep.constructions.push_back(
        Use{std::string(table.type_name(c.type)), construction_kind(c), 0, 0});
  }
  std::map<TypeId, std::size_t> schema_index;
  for (const format::SchemaRecord& s : table.schemas()) {
    schema_index[s.type] = rep.schemas.size();
    rep.schemas.push_back(Use{std::string(table.type_name(s.type)), "schema", 0, 0});
  }
  for (const format::TokenRecord& t : table.tokens()) {
    rep.tokens.push_back(
        Use{std::string(table.str(t.lemma)), std::string(table.construction_name(t.parent)), 0, 0});
  }
  for (const format::FormRecord& f : table.forms())
    rep.forms.push_back(Use{std::string(table.str(f.form)), "form", 0, 0});
  options.semspecs = 1;  // the tally reads the best analysis's SemSpec only
  Analyzer analyzer(table, options);
  for (const Input& in : sentences) {
    AnalysisResult r = analyzer.analyze(in.text);
    rep.sentences.push_back(describe(in, r));
    if (r.analyses.empty()) continue;
    Tally tally;
    tally_analysis(table, r, r.analyses.front(), schema_index, tally);
    roll_up(table, tally);
    add(rep.constructions, tally.constructions);
    add(rep.schemas, tally.schemas);
    add(rep.tokens, tally.tokens);
    add(rep.forms, tally.forms);
  }
  return rep;
}

Counts counts(const std::vector<Use>& uses) {
  Counts c;
  c.total = uses.size();
  for (const Use& u : uses)
    c.used += u.count > 0;
  return c;
}

}  // namespace construe::coverage
