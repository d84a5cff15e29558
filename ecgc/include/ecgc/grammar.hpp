// The resolved grammar: every name looked up, the five type lattices closed, inheritance
// pushed down (roles, constituents, evoked elements, constraints, pole types), tokens tied to
// their parent constructions and word forms to their inflections. This is what the checks
// and the lowering read; it points into the Project's syntax trees, which must outlive it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "ecgc/ast.hpp"
#include "ecgc/diagnostic.hpp"
#include "ecgc/load.hpp"

namespace ecgc {

struct TemplateSet;  // ecgc/template_set.hpp

inline constexpr std::uint32_t kNoIndex = 0xffffffffu;

enum class Lattice : std::uint8_t { Schema, Construction, Map, Situation, Ontology };

std::string_view lattice_name(Lattice l);  // "schema", "construction", ...
// The lattice a definition of kind `k` belongs to.
Lattice lattice_of(ast::DefinitionKind k);

// A type in one of the lattices.
struct Type {
  Lattice lattice = Lattice::Schema;
  std::uint32_t index = kNoIndex;
  bool valid() const { return index != kNoIndex; }
  friend bool operator==(const Type&, const Type&) = default;
};

// Something a slot chain can step to: a schema role or evoked element, or, in a
// construction, a constituent, a constructional feature, a meaning-block evoked element, a
// pole (m, f) or DS.
struct RoleInfo {
  enum class Kind : std::uint8_t { Role, Evoked, Constituent, Feature, Pole, Discourse };
  std::string name;
  std::optional<Type> type;  // none: untyped
  Kind kind = Kind::Role;
  Span span;                             // where it was declared
  std::uint32_t declared_in = kNoIndex;  // definition (same lattice) that declared it
};

enum class BlockKind : std::uint8_t { Body, Constructional, Form, Meaning };

// A constraint as it applies to one definition (its own or inherited).
struct ConstraintInfo {
  const ast::Constraint* source = nullptr;
  BlockKind block = BlockKind::Body;
  std::uint32_t written_in = kNoIndex;  // definition (same lattice) whose text holds it
  std::vector<std::string> lhs;         // a leading `self` removed
  std::vector<std::string> rhs;         // identify, before, meets; empty chain means `self`
  // For <--, # and <=: the resolved value. Ontology and schema values have value_type.
  enum class ValueKind : std::uint8_t { None, Ontology, String, SchemaName, Invalid };
  ValueKind value_kind = ValueKind::None;
  std::optional<Type> value_type;
  std::string value_text;    // strings keep their quotes, as the ICSI tools store them
  bool overridable() const;  // carries a value (<--, #, <=), see section 4.8
};

struct ConstituentInfo {
  std::string name;
  std::uint32_t type = kNoIndex;  // construction index
  ast::ConstituentMarker marker = ast::ConstituentMarker::None;
  std::vector<double> probabilities;
  Span span;
  std::uint32_t declared_in = kNoIndex;
};

// A schema, map or situation.
struct SchemaInfo {
  std::string name;
  Lattice lattice = Lattice::Schema;
  const ast::Definition* def = nullptr;
  std::vector<std::uint32_t> parents;
  std::vector<RoleInfo> roles;  // own and inherited; evoked elements have Kind::Evoked
  std::vector<ConstraintInfo> constraints;
  bool cyclic = false;  // part of a subcase cycle: receives nothing by inheritance
};

struct ConstructionInfo {
  std::string name;
  const ast::Definition* def = nullptr;
  bool general = false;
  std::vector<std::uint32_t> parents;
  std::optional<Type> constructional_type, form_type, meaning_type;  // effective pole types
  std::vector<ConstituentInfo> constituents;  // own and inherited, narrowed by subcases
  std::vector<RoleInfo> evokes;               // meaning-block evoked elements
  std::vector<ConstraintInfo> constraints;    // every block; own first, then inherited
  bool cyclic = false;
  bool morph = false;  // a subcase of `Morph`: neither lexical nor phrasal (section 4.9)
  bool lexical() const { return !general && !morph && constituents.empty(); }
  bool phrasal() const { return !general && !morph && !constituents.empty(); }
  std::optional<std::string> orth;  // lexeme with quotes, for lexical constructions
  Span orth_span;
};

struct OntologyTypeInfo {
  std::string name;
  std::vector<std::uint32_t> parents;
  Span span;  // empty for the built-in types
  bool builtin = false;
};

struct TokenInfo {
  std::string lemma;
  std::uint32_t parent = kNoIndex;
  std::vector<ConstraintInfo> constraints;  // lhs relative to the parent construction
  Span span;
};

struct InflectionInfo {
  std::string key;                             // canonical inflection set
  std::vector<ConstraintInfo> constructional;  // from the Constructional section
  std::vector<ConstraintInfo> meaning;         // from the Meaning section
  std::vector<std::uint32_t> constructions;    // Meaning section list (the one consulted)
  bool in_constructional = false, in_meaning = false;
  Span span;
};

struct WordAnalysis {
  std::string lemma;
  std::string inflection;  // canonical key
};

struct WordForm {
  std::string form;
  std::vector<WordAnalysis> analyses;
  Span span;
};

// A set of types of one lattice, as a bitset over its indices.
struct TypeSet {
  std::vector<std::uint64_t> bits;
  bool contains(std::uint32_t i) const {
    return i / 64 < bits.size() && ((bits[i / 64] >> (i % 64)) & 1u) != 0;
  }
  void insert(std::uint32_t i) {
    if (i / 64 >= bits.size()) bits.resize(i / 64 + 1, 0);
    bits[i / 64] |= std::uint64_t{1} << (i % 64);
  }
};

// One entry of a reply file (docs/replies.md), checked.
struct ReplyEntry {
  std::uint32_t entry_class = 0;  // index into outcome::kEntryClasses
  std::uint32_t kind = 0;         // "say": the outcome::Kind
  std::string key;                // otherwise: the word, setting or list
  std::string features;           // sorted, joined with ','
  std::string text;
};

struct Grammar {
  std::vector<SchemaInfo> schemas, maps, situations;
  std::vector<ConstructionInfo> constructions;
  std::vector<OntologyTypeInfo> ontology;
  std::vector<TokenInfo> tokens;
  std::vector<InflectionInfo> inflections;
  std::vector<WordForm> word_forms;  // the relevant forms only (section 7.1), sorted by form
  std::vector<std::pair<std::string, std::string>> mappings;
  Parameters parameters;
  std::vector<std::string> packages;  // the selected packages, sorted
  std::vector<std::string> example_sentences;
  // The compiled n-tuple templates (docs/templates.md, ecgc/template_set.hpp), or none.
  std::shared_ptr<const TemplateSet> templates;
  std::vector<ReplyEntry> replies;  // the checked reply file (docs/replies.md), or none

