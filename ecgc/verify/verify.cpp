#include "verify.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace ecgc {
namespace {

namespace fmt = construe::format;

struct Comparison {
  const Grammar& g;
  const Project& project;
  const construe::Table& t;
  std::vector<std::string> diffs;

  void differ(std::string what) {
    if (diffs.size() < 50) diffs.push_back(std::move(what));
  }

  std::uint32_t type_id(Type type) const {
    return t.lattice(static_cast<fmt::Lattice>(type.lattice)).first_type + type.index;
  }
  std::string table_type(std::uint32_t id) const {
    return id == fmt::kNone ? "(none)" : std::string(t.type_name(id));
  }
  std::string grammar_type(const std::optional<Type>& type) const {
    return type ? std::string(g.name(*type)) : "(none)";
  }

  void types() {
    for (std::uint32_t l = 0; l < fmt::kLatticeCount; ++l) {
      auto lattice = static_cast<Lattice>(l);
      const fmt::LatticeRecord& lr = t.lattice(static_cast<fmt::Lattice>(l));
      if (lr.count != g.lattice_size(lattice)) {
        differ(std::string(lattice_name(lattice)) + " count: grammar " +
               std::to_string(g.lattice_size(lattice)) + ", table " + std::to_string(lr.count));
        continue;
      }
      for (std::uint32_t i = 0; i < lr.count; ++i) {
        Type a{lattice, i};
        if (t.type_name(lr.first_type + i) != g.name(a)) {
          differ("type " + std::string(g.name(a)) + " is named " +
                 std::string(t.type_name(lr.first_type + i)) + " in the table");
        }
        for (std::uint32_t j = 0; j < lr.count; ++j) {
          if (g.subtype(a, Type{lattice, j}) != t.subtype(lr.first_type + i, lr.first_type + j)) {
            differ("subtype relation of " + std::string(g.name(a)) + " and " +
                   std::string(g.name(Type{lattice, j})) + " differs");
          }
        }
      }
    }
  }

  void roles(const std::string& owner, const std::vector<RoleInfo>& expected,
             std::span<const fmt::RoleRecord> actual) {
    if (expected.size() != actual.size()) {
      differ(owner + ": " + std::to_string(expected.size()) + " roles, table has " +
             std::to_string(actual.size()));
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      std::uint32_t tt = expected[i].type ? type_id(*expected[i].type) : fmt::kNone;
      if (t.str(actual[i].name) != expected[i].name || actual[i].type != tt) {
        differ(owner + ": role " + expected[i].name + " : " + grammar_type(expected[i].type) +
               " is " + std::string(t.str(actual[i].name)) + " : " + table_type(actual[i].type));
      }
    }
  }

  void schemas() {
    if (t.schemas().size() != g.schemas.size()) {
      differ("schema count differs");
      return;
    }
    for (std::uint32_t i = 0; i < g.schemas.size(); ++i) {
      roles("schema " + g.schemas[i].name, g.schemas[i].roles, t.roles(t.schemas()[i]));
      if (t.schemas()[i].constraints_count != g.schemas[i].constraints.size()) {
        differ("schema " + g.schemas[i].name + ": constraint count differs");
      }
    }
  }

  void constructions() {
    if (t.constructions().size() != g.constructions.size()) {
      differ("construction count differs");
      return;
    }
    for (std::uint32_t c = 0; c < g.constructions.size(); ++c) {
      const ConstructionInfo& x = g.constructions[c];
      const fmt::ConstructionRecord& r = t.construction(c);
      std::string who = "construction " + x.name;
      if (((r.flags & fmt::kGeneral) != 0) != x.general ||
          ((r.flags & fmt::kLexical) != 0) != x.lexical() ||
          ((r.flags & fmt::kPhrasal) != 0) != x.phrasal()) {
        differ(who + ": kind differs");
      }
      auto pole = [&](const std::optional<Type>& a, std::uint32_t b, const char* name) {
        if ((a ? type_id(*a) : fmt::kNone) != b) {
          differ(who + ": " + name + " pole " + grammar_type(a) + " is " + table_type(b));
        }
      };
      pole(x.constructional_type, r.constructional_type, "constructional");
      pole(x.form_type, r.form_type, "form");
      pole(x.meaning_type, r.meaning_type, "meaning");
      std::string orth = x.orth ? x.orth->substr(1, x.orth->size() - 2) : "";
      if ((r.orth == fmt::kNone ? "" : std::string(t.str(r.orth))) != orth)
        differ(who + ": orth differs");
      auto ks = t.constituents(r);
      if (ks.size() != x.constituents.size()) {
        differ(who + ": constituent count differs");
      } else {
        for (std::size_t k = 0; k < ks.size(); ++k) {
          const ConstituentInfo& e = x.constituents[k];
          std::uint32_t tt =
              e.type == kNoIndex ? fmt::kNone : type_id(Type{Lattice::Construction, e.type});
          if (t.str(ks[k].name) != e.name || ks[k].type != tt ||
              ((ks[k].flags & fmt::kOptional) != 0) !=
                  (e.marker == ast::ConstituentMarker::Optional)) {
            differ(who + ": constituent " + e.name + " differs");
          }
        }
      }
      roles(who + " (evokes)", x.evokes, t.evokes(r));
      if (r.constraints_count != x.constraints.size()) differ(who + ": constraint count differs");
      bool lexical_ok = !x.lexical() || x.general || r.nodes_count > 0 || x.cyclic;
      if (!lexical_ok) differ(who + ": no feature structure in the table");
    }
  }

