// Tokens, the inflection table and the word-form dictionaries (ecg-language.md sections 6
// and 7; checks T2, T4, T5, A13 and the recommended token lint).
#include <algorithm>
#include <map>
#include <set>

#include "resolve_internal.hpp"

namespace ecgc::detail {
namespace {

ConstraintInfo token_constraint(ResolveContext& ctx, const ast::TokenConstraint& t,
                                BlockKind block) {
  const Grammar& g = ctx.grammar;
  ConstraintInfo info;
  info.block = block;
  info.lhs = strip_self(t.chain.parts);
  info.value_text = t.value.text;
  switch (t.value.kind) {
    case ast::Value::Kind::Ontology:
      info.value_type = g.find(Lattice::Ontology, t.value.text);
      if (!info.value_type && !ontology_unchecked(ctx)) {
        ctx.report("unknown-ontology-type", t.value.span,
                   "'@" + t.value.text + "' is not a type of the ontology");
      }
      break;
    case ast::Value::Kind::String:
      break;
    case ast::Value::Kind::Name:
      info.value_type = g.find(Lattice::Schema, t.value.text);
      if (!info.value_type) {
        report_missing(ctx, "bad-filler", t.value.span,
                       "'" + t.value.text + "' names no schema; a bare filler must be a schema",
                       t.value.text);
      }
      break;
    case ast::Value::Kind::Chain:
      ctx.report("assign-from-chain", t.value.span,
                 "the value '" + t.value.text +
                     "' is a slot chain; it must be @type, "
                     "\"string\" or a schema name");
      break;
  }
  info.value_kind = t.value.kind == ast::Value::Kind::String ? ConstraintInfo::ValueKind::String
                    : !info.value_type                       ? ConstraintInfo::ValueKind::Invalid
                    : t.value.kind == ast::Value::Kind::Ontology
                        ? ConstraintInfo::ValueKind::Ontology
                        : ConstraintInfo::ValueKind::SchemaName;
  return info;
}

// Checks a token constraint against its parent's constraints (section 6.2, T4).
void check_token_constraint(ResolveContext& ctx, const ast::TokenEntry& e,
                            const ast::TokenConstraint& t, const ConstraintInfo& info,
                            const ConstructionInfo& parent) {
  const Grammar& g = ctx.grammar;
  std::string chain = t.chain.text();
  const ConstraintInfo* match = nullptr;
  for (const ConstraintInfo& k : parent.constraints) {
    if (k.block != BlockKind::Meaning && k.block != BlockKind::Constructional) continue;
    if (k.source->lhs.text() == chain) {
      match = &k;
      if (k.overridable()) break;
    }
  }
  if (!match) {
    std::string hint;
    for (const ConstraintInfo& k : parent.constraints) {
      if (k.lhs == info.lhs && k.source->lhs.text() != chain) {
        hint = "; the parent writes it as '" + k.source->lhs.text() + "' and the match is textual";
        break;
      }
    }
    ctx.report("token-chain-not-in-parent", t.chain.span,
               "token '" + e.lemma.text + "': '" + chain + "' is not constrained by '" +
                   parent.name +
                   "' (a token may only set chains its parent's meaning or "
                   "constructional block constrains)" +
                   hint);
    return;
  }
  if (match->value_kind == ConstraintInfo::ValueKind::Ontology &&
      info.value_kind == ConstraintInfo::ValueKind::Ontology && info.value_type &&
      match->value_type && !g.subtype(*info.value_type, *match->value_type)) {
    ctx.report("token-value-not-subtype", t.value.span,
               "token '" + e.lemma.text + "': @" + info.value_text + " is not a subtype of @" +
                   match->value_text + ", which '" + parent.name + "' assigns to '" + chain + "'");
  }
}

std::string token_key(const ast::TokenEntry& e) {
  std::vector<std::string> parts;
  for (const auto& c : e.constraints)
    parts.push_back(c.chain.text() + "<--" + c.value.text);
  std::sort(parts.begin(), parts.end());
  std::string key = e.lemma.text + "::" + e.parent.text;
  for (const auto& p : parts)
    key += "::" + p;
  return key;
}

void resolve_tokens(ResolveContext& ctx) {
  Grammar& g = ctx.grammar;
  std::map<std::string, Span> seen;
  for (const ast::TokenFile& file : ctx.project.tokens) {
    for (const ast::TokenEntry& e : file.entries) {
      auto [it, fresh] = seen.try_emplace(token_key(e), e.span);
      if (!fresh) {
        auto& d = ctx.report("duplicate-token", e.span,
                             "token '" + e.lemma.text + "' with parent '" + e.parent.text +
                                 "' and the same constraints is listed twice");
        d.notes.push_back({it->second, "first entry"});
        continue;
      }
      std::optional<Type> parent = g.find(Lattice::Construction, e.parent.text);
      if (!parent) {
        report_missing(ctx, "token-type-missing", e.parent.span,
                       "token '" + e.lemma.text + "': parent construction '" + e.parent.text +
                           "' is not defined",
                       e.parent.text);
        continue;
      }
      TokenInfo info;
      info.lemma = e.lemma.text;
      info.parent = parent->index;
      info.span = e.span;
      const ConstructionInfo& pc = g.constructions[parent->index];
      for (const ast::TokenConstraint& t : e.constraints) {
        ConstraintInfo k = token_constraint(ctx, t, BlockKind::Meaning);
        check_token_constraint(ctx, e, t, k, pc);
        info.constraints.push_back(std::move(k));
      }
      g.tokens.push_back(std::move(info));
    }
  }
}

void resolve_inflections(ResolveContext& ctx) {
  Grammar& g = ctx.grammar;
  if (!ctx.project.inflections) return;
  std::map<std::string, std::size_t> by_key;
  std::map<std::string, std::size_t> unknown_admitted;  // name -> its diagnostic
  for (const ast::InflectionEntry& e : ctx.project.inflections->entries) {
    auto [it, fresh] = by_key.try_emplace(e.key, g.inflections.size());
    if (fresh) {
      InflectionInfo info;
      info.key = e.key;
      info.span = e.span;
      g.inflections.push_back(std::move(info));
    }
    InflectionInfo& info = g.inflections[it->second];
    auto& list = e.meaning_section ? info.meaning : info.constructional;
    (e.meaning_section ? info.in_meaning : info.in_constructional) = true;
    list.clear();  // a repeated key: the later line wins, as in the ICSI reader
    for (const ast::TokenConstraint& t : e.constraints) {
      list.push_back(token_constraint(
          ctx, t, e.meaning_section ? BlockKind::Meaning : BlockKind::Constructional));
    }
    if (!e.meaning_section) continue;
    info.constructions.clear();
    for (const ast::Name& n : e.constructions) {
      if (auto c = g.find(Lattice::Construction, n.text)) {
        info.constructions.push_back(c->index);
      } else {
        // The ICSI analyzer compares the names of a word's construction and its ancestors
        // with this list; a name no construction has never matches, and nothing else happens.
        // Reported once per name; later entries admitting it are notes.
        auto [seen, first] = unknown_admitted.try_emplace(n.text, ctx.diags.items().size());
        if (!first) {
          ctx.diags.items()[seen->second].notes.push_back(
              {n.span, "'" + n.text + "' is also admitted here"});
          continue;
        }
        auto& d = ctx.report("inflection-unknown-construction", n.span,
                             "inflection '" + e.key + "' admits '" + n.text +
                                 "', which is not a defined construction; the ICSI analyzer "
                                 "never matches it, and neither does ecgc");
        add_where_defined_note(ctx, d, n.text);
      }
    }
  }
  std::sort(g.inflections.begin(), g.inflections.end(),
            [](const InflectionInfo& a, const InflectionInfo& b) { return a.key < b.key; });
}

std::string inflection_key(const std::vector<std::string>& names) {
  std::string key;
  for (const std::string& n : names) {
    if (!key.empty()) key += ',';
    key += n;
  }
  return key;
}

// Keeps the word forms that can matter (section 7.1): the form or one of its lemmas is an
// orth lexeme of the grammar or a token lemma.
void resolve_word_forms(ResolveContext& ctx) {
  Grammar& g = ctx.grammar;
  std::set<std::string, std::less<>> lexemes, token_lemmas;
  for (const ConstructionInfo& c : g.constructions) {
    if (c.orth && c.orth->size() >= 2) lexemes.insert(c.orth->substr(1, c.orth->size() - 2));
  }
  for (const TokenInfo& t : g.tokens)
    token_lemmas.insert(t.lemma);
  std::map<std::string, WordForm, std::less<>> forms;
  std::set<std::string, std::less<>> lemmas_seen;
  for (const ast::MorphDictionary& dict : ctx.project.morphologies) {
    for (const ast::MorphForm& f : dict.forms) {
      for (const ast::MorphAnalysis& a : f.analyses)
        lemmas_seen.insert(a.lemma);
      bool relevant = lexemes.contains(f.form) || token_lemmas.contains(f.form);
      for (const ast::MorphAnalysis& a : f.analyses) {
        relevant = relevant || lexemes.contains(a.lemma) || token_lemmas.contains(a.lemma);
      }
      if (!relevant) continue;
      WordForm& w = forms[f.form];
      if (w.form.empty()) {
        w.form = f.form;
        w.span = f.span;
      }
      for (const ast::MorphAnalysis& a : f.analyses) {
        WordAnalysis wa{a.lemma, inflection_key(a.inflections)};
        bool dup = std::any_of(w.analyses.begin(), w.analyses.end(), [&](const WordAnalysis& x) {
          return x.lemma == wa.lemma && x.inflection == wa.inflection;
        });
        if (!dup) w.analyses.push_back(std::move(wa));
      }
    }
  }
  for (auto& [form, w] : forms)
    g.word_forms.push_back(std::move(w));

  std::set<std::string> reported;
  for (const TokenInfo& t : g.tokens) {
    if (!lemmas_seen.contains(t.lemma) && reported.insert(t.lemma).second) {
      ctx.report("token-without-morphology", t.span,
                 "token lemma '" + t.lemma +
                     "' is not the lemma of any word form in the "
                     "MORPHOLOGY_PATH dictionaries, so no input word can reach it");
    }
  }
}

// A13: a word form whose inflection a token could take must be in both table sections.
void check_inflections_present(ResolveContext& ctx) {
  const Grammar& g = ctx.grammar;
  // Without a table at all, missing-table-path (or missing-file) says so once.
  if (g.word_forms.empty() || !ctx.project.inflections) return;
  std::set<std::string, std::less<>> token_lemmas;
  for (const TokenInfo& t : g.tokens)
    token_lemmas.insert(t.lemma);
  std::set<std::string> reported;
  for (const WordForm& w : g.word_forms) {
    for (const WordAnalysis& a : w.analyses) {
      if (!token_lemmas.contains(a.lemma)) continue;
      auto it =
          std::lower_bound(g.inflections.begin(), g.inflections.end(), a.inflection,
                           [](const InflectionInfo& i, const std::string& k) { return i.key < k; });
      bool meaning = it != g.inflections.end() && it->key == a.inflection && it->in_meaning;
      bool constructional =
          it != g.inflections.end() && it->key == a.inflection && it->in_constructional;
      if ((meaning && constructional) || !reported.insert(a.inflection).second) continue;
      ctx.report("inflection-missing", w.span,
                 "word form '" + w.form + "' (lemma '" + a.lemma + "', a token) has inflection '" +
                     a.inflection + "', which the TABLE_PATH table lacks in its " +
                     (!meaning && !constructional ? "Meaning and Constructional sections"
                      : !meaning                  ? "Meaning section"
                                                  : "Constructional section") +
                     "; the ICSI analyzer fails on this word");
    }
  }
}

}  // namespace

void resolve_lexicon(ResolveContext& ctx) {
  resolve_tokens(ctx);
  resolve_inflections(ctx);
  resolve_word_forms(ctx);
  check_inflections_present(ctx);
}

}  // namespace ecgc::detail
