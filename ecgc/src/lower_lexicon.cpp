// Lowering of the lexicon: orths of lexical constructions, the word-form dictionary, the
// inflection table and the precomputed lexical entries (token + inflection, as feature
// structures), plus the analyzer parameters.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "lower_internal.hpp"

namespace ecgc::lower {
namespace {

void lower_orths(Lowering& L) {
  const Grammar& g = L.g;
  std::vector<std::pair<std::string, std::uint32_t>> orths;
  for (std::uint32_t c = 0; c < g.constructions.size(); ++c) {
    const ConstructionInfo& x = g.constructions[c];
    if (!x.lexical() || !x.orth || !L.usable(c) || c == g.unknown_word) continue;
    if (g.general_type_cxn != kNoIndex &&
        g.subtype(Type{Lattice::Construction, c},
                  Type{Lattice::Construction, g.general_type_cxn})) {
      continue;  // token parents with orth "*", not words (section 4.9)
    }
    orths.emplace_back(x.orth->substr(1, x.orth->size() - 2), c);
  }
  std::sort(orths.begin(), orths.end());
  for (const auto& [orth, c] : orths) {
    L.w.add(fmt::SectionId::Orths, fmt::OrthRecord{L.w.intern(orth), c});
  }
  L.w.declare(fmt::SectionId::Orths, sizeof(fmt::OrthRecord));
}

struct Lexicon {
  std::vector<std::string> keys;  // sorted inflection keys
  // (form, lemma, key index), sorted and unique
  std::vector<std::tuple<std::string_view, std::string_view, std::uint32_t>> analyses;
  std::uint32_t key_index(std::string_view key) const {
    auto it = std::lower_bound(keys.begin(), keys.end(), key);
    return it != keys.end() && *it == key ? static_cast<std::uint32_t>(it - keys.begin())
                                          : fmt::kNone;
  }
};

std::string join_key(const std::vector<std::string>& names) {
  std::string key;
  for (const std::string& n : names) {
    if (!key.empty()) key += ',';
    key += n;
  }
  return key;
}

Lexicon collect_lexicon(const Lowering& L) {
  Lexicon lex;
  std::vector<std::string> keys;
  for (const InflectionInfo& i : L.g.inflections)
    keys.push_back(i.key);
  std::vector<std::tuple<std::string_view, std::string_view, std::string>> raw;
  for (const ast::MorphDictionary& d : L.project.morphologies) {
    for (const ast::MorphForm& f : d.forms) {
      for (const ast::MorphAnalysis& a : f.analyses) {
        raw.emplace_back(f.form, a.lemma, join_key(a.inflections));
      }
    }
  }
  for (const auto& r : raw)
    keys.push_back(std::get<2>(r));
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  lex.keys = std::move(keys);
  lex.analyses.reserve(raw.size());
  for (const auto& [form, lemma, key] : raw)
    lex.analyses.emplace_back(form, lemma, lex.key_index(key));
  std::sort(lex.analyses.begin(), lex.analyses.end());
  lex.analyses.erase(std::unique(lex.analyses.begin(), lex.analyses.end()), lex.analyses.end());
  return lex;
}

void lower_forms(Lowering& L, const Lexicon& lex) {
  for (const std::string& k : lex.keys) {
    L.w.add(fmt::SectionId::Inflections, fmt::InflectionRecord{L.w.intern(k)});
  }
  std::size_t i = 0;
  while (i < lex.analyses.size()) {
    std::string_view form = std::get<0>(lex.analyses[i]);
    fmt::FormRecord rec{L.w.intern(form), L.w.count(fmt::SectionId::Analyses), 0, 0};
    for (; i < lex.analyses.size() && std::get<0>(lex.analyses[i]) == form; ++i) {
      L.w.add(fmt::SectionId::Analyses,
              fmt::AnalysisRecord{L.w.intern(std::get<1>(lex.analyses[i])),
                                  std::get<2>(lex.analyses[i])});
      ++rec.analyses_count;
    }
    L.w.add(fmt::SectionId::Forms, rec);
  }
  L.w.declare(fmt::SectionId::Inflections, sizeof(fmt::InflectionRecord));
  L.w.declare(fmt::SectionId::Forms, sizeof(fmt::FormRecord));
  L.w.declare(fmt::SectionId::Analyses, sizeof(fmt::AnalysisRecord));
}

const InflectionInfo* find_inflection(const Grammar& g, std::string_view key) {
  auto it = std::lower_bound(g.inflections.begin(), g.inflections.end(), key,
                             [](const InflectionInfo& i, std::string_view k) { return i.key < k; });
  return it != g.inflections.end() && it->key == key ? &*it : nullptr;
}

bool admits(const Grammar& g, const InflectionInfo& infl, std::uint32_t construction) {
  return std::any_of(infl.constructions.begin(), infl.constructions.end(), [&](std::uint32_t c) {
    return g.subtype(Type{Lattice::Construction, construction}, Type{Lattice::Construction, c});
  });
}

// A lexical item (section 7.3): the parent's instance, then the inflection's Meaning and
// Constructional constraints, then the token's own.
std::optional<Fs> lexical_item(const Lowering& L, std::uint32_t parent, const InflectionInfo* infl,
                               const TokenInfo* token) {
  FsBuilder b(L.g);
  std::uint32_t root = b.load(*L.instances[parent]);
  auto apply_all = [&](const std::vector<ConstraintInfo>& list) {
    for (const ConstraintInfo& k : list) {
      if (!b.apply(root, k)) return false;
    }
    return true;
  };
  if (infl && !(apply_all(infl->meaning) && apply_all(infl->constructional))) return std::nullopt;
  if (token && !apply_all(token->constraints)) return std::nullopt;
  return b.compact(root);
}

struct Entry {
  std::string lemma;
  std::uint32_t inflection;
  std::uint32_t construction, token;
  Fs fs;
  std::uint32_t value_node = fmt::kNone;
  std::uint32_t* number_slot = nullptr;  // number entries: the parameter that names them
};

void lower_entries(Lowering& L, const Lexicon& lex, std::uint32_t& number_singular,
                   std::uint32_t& number_plural) {
  const Grammar& g = L.g;
  std::multimap<std::string_view, std::uint32_t> inflections_of_lemma;
  for (const auto& [form, lemma, key] : lex.analyses)
    inflections_of_lemma.emplace(lemma, key);
  std::vector<Entry> entries;
  for (std::uint32_t t = 0; t < g.tokens.size(); ++t) {
    const TokenInfo& token = g.tokens[t];
    if (!L.usable(token.parent)) continue;
    std::vector<std::uint32_t> keys;
    auto range = inflections_of_lemma.equal_range(token.lemma);
    for (auto it = range.first; it != range.second; ++it)
      keys.push_back(it->second);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    for (std::uint32_t k : keys) {
      const InflectionInfo* infl = find_inflection(g, lex.keys[k]);
      if (!infl || !infl->in_meaning || !admits(g, *infl, token.parent)) continue;
      std::optional<Fs> fs = lexical_item(L, token.parent, infl, &token);
      if (fs) entries.push_back(Entry{token.lemma, k, token.parent, t, std::move(*fs)});
    }
  }
  // Numbers (section 11.1): NumberType with Singular or Plural; the digits go to m.value.
  std::vector<std::pair<std::string, std::uint32_t*>> numbers{{"Singular", &number_singular},
                                                              {"Plural", &number_plural}};
  for (auto& [key, out] : numbers) {
    *out = fmt::kNone;
    if (g.number_type == kNoIndex || !L.usable(g.number_type)) continue;
    const InflectionInfo* infl = find_inflection(g, key);
    if (infl && !admits(g, *infl, g.number_type)) infl = nullptr;
    FsBuilder b(g);
    std::uint32_t root = b.load(*L.instances[g.number_type]);
    bool ok = true;
    if (infl) {
      for (const auto* list : {&infl->meaning, &infl->constructional}) {
        for (const ConstraintInfo& k : *list)
          ok = ok && b.apply(root, k);
      }
    }
    std::optional<std::uint32_t> value = b.walk(root, {"m", "value"});
    if (!ok || !value) continue;
    Fs fs = b.compact(root);
    Entry e{"", infl ? lex.key_index(key) : fmt::kNone, g.number_type, fmt::kNone, std::move(fs)};
    e.value_node = e.fs.path({"m", "value"}).value_or(fmt::kNone);
    e.number_slot = out;  // set below, once entries are sorted
    entries.push_back(std::move(e));
  }
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.lemma, a.inflection) < std::tie(b.lemma, b.inflection);
  });
  for (std::uint32_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    // By the slot the entry was made for, not by its inflection: without a Plural that
    // admits NumberType, the plural entry is uninflected like any other.
    if (e.number_slot) *e.number_slot = i;
    std::uint32_t nodes = L.emit_fs(e.fs);
    L.w.add(fmt::SectionId::LexEntries,
            fmt::LexEntryRecord{L.w.intern(e.lemma), e.inflection, e.construction, e.token, nodes,
                                static_cast<std::uint32_t>(e.fs.nodes.size()), e.value_node});
  }
  L.w.declare(fmt::SectionId::LexEntries, sizeof(fmt::LexEntryRecord));
}