  void tokens() {
    if (t.tokens().size() != g.tokens.size()) {
      differ("token count differs");
      return;
    }
    for (std::size_t i = 0; i < g.tokens.size(); ++i) {
      const fmt::TokenRecord& r = t.tokens()[i];
      if (t.str(r.lemma) != g.tokens[i].lemma || r.parent != g.tokens[i].parent ||
          r.constraints_count != g.tokens[i].constraints.size()) {
        differ("token " + g.tokens[i].lemma + " differs");
      }
    }
  }

  // The orth lookup: every lexical construction the analyzer can use (an instance, not the
  // unknown-word fallback, not a token parent with orth "*") is found under its orth, and
  // nothing else is there.
  void orths() {
    std::size_t expected = 0;
    for (std::uint32_t c = 0; c < g.constructions.size(); ++c) {
      const ConstructionInfo& x = g.constructions[c];
      bool token_parent = g.general_type_cxn != kNoIndex &&
                          g.subtype(Type{Lattice::Construction, c},
                                    Type{Lattice::Construction, g.general_type_cxn});
      if (!x.lexical() || !x.orth || t.construction(c).nodes_count == 0 || c == g.unknown_word ||
          token_parent) {
        continue;
      }
      ++expected;
      std::string orth = x.orth->substr(1, x.orth->size() - 2);
      auto found = t.orths(orth);
      if (std::none_of(found.begin(), found.end(),
                       [&](const fmt::OrthRecord& o) { return o.construction == c; })) {
        differ("construction " + x.name + " is not found under its orth '" + orth + "'");
      }
    }
    if (t.all_orths().size() != expected) {
      differ("orth count: grammar " + std::to_string(expected) + ", table " +
             std::to_string(t.all_orths().size()));
    }
  }

  // Every lexical entry belongs to its token (or is a number entry of NumberType), carries
  // an inflection some word form of its lemma has, and is found by the entry lookup.
  void entries() {
    std::set<std::pair<std::string, std::string>> lemma_keys;  // (lemma, inflection key)
    for (const ast::MorphDictionary& d : project.morphologies) {
      for (const ast::MorphForm& f : d.forms) {
        for (const ast::MorphAnalysis& a : f.analyses) {
          std::string key;
          for (const std::string& n : a.inflections)
            key += (key.empty() ? "" : ",") + n;
          lemma_keys.emplace(a.lemma, key);
        }
      }
    }
    auto all = t.all_entries();
    for (std::size_t i = 0; i < all.size(); ++i) {
      const fmt::LexEntryRecord& e = all[i];
      std::string lemma(t.str(e.lemma));
      std::string key =
          e.inflection == fmt::kNone ? "" : std::string(t.str(t.inflections()[e.inflection].key));
      std::string who = "lexical entry " + std::to_string(i) + " ('" + lemma + "', " + key + ")";
      if (e.token != fmt::kNone) {
        if (e.token >= g.tokens.size() || g.tokens[e.token].lemma != lemma ||
            g.tokens[e.token].parent != e.construction) {
          differ(who + " does not match its token");
        }
        if (!lemma_keys.contains({lemma, key})) differ(who + ": no word form has this analysis");
      } else if (e.construction != g.number_type) {
        differ(who + " has no token and is not a number entry");
      }
      auto found = t.entries(lemma, e.inflection);
      if (std::none_of(found.begin(), found.end(),
                       [&](const fmt::LexEntryRecord& f) { return &f == &e; })) {
        differ(who + " is not found by the entry lookup");
      }
    }
  }

  void parameters() {
    const fmt::ParametersRecord& r = t.parameters();
    const Parameters& p = g.parameters;
    auto index = [](std::uint32_t i) { return i == kNoIndex ? fmt::kNone : i; };
    if (r.beam_size != p.beam_size || r.num_analyses != p.num_analyses ||
        r.multi_root_penalty != p.multi_root_penalty ||
        ((r.flags & fmt::kRobust) != 0) != p.robust) {
      differ("analyzer parameters differ");
    }
    if (r.root != index(g.root) || r.unknown_word != index(g.unknown_word) ||
        r.general_type_cxn != index(g.general_type_cxn)) {
      differ("ROOT, the unknown-word construction or the token parent differs");
    }
    for (std::uint32_t e : {r.number_singular, r.number_plural}) {
      if (e != fmt::kNone && t.all_entries()[e].construction != g.number_type) {
        differ("a number entry is not of NumberType");
      }
    }
  }

  void forms() {
    std::map<std::string, std::set<std::pair<std::string, std::string>>> expected;
    for (const ast::MorphDictionary& d : project.morphologies) {
      for (const ast::MorphForm& f : d.forms) {
        for (const ast::MorphAnalysis& a : f.analyses) {
          std::string key;
          for (const std::string& n : a.inflections)
            key += (key.empty() ? "" : ",") + n;
          expected[f.form].emplace(a.lemma, key);
        }
      }
    }
    if (expected.size() != t.forms().size()) {
      differ("word form count: grammar " + std::to_string(expected.size()) + ", table " +
             std::to_string(t.forms().size()));
    }
    for (const auto& [form, analyses] : expected) {
      const fmt::FormRecord* f = t.form(form);
      if (!f) {
        differ("word form '" + form + "' is missing from the table");
        continue;
      }
      std::set<std::pair<std::string, std::string>> actual;
      for (const fmt::AnalysisRecord& a : t.analyses(*f)) {
        actual.emplace(t.str(a.lemma), t.str(t.inflections()[a.inflection].key));
      }
      if (actual != analyses) differ("analyses of word form '" + form + "' differ");
    }
  }
};

}  // namespace

std::vector<std::string> compare_with_table(const Grammar& grammar, const Project& project,
                                            const construe::Table& table) {
  Comparison c{grammar, project, table, {}};
  c.types();
  c.schemas();
  c.constructions();
  c.tokens();
  c.orths();
  c.entries();
  c.parameters();
  c.forms();
  return std::move(c.diffs);
}

}  // namespace ecgc