  // ancestors[lattice][i]: every supertype of i, i included (reflexive-transitive closure).
  std::vector<TypeSet> ancestors[5];

  std::uint32_t root = kNoIndex, unknown_word = kNoIndex, general_type_cxn = kNoIndex,
                number_type = kNoIndex, morph = kNoIndex;
  std::uint32_t discourse_segment = kNoIndex;  // schema

  std::optional<Type> find(Lattice lattice, std::string_view name) const;
  std::string_view name(Type t) const;
  bool subtype(Type sub, Type super) const;  // sub is below super (or equal)
  bool comparable(Type a, Type b) const;     // same lattice and one below the other
  std::size_t lattice_size(Lattice l) const;

  std::unordered_map<std::string, std::uint32_t> index[5];
};

// One step of a slot chain: what a name denotes inside a type (section 4.3, 4.4).
struct Step {
  RoleInfo::Kind kind = RoleInfo::Kind::Role;
  std::optional<Type> type;  // none: untyped
};

// What `name` denotes inside `context`: a schema's roles and evoked elements; a
// construction's constituents, constructional features, poles m and f, meaning-block evoked
// elements and DS. Nothing for untyped or ontology contexts.
std::optional<Step> find_step(const Grammar& g, Type context, std::string_view name);

// Resolves a chain (without a leading `self`) from `context`. On success `type` is the type
// of the last step (none: untyped); on failure `failed_step` is the index of the bad part and
// `failed_in` the type that was searched (none: the previous step was untyped).
struct ChainResolution {
  bool ok = false;
  std::optional<Type> type;
  std::size_t failed_step = 0;
  std::optional<Type> failed_in;
};
ChainResolution resolve_chain(const Grammar& g, Type context,
                              const std::vector<std::string>& parts);

// The names reachable in one step from `context`, for "did you mean" hints and dumps.
std::vector<std::string> step_names(const Grammar& g, Type context);

// Resolves the project: packages, lattices, inheritance, slot chains, tokens, morphology.
// Reports every problem it finds (section 10 and docs/lint.md) and returns what it could
// resolve; checks beyond resolution live in check.hpp.
Grammar resolve(const Project& project, Diagnostics& diags);

}  // namespace ecgc
