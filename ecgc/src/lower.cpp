// Lowering of types, schemas and constructions into table sections (docs/table-format.md).
#include <xxhash.h>
#include <algorithm>
#include <cmath>

#include "lower_internal.hpp"

namespace ecgc {
namespace lower {
namespace {

constexpr double kImpossible = -1e300;  // the log of probability 0

double log_prob(double p) {
  return p <= 0 ? kImpossible : std::log(p);
}

void lower_types(Lowering& L) {
  const Grammar& g = L.g;
  std::uint32_t next = 0;
  for (std::uint32_t l = 0; l < fmt::kLatticeCount; ++l) {
    L.first_type[l] = next;
    next += static_cast<std::uint32_t>(g.lattice_size(static_cast<Lattice>(l)));
  }
  std::uint32_t ancestor_words = 0, parent_count = 0;
  for (std::uint32_t l = 0; l < fmt::kLatticeCount; ++l) {
    auto lattice = static_cast<Lattice>(l);
    auto n = static_cast<std::uint32_t>(g.lattice_size(lattice));
    std::uint32_t words = (n + 63) / 64;
    L.w.add(fmt::SectionId::Lattices,
            fmt::LatticeRecord{L.first_type[l], n, words, ancestor_words});
    for (std::uint32_t i = 0; i < n; ++i) {
      const TypeSet& anc = g.ancestors[l][i];
      for (std::uint32_t k = 0; k < words; ++k) {
        L.w.add(fmt::SectionId::Ancestors, k < anc.bits.size() ? anc.bits[k] : std::uint64_t{0});
      }
      ancestor_words += words;
      const std::vector<std::uint32_t>* parents = nullptr;
      switch (lattice) {
        case Lattice::Schema:
          parents = &g.schemas[i].parents;
          break;
        case Lattice::Construction:
          parents = &g.constructions[i].parents;
          break;
        case Lattice::Map:
          parents = &g.maps[i].parents;
          break;
        case Lattice::Situation:
          parents = &g.situations[i].parents;
          break;
        case Lattice::Ontology:
          parents = &g.ontology[i].parents;
          break;
      }
      L.w.add(fmt::SectionId::Types,
              fmt::TypeRecord{L.w.intern(g.name(Type{lattice, i})), l, parent_count,
                              static_cast<std::uint32_t>(parents->size())});
      for (std::uint32_t p : *parents) {
        L.w.add(fmt::SectionId::TypeParents, L.type_id(Type{lattice, p}));
        ++parent_count;
      }
    }
  }
  L.w.declare(fmt::SectionId::TypeParents, sizeof(std::uint32_t));
}

std::uint32_t emit_roles(Lowering& L, const std::vector<RoleInfo>& roles, Lattice owner) {
  std::uint32_t begin = L.w.count(fmt::SectionId::Roles);
  for (const RoleInfo& r : roles) {
    L.w.add(fmt::SectionId::Roles,
            fmt::RoleRecord{
                L.w.intern(r.name), L.type_id(r.type), static_cast<std::uint32_t>(r.kind),
                r.declared_in == kNoIndex ? fmt::kNone : L.type_id(Type{owner, r.declared_in})});
  }
  return begin;
}

void lower_schemas(Lowering& L) {
  L.w.declare(fmt::SectionId::Roles, sizeof(fmt::RoleRecord));
  for (std::uint32_t i = 0; i < L.g.schemas.size(); ++i) {
    const SchemaInfo& s = L.g.schemas[i];
    std::uint32_t roles = emit_roles(L, s.roles, Lattice::Schema);
    std::uint32_t count = 0;
    std::uint32_t texts = L.emit_constraint_texts(s.constraints, count);
    L.w.add(fmt::SectionId::Schemas,
            fmt::SchemaRecord{L.type_id(Type{Lattice::Schema, i}), roles,
                              static_cast<std::uint32_t>(s.roles.size()), texts, count});
  }
}

// Constituent names that some chain reaches through a constituent slot (`core.vp.m`): the
// analyzer must keep those when it trims finished constituents from a feature structure.
void find_reached_constituents(Lowering& L) {
  const Grammar& g = L.g;
  auto walk = [&](Type context, const std::vector<std::string>& parts) {
    std::optional<Type> cur = context;
    for (std::size_t i = 0; i < parts.size() && cur && cur->valid(); ++i) {
      std::optional<Step> step = find_step(g, *cur, parts[i]);
      if (!step) return;
      if (i > 0 && step->kind == RoleInfo::Kind::Constituent) L.keep_names.insert(parts[i]);
      cur = step->type;
    }
  };
  for (std::uint32_t c = 0; c < g.constructions.size(); ++c) {
    for (const ConstraintInfo& k : g.constructions[c].constraints) {
      walk(Type{Lattice::Construction, c}, k.lhs);
      walk(Type{Lattice::Construction, c}, k.rhs);
    }
  }
}

void instantiate_all(Lowering& L) {
  const Grammar& g = L.g;
  L.instances.resize(g.constructions.size());
  struct Failure {
    std::string why;
    const ConstraintInfo* failed = nullptr;
  };
  std::vector<std::optional<Failure>> failures(g.constructions.size());
  for (std::uint32_t c = 0; c < g.constructions.size(); ++c) {
    const ConstructionInfo& x = g.constructions[c];
    if (x.constituents.size() > fmt::kMaxConstituents) {
      L.diags.report("too-many-constituents", x.def->name.span,
                     "construction '" + x.name + "' has " + std::to_string(x.constituents.size()) +
                         " constituents; the table orders at most " +
                         std::to_string(fmt::kMaxConstituents));
      continue;
    }
    Failure f;
    L.instances[c] = instantiate(g, c, f.why, &f.failed);
    if (!L.instances[c]) failures[c] = std::move(f);
  }
  // Reported once all are tried, and only where the failure starts: a construction whose
  // parent already fails inherits the contradiction.
  for (std::uint32_t c = 0; c < g.constructions.size(); ++c) {
    if (!failures[c]) continue;
    const ConstructionInfo& x = g.constructions[c];
    bool parent_failed = std::any_of(x.parents.begin(), x.parents.end(),
                                     [&](std::uint32_t p) { return !L.instances[p]; });
    if (parent_failed || x.def->damaged) continue;
    const Failure& f = *failures[c];
    bool here = f.failed && f.failed->written_in == c;
    auto& d = L.diags.report(
        "constraints-do-not-unify", here ? f.failed->source->span : x.def->name.span,
        "the constraints of '" + x.name + "' contradict each other: " + f.why +
            (f.failed ? " (applying '" + f.failed->source->lhs.text() + " ...')" : "") +
            "; no instance of it can ever be built");
    if (f.failed && !here) d.notes.push_back({f.failed->source->span, "the constraint applied"});
  }
}

void count_concrete(Lowering& L) {
  const Grammar& g = L.g;
  L.concrete_below.assign(g.constructions.size(), 0);
  for (std::uint32_t c = 0; c < g.constructions.size(); ++c) {
    const ConstructionInfo& x = g.constructions[c];
    if (x.general || x.morph) continue;
    for (std::uint32_t t = 0; t < g.constructions.size(); ++t) {
      if (g.subtype(Type{Lattice::Construction, c}, Type{Lattice::Construction, t})) {
        ++L.concrete_below[t];
      }
    }
  }
}

struct Costs {
  double local, omit;
};

Costs constituent_costs(const ConstituentInfo& k) {
  const auto& p = k.probabilities;
  switch (k.marker) {
    case ast::ConstituentMarker::Optional:
      if (p.empty()) return {std::log(0.5), std::log(0.5)};
      return {log_prob(p[0]), log_prob(1 - p[0])};
    case ast::ConstituentMarker::Extraposed:
      return {0.0, kImpossible};
    case ast::ConstituentMarker::None:
      break;
  }
  if (p.empty()) return {0.0, kImpossible};
  if (p.size() == 1) return {log_prob(p[0]), log_prob(1 - p[0])};
  return {log_prob(p[0] * p[1]), log_prob(1 - p[0])};
}

std::size_t index_of(const ConstructionInfo& c, const std::vector<std::string>& chain) {
  if (chain.empty()) return kNoIndex;
  for (std::size_t i = 0; i < c.constituents.size(); ++i) {
    if (c.constituents[i].name == chain.front()) return i;
  }
  return kNoIndex;
}

// Predecessor masks from before/meets (section 11.2): a `before` aimed at a constituent in
// a meets chain is redirected to the chain's start; the order is closed transitively.
void order_masks(const ConstructionInfo& c, std::vector<std::uint64_t>& pred,
                 std::vector<std::uint64_t>& meets_before) {
  const std::size_t n = c.constituents.size();
  pred.assign(n, 0);
  meets_before.assign(n, 0);
  std::vector<std::size_t> meets_prev(n, kNoIndex);
  for (const ConstraintInfo& k : c.constraints) {
    if (k.block != BlockKind::Form || k.source->ignored) continue;
    if (k.source->op != ast::ConstraintOp::Meets) continue;
    std::size_t a = index_of(c, k.lhs), b = index_of(c, k.rhs);
    if (a == kNoIndex || b == kNoIndex || a == b) continue;
    meets_prev[b] = a;
    meets_before[b] |= std::uint64_t{1} << a;
    pred[b] |= std::uint64_t{1} << a;
  }
  auto chain_start = [&](std::size_t x) {
    for (std::size_t steps = 0; meets_prev[x] != kNoIndex && steps < n; ++steps)
      x = meets_prev[x];
    return x;
  };
  for (const ConstraintInfo& k : c.constraints) {
    if (k.block != BlockKind::Form || k.source->ignored) continue;
    if (k.source->op != ast::ConstraintOp::Before) continue;
    std::size_t a = index_of(c, k.lhs), b = index_of(c, k.rhs);
    if (a == kNoIndex || b == kNoIndex || a == b) continue;
    std::size_t target = chain_start(b);
    if (target != a) pred[target] |= std::uint64_t{1} << a;
    pred[b] |= std::uint64_t{1} << a;
  }
  for (std::size_t round = 0; round < n; ++round) {  // transitive closure
    bool changed = false;
    for (std::size_t x = 0; x < n; ++x) {
      std::uint64_t m = pred[x];
      for (std::size_t y = 0; y < n; ++y) {
        if ((pred[x] >> y) & 1u) m |= pred[y];
      }
      m &= ~(std::uint64_t{1} << x);  // a cycle is reported by the checker; never self
      if (m != pred[x]) {
        pred[x] = m;
        changed = true;
      }
    }
    if (!changed) break;
  }
}

struct ConstituentWork {
  std::uint32_t owner, local;  // construction, index among its constituents
  std::vector<std::uint64_t> fillers, predictions;
  bool first_able = false;
};

void set_bit(std::vector<std::uint64_t>& bits, std::uint32_t i) {
  bits[i / 64] |= std::uint64_t{1} << (i % 64);
}
bool has_bit(const std::vector<std::uint64_t>& bits, std::uint32_t i) {
  return (bits[i / 64] >> (i % 64)) & 1u;
}

void lower_constructions(Lowering& L) {
  const Grammar& g = L.g;
  const auto n = static_cast<std::uint32_t>(g.constructions.size());
  L.construction_words = std::max<std::uint32_t>(1, (n + 63) / 64);
  L.instance_nodes.assign(n, fmt::kNone);
  L.constituent_base.assign(n, 0);

  // Constituent work items, with static filler tests (section 11.2, last point).
  std::vector<ConstituentWork> work;
  std::vector<std::vector<std::uint64_t>> preds(n), meets(n);
  for (std::uint32_t c = 0; c < n; ++c) {
    const ConstructionInfo& x = g.constructions[c];
    L.constituent_base[c] = static_cast<std::uint32_t>(work.size());
    if (x.constituents.size() > fmt::kMaxConstituents) continue;
    order_masks(x, preds[c], meets[c]);
    std::uint64_t omissible = 0;
    for (std::size_t k = 0; k < x.constituents.size(); ++k) {
      if (constituent_costs(x.constituents[k]).omit > kImpossible)
        omissible |= std::uint64_t{1} << k;
    }
    for (std::uint32_t k = 0; k < x.constituents.size(); ++k) {
      ConstituentWork cw{c, k, std::vector<std::uint64_t>(L.construction_words, 0), {}, false};
      cw.first_able = (preds[c][k] & ~omissible) == 0;
      const ConstituentInfo& info = x.constituents[k];
      std::optional<std::uint32_t> slot;
      if (L.instances[c]) slot = L.instances[c]->path({info.name});
      if (slot && info.type != kNoIndex && L.usable(c)) {
        for (std::uint32_t f = 0; f < n; ++f) {
          if (!L.usable(f)) continue;
          if (!g.subtype(Type{Lattice::Construction, f}, Type{Lattice::Construction, info.type}))
            continue;
          if (can_fill(g, *L.instances[c], *slot, *L.instances[f])) set_bit(cw.fillers, f);
        }
      }
      cw.predictions = cw.fillers;
      work.push_back(std::move(cw));
    }
  }
  // Left-corner closure: what can start a constituent is what fills it, and what can start
  // a first constituent of a phrasal filler.
  for (bool changed = true; changed;) {
    changed = false;
    for (ConstituentWork& cw : work) {
      for (std::uint32_t f = 0; f < n; ++f) {
        if (!has_bit(cw.fillers, f) && !has_bit(cw.predictions, f)) continue;
        const ConstructionInfo& fx = g.constructions[f];
        if (!fx.phrasal()) continue;
        for (std::uint32_t q = 0; q < fx.constituents.size(); ++q) {
          const ConstituentWork& first = work[L.constituent_base[f] + q];
          if (!first.first_able) continue;
          for (std::uint32_t i = 0; i < L.construction_words; ++i) {
            std::uint64_t merged = cw.predictions[i] | first.predictions[i];
            if (merged != cw.predictions[i]) {
              cw.predictions[i] = merged;
              changed = true;
            }
          }
        }
      }
    }
  }

  L.w.declare(fmt::SectionId::Fillers, sizeof(std::uint64_t));
  L.w.declare(fmt::SectionId::Predictions, sizeof(std::uint64_t));
  L.w.declare(fmt::SectionId::Projections, sizeof(std::uint32_t));
  L.w.declare(fmt::SectionId::Constituents, sizeof(fmt::ConstituentRecord));
  for (std::uint32_t c = 0; c < n; ++c) {
    if (L.instances[c]) L.instance_nodes[c] = L.emit_fs(*L.instances[c]);
  }
  for (std::uint32_t c = 0; c < n; ++c) {
    const ConstructionInfo& x = g.constructions[c];
    fmt::ConstructionRecord r{};
    r.type = L.type_id(Type{Lattice::Construction, c});
    r.flags = (x.general ? fmt::kGeneral : 0u) | (x.lexical() ? fmt::kLexical : 0u) |
              (x.phrasal() ? fmt::kPhrasal : 0u) | (x.morph ? fmt::kMorph : 0u) |
              (c == g.unknown_word ? fmt::kUnknownWord : 0u);
    r.constructional_type = L.type_id(x.constructional_type);
    r.form_type = L.type_id(x.form_type);
    r.meaning_type = L.type_id(x.meaning_type);
    r.orth = x.orth ? L.w.intern(x.orth->substr(1, x.orth->size() - 2)) : fmt::kNone;
    r.constituents_begin = L.w.count(fmt::SectionId::Constituents);
    r.constituents_count = 0;
    r.nodes_begin = L.instances[c] ? L.instance_nodes[c] : 0;
    r.nodes_count = L.instances[c] ? static_cast<std::uint32_t>(L.instances[c]->nodes.size()) : 0;
    r.meaning_node = fmt::kNone;
    if (L.instances[c]) {
      if (auto m = L.instances[c]->path({"m"})) r.meaning_node = *m;
    }
    r.evokes_begin = emit_roles(L, x.evokes, Lattice::Construction);
    r.evokes_count = static_cast<std::uint32_t>(x.evokes.size());
    r.constraints_begin = L.emit_constraint_texts(x.constraints, r.constraints_count);
    r.concrete_subtypes = L.concrete_below[c];
    if (x.constituents.size() <= fmt::kMaxConstituents) {
      for (std::uint32_t k = 0; k < x.constituents.size(); ++k) {
        const ConstituentInfo& info = x.constituents[k];
        const ConstituentWork& cw = work[L.constituent_base[c] + k];
        Costs costs = constituent_costs(info);
        fmt::ConstituentRecord rec{};
        rec.name = L.w.intern(info.name);
        rec.type =
            info.type == kNoIndex ? fmt::kNone : L.type_id(Type{Lattice::Construction, info.type});
        rec.construction = c;
        rec.flags = (info.marker == ast::ConstituentMarker::Optional ? fmt::kOptional : 0u) |
                    (info.marker == ast::ConstituentMarker::Extraposed ? fmt::kExtraposed : 0u) |
                    (costs.omit > kImpossible ? fmt::kOmissible : 0u) |
                    (L.keep_names.contains(info.name) ? fmt::kKeepInRestriction : 0u);
        std::optional<std::uint32_t> slot;
        if (L.instances[c]) slot = L.instances[c]->path({info.name});
        rec.slot_node = slot ? *slot : fmt::kNone;
        rec.fillers_begin = L.w.count(fmt::SectionId::Fillers);
        for (std::uint64_t word : cw.fillers)
          L.w.add(fmt::SectionId::Fillers, word);
        rec.predictions_begin = L.w.count(fmt::SectionId::Predictions);
        for (std::uint64_t word : cw.predictions)
          L.w.add(fmt::SectionId::Predictions, word);
        rec.predecessors = preds[c][k];
        rec.meets_before = meets[c][k];
        rec.local_cost = costs.local;
        rec.omit_cost = costs.omit;
        std::uint32_t below = info.type == kNoIndex ? 0 : L.concrete_below[info.type];
        rec.expansion_cost = below == 0 ? kImpossible : -std::log(static_cast<double>(below));
        L.w.add(fmt::SectionId::Constituents, rec);
        ++r.constituents_count;
      }
    }
    // What this construction can start: first-able constituents it fills.
    r.projections_begin = L.w.count(fmt::SectionId::Projections);
    r.projections_count = 0;
    if (L.usable(c)) {
      for (std::uint32_t i = 0; i < work.size(); ++i) {
        if (work[i].first_able && has_bit(work[i].fillers, c)) {
          L.w.add(fmt::SectionId::Projections, i);
          ++r.projections_count;
        }
      }
    }
    L.w.add(fmt::SectionId::Constructions, r);
  }
}

void lower_misc(Lowering& L) {
  const Grammar& g = L.g;
  for (const auto& [ont, app] : g.mappings) {
    L.w.add(fmt::SectionId::Mappings, fmt::MappingRecord{L.w.intern(ont), L.w.intern(app)});
  }
  L.w.declare(fmt::SectionId::Mappings, sizeof(fmt::MappingRecord));
  for (const std::string& s : g.example_sentences)
    L.w.add(fmt::SectionId::Examples, L.w.intern(s));
  L.w.declare(fmt::SectionId::Examples, sizeof(std::uint32_t));
  lower_templates(L);
  for (const ReplyEntry& r : g.replies) {
    const std::uint32_t key = r.entry_class == 0 ? r.kind : L.w.intern(r.key);
    L.w.add(fmt::SectionId::Replies,
            fmt::ReplyRecord{r.entry_class, key, L.w.intern(r.features), L.w.intern(r.text)});
  }
  L.w.declare(fmt::SectionId::Replies, sizeof(fmt::ReplyRecord));
}

std::uint64_t hash_sources(const Project& project) {
  XXH3_state_t* state = XXH3_createState();
  XXH3_64bits_reset(state);
  for (std::uint32_t i = 0; i < project.sources.size(); ++i) {
    std::string_view path = project.sources.path(FileId{i});
    std::string_view text = project.sources.text(FileId{i});
    XXH3_64bits_update(state, path.data(), path.size());
    XXH3_64bits_update(state, text.data(), text.size());
  }
  std::uint64_t h = XXH3_64bits_digest(state);
  XXH3_freeState(state);
  return h;
}

}  // namespace

std::uint32_t Lowering::emit_fs(const Fs& fs) {
  std::uint32_t begin = w.count(fmt::SectionId::Nodes);
  for (const Fs::Node& n : fs.nodes) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
    for (const auto& [role, target] : n.arcs)
      arcs.emplace_back(w.intern(role), target);
    std::sort(arcs.begin(), arcs.end());
    fmt::NodeRecord rec{};
    rec.type = type_id(n.type);
    rec.atom = n.atom ? w.intern(*n.atom) : fmt::kNone;
    rec.arcs_begin = w.count(fmt::SectionId::Arcs);
    rec.arcs_count = static_cast<std::uint16_t>(arcs.size());
    rec.flags = n.flags;
    for (const auto& [role, target] : arcs)
      w.add(fmt::SectionId::Arcs, fmt::ArcRecord{role, target});
    w.add(fmt::SectionId::Nodes, rec);
  }
  node_count += fs.nodes.size();
  return begin;
}

std::uint32_t Lowering::emit_constraint_texts(const std::vector<ConstraintInfo>& list,
                                              std::uint32_t& count) {
  std::uint32_t begin = w.count(fmt::SectionId::ConstraintText);
  count = 0;
  for (const ConstraintInfo& k : list) {
    w.add(fmt::SectionId::ConstraintText, w.intern(constraint_text(g, k, true)));
    ++count;
  }
  return begin;
}

std::string constraint_text(const Grammar& g, const ConstraintInfo& k, bool with_origin) {
  std::string s;
  if (k.source) {
    const ast::Constraint& c = *k.source;
    if (c.ignored) s += "ignore ";
    s += c.lhs.text();
    switch (c.op) {
      case ast::ConstraintOp::Identify:
        s += " <--> " + c.rhs->text();
        break;
      case ast::ConstraintOp::Before:
        s += " before " + c.rhs->text();
        break;
      case ast::ConstraintOp::Meets:
        s += " meets " + c.rhs->text();
        break;
      case ast::ConstraintOp::Assign:
        s += " <-- ";
        break;
      case ast::ConstraintOp::Negate:
        s += " # ";
        break;
      case ast::ConstraintOp::Unidirectional:
        s += " <= ";
        break;
    }
    if (c.value) s += (c.value->kind == ast::Value::Kind::Ontology ? "@" : "") + c.value->text;
  } else {
    for (std::size_t i = 0; i < k.lhs.size(); ++i)
      s += (i ? "." : "") + k.lhs[i];
    s += " <-- " + std::string(k.value_kind == ConstraintInfo::ValueKind::Ontology ? "@" : "") +
         k.value_text;
  }
  if (with_origin && k.written_in != kNoIndex && k.source) {
    static constexpr const char* kBlocks[] = {"", "constructional", "form", "meaning"};
    s += "    [";
    s += kBlocks[static_cast<int>(k.block)];
    if (k.block != BlockKind::Body) s += ", ";
    s += "from ";
    s += k.block == BlockKind::Body ? g.schemas[k.written_in].name
                                    : g.constructions[k.written_in].name;
    s += "]";
  }
  return s;
}

}  // namespace lower