void lower_tokens(Lowering& L) {
  for (const TokenInfo& t : L.g.tokens) {
    std::uint32_t count = 0;
    std::uint32_t begin = L.w.count(fmt::SectionId::ConstraintText);
    for (const ConstraintInfo& k : t.constraints) {
      L.w.add(fmt::SectionId::ConstraintText, L.w.intern(constraint_text(L.g, k, false)));
      ++count;
    }
    L.w.add(fmt::SectionId::Tokens, fmt::TokenRecord{L.w.intern(t.lemma), t.parent, begin, count});
  }
  L.w.declare(fmt::SectionId::Tokens, sizeof(fmt::TokenRecord));
  L.w.declare(fmt::SectionId::ConstraintText, sizeof(std::uint32_t));
}

void lower_parameters(Lowering& L, std::uint32_t number_singular, std::uint32_t number_plural) {
  const Grammar& g = L.g;
  const Parameters& p = g.parameters;
  fmt::ParametersRecord r{};
  r.beam_size = p.beam_size;
  r.beam_width = p.beam_width;
  r.num_analyses = p.num_analyses;
  r.flags = (p.robust ? fmt::kRobust : 0u) | (p.variable_beam ? fmt::kVariableBeam : 0u);
  r.multi_root_penalty = p.multi_root_penalty;
  r.default_omission_prob =
      p.default_omission_prob.value_or(std::numeric_limits<double>::quiet_NaN());
  r.root = g.root == kNoIndex ? fmt::kNone : g.root;
  r.unknown_word = g.unknown_word == kNoIndex ? fmt::kNone : g.unknown_word;
  r.number_singular = number_singular;
  r.number_plural = number_plural;
  r.general_type_cxn = g.general_type_cxn == kNoIndex ? fmt::kNone : g.general_type_cxn;
  std::string name =
      L.project.prefs ? std::string(L.project.sources.path(L.project.prefs->file)) : "";
  r.grammar_name = L.w.intern(name.substr(name.find_last_of('/') + 1));
  L.w.add(fmt::SectionId::Parameters, r);
}

}  // namespace

void lower_lexicon(Lowering& L) {
  lower_orths(L);
  Lexicon lex = collect_lexicon(L);
  lower_forms(L, lex);
  std::uint32_t singular = fmt::kNone, plural = fmt::kNone;
  lower_entries(L, lex, singular, plural);
  lower_tokens(L);
  lower_parameters(L, singular, plural);
}

}  // namespace ecgc::lower