std::vector<std::byte> build_table(const Grammar& grammar, const Project& project,
                                   Diagnostics& diags, TableSummary& summary) {
  lower::Lowering L{grammar, project, diags, TableWriter{}, {}, {}, {}, {}, {}, 0, {}, 0};
  // Sections that may stay empty (a grammar without schemas, without constructions) still
  // need their record size: the loader checks it even for an empty section.
  L.w.declare(lower::fmt::SectionId::StringRefs, sizeof(lower::fmt::StringRef));
  L.w.declare(lower::fmt::SectionId::Types, sizeof(lower::fmt::TypeRecord));
  L.w.declare(lower::fmt::SectionId::Ancestors, sizeof(std::uint64_t));
  L.w.declare(lower::fmt::SectionId::Schemas, sizeof(lower::fmt::SchemaRecord));
  L.w.declare(lower::fmt::SectionId::Constructions, sizeof(lower::fmt::ConstructionRecord));
  L.w.declare(lower::fmt::SectionId::Nodes, sizeof(lower::fmt::NodeRecord));
  L.w.declare(lower::fmt::SectionId::Arcs, sizeof(lower::fmt::ArcRecord));
  lower::lower_types(L);
  lower::lower_schemas(L);
  lower::find_reached_constituents(L);
  lower::instantiate_all(L);
  lower::count_concrete(L);
  lower::lower_constructions(L);
  lower::lower_lexicon(L);
  lower::lower_misc(L);
  summary.types = L.w.count(lower::fmt::SectionId::Types);
  summary.schemas = grammar.schemas.size();
  summary.constructions = grammar.constructions.size();
  summary.nodes = L.node_count;
  summary.forms = L.w.count(lower::fmt::SectionId::Forms);
  summary.lex_entries = L.w.count(lower::fmt::SectionId::LexEntries);
  summary.strings = L.w.string_count();
  std::vector<std::byte> bytes = L.w.finish(lower::hash_sources(project));
  summary.bytes = bytes.size();
  return bytes;
}

}  // namespace ecgc
