// The construction table (.ecgt): the one contract between the compiler (ecgc), which writes
// it, and the runtime, which maps it read-only and uses it in place. docs/table-format.md
// describes every section; this header is the definition.
//
// Layout: a Header, then `section_count` SectionEntry records, then the sections, each at an
// offset aligned to 8 bytes. Every field is little-endian and fixed-width; references are
// indices or offsets, never pointers. `checksum` covers every byte of the file but its own
// eight (kChecksumSeedBytes, kChecksumBodyStart below), so that no byte of the header is
// unchecked. A record type may only grow at its end and only with a new format version.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace construe::format {

inline constexpr std::array<char, 8> kMagic{'E', 'C', 'G', 'T', 'A', 'B', 'L', 'E'};
// 2: the checksum covers the header too (format 1 left source_hash and reserved unchecked);
// the Replies section. 3: the n-tuple templates as records (TemplateSetRecord and the
// sections after Replies) rather than JSON text.
inline constexpr std::uint32_t kFormatVersion = 3;
inline constexpr std::uint32_t kNone = 0xffffffffu;
inline constexpr std::uint32_t kAlignment = 8;
// Limits the writer enforces and the reader relies on.
inline constexpr std::uint32_t kMaxConstituents = 64;  // per construction: masks are u64
// 256 MiB: fifty times the largest grammar's table, and a bound on what opening one maps.
inline constexpr std::uint64_t kMaxFileSize = std::uint64_t{1} << 28;

struct Header {
  std::array<char, 8> magic;
  std::uint32_t format_version;
  std::uint32_t header_size;  // sizeof(Header)
  std::uint64_t file_size;
  std::uint64_t checksum;     // every other byte of the file (kChecksumSeedBytes)
  std::uint64_t source_hash;  // XXH3-64 of the grammar sources the table was built from
  std::uint32_t section_count;
  std::uint32_t reserved;
};

// checksum = XXH3-64, seeded with the XXH3-64 of the header bytes before `checksum`
// [0, kChecksumSeedBytes), of the bytes after it [kChecksumBodyStart, file_size). Two one-shot
// hashes rather than a streamed one, so that the long part can use the fastest vector unit.
inline constexpr std::size_t kChecksumSeedBytes = 24;
inline constexpr std::size_t kChecksumBodyStart = 32;
static_assert(offsetof(Header, checksum) == kChecksumSeedBytes);
static_assert(offsetof(Header, checksum) + sizeof(Header::checksum) == kChecksumBodyStart);

struct SectionEntry {
  std::uint32_t id;           // SectionId
  std::uint32_t record_size;  // sizeof the record type, checked by the reader
  std::uint64_t offset;       // from the start of the file, a multiple of kAlignment
  std::uint64_t count;        // number of records
};

enum class SectionId : std::uint32_t {
  StringRefs = 1,           // StringRef: every string, by StringId = index
  StringBytes = 2,          // char: the bytes StringRefs point into
  Lattices = 3,             // LatticeRecord x 5, in Lattice order
  Types = 4,                // TypeRecord: all types of all lattices; TypeId = index
  TypeParents = 5,          // u32 TypeId
  Ancestors = 6,            // u64 words of per-type ancestor bitsets (see LatticeRecord)
  Schemas = 7,              // SchemaRecord, one per schema-lattice type, in type order
  Roles = 8,                // RoleRecord
  Constructions = 9,        // ConstructionRecord, one per construction type, in type order
  Constituents = 10,        // ConstituentRecord
  Nodes = 11,               // NodeRecord: the canonical feature structures
  Arcs = 12,                // ArcRecord
  Fillers = 13,             // u64 words: per constituent, a bitset over construction indices
  Projections = 14,         // u32 global constituent index: what each construction can start
  Predictions = 15,         // u64 words: per constituent, the constructions that can start it
  Orths = 16,               // OrthRecord, sorted by orth bytes
  Forms = 17,               // FormRecord, sorted by form bytes
  Analyses = 18,            // AnalysisRecord
  Inflections = 19,         // InflectionRecord, sorted by key bytes
  LexEntries = 20,          // LexEntryRecord, sorted by (lemma bytes, inflection)
  Tokens = 21,              // TokenRecord
  ConstraintText = 22,      // u32 StringId: each definition's flattened constraints, as text
  Parameters = 23,          // ParametersRecord x 1
  Mappings = 24,            // MappingRecord
  Examples = 25,            // u32 StringId: the prefs file's example sentences
  Templates = 26,           // TemplateRecord: the n-tuple templates (docs/templates.md)
  Replies = 27,             // ReplyRecord: the reply file (docs/replies.md); empty when none
  TemplateSets = 28,        // TemplateSetRecord x 1, or none when the grammar has no templates
  TemplateGroups = 29,      // TemplateGroupRecord
  TemplateFacts = 30,       // TemplateFactRecord: the `when` guards
  TemplateFields = 31,      // TemplateFieldRecord
  TemplateSources = 32,     // TemplateSourceRecord
  TemplateSkips = 33,       // u32 TypeId: the types a field skips
  TemplateMaps = 34,        // TemplateMapRecord
  TemplateMapEntries = 35,  // TemplateMapEntryRecord
  TemplateValues = 36,      // TemplateValueRecord: the JSON constants of fields and maps
};
inline constexpr std::uint32_t kSectionCount = 36;

struct StringRef {
  std::uint32_t offset;  // into StringBytes
  std::uint32_t length;
};

enum class Lattice : std::uint32_t {
  Schema = 0,
  Construction = 1,
  Map = 2,
  Situation = 3,
  Ontology = 4
};
inline constexpr std::uint32_t kLatticeCount = 5;

// The types of one lattice are TypeIds [first_type, first_type + count). Type t's ancestor
// set (itself included) is the bitset of `words_per_set` words at Ancestors[ancestors_begin +
// (t - first_type) * words_per_set], bit i standing for TypeId first_type + i.
struct LatticeRecord {
  std::uint32_t first_type;
  std::uint32_t count;
  std::uint32_t words_per_set;
  std::uint32_t ancestors_begin;
};

struct TypeRecord {
  std::uint32_t name;  // StringId
  std::uint32_t lattice;
  std::uint32_t parents_begin;  // into TypeParents
  std::uint32_t parents_count;
};

enum class RoleKind : std::uint32_t { Role, Evoked, Constituent, Feature, Pole, Discourse };

struct RoleRecord {
  std::uint32_t name;         // StringId
  std::uint32_t type;         // TypeId or kNone (untyped)
  std::uint32_t kind;         // RoleKind
  std::uint32_t declared_in;  // TypeId of the definition that declared it
};

struct SchemaRecord {
  std::uint32_t type;                                  // TypeId
  std::uint32_t roles_begin, roles_count;              // into Roles, inherited ones included
  std::uint32_t constraints_begin, constraints_count;  // into ConstraintText
};

enum ConstructionFlags : std::uint32_t {
  kGeneral = 1u << 0,
  kLexical = 1u << 1,
  kPhrasal = 1u << 2,
  kMorph = 1u << 3,
  kUnknownWord = 1u << 4,  // the lexical construction with orth UNKNOWN-ITEM
};

// A construction. Its canonical instance is the feature structure of nodes [nodes_begin,
// nodes_begin + nodes_count); node 0 of it is the root; node references inside it (arcs,
// meaning_node, constituent slots) are relative to nodes_begin.
struct ConstructionRecord {
  std::uint32_t type;                                          // TypeId
  std::uint32_t flags;                                         // ConstructionFlags
  std::uint32_t constructional_type, form_type, meaning_type;  // TypeId or kNone
  std::uint32_t orth;  // StringId of the lexeme (without quotes) or kNone
  std::uint32_t constituents_begin, constituents_count;  // into Constituents
  std::uint32_t nodes_begin, nodes_count;
  std::uint32_t meaning_node;                          // or kNone
  std::uint32_t evokes_begin, evokes_count;            // into Roles
  std::uint32_t constraints_begin, constraints_count;  // into ConstraintText
  std::uint32_t projections_begin, projections_count;  // into Projections
  std::uint32_t concrete_subtypes;  // number of concrete constructions below it (itself too)
  std::uint32_t reserved;
};

enum ConstituentFlags : std::uint32_t {
  kOptional = 1u << 0,
  kExtraposed = 1u << 1,
  kOmissible = 1u << 2,          // may be left out (omit_cost is finite)
  kKeepInRestriction = 1u << 3,  // a chain from outside reaches through this constituent
};

// A constituent of a phrasal construction, after inheritance. Costs are natural logs of
// probabilities (0 = certain); a cost of -infinity is stored as -1e300.
struct ConstituentRecord {
  std::uint32_t name;               // StringId
  std::uint32_t type;               // TypeId of its construction type
  std::uint32_t construction;       // index of the owning construction
  std::uint32_t flags;              // ConstituentFlags
  std::uint32_t slot_node;          // node of the owner's canonical instance it fills
  std::uint32_t fillers_begin;      // Fillers word offset: bitset over construction indices
  std::uint32_t predictions_begin;  // Predictions word offset: bitset over constructions
  std::uint32_t reserved;
  std::uint64_t predecessors;  // bit k: constituent k must come before this one
  std::uint64_t meets_before;  // bit k: `k meets this`, for the strict reading of meets
  double local_cost;
  double omit_cost;
  double expansion_cost;  // log(1 / concrete subtypes of the declared type)
};

enum NodeFlags : std::uint32_t {
  kNegated = 1u << 0,         // `#`: a filler must not be at or below `type`
  kUnidirectional = 1u << 1,  // `<=`: a filler must be at or below `type`; not narrowed
};

struct NodeRecord {
  std::uint32_t type;        // TypeId or kNone
  std::uint32_t atom;        // StringId of a string value or kNone
  std::uint32_t arcs_begin;  // into Arcs
  std::uint16_t arcs_count;
  std::uint16_t flags;  // NodeFlags
};

struct ArcRecord {
  std::uint32_t role;    // StringId; the arcs of a node are sorted by role
  std::uint32_t target;  // node index relative to the instance's nodes_begin
};

struct OrthRecord {
  std::uint32_t orth;          // StringId
  std::uint32_t construction;  // index
};

struct FormRecord {
  std::uint32_t form;  // StringId
  std::uint32_t analyses_begin, analyses_count;
  std::uint32_t reserved;
};

struct AnalysisRecord {
  std::uint32_t lemma;       // StringId
  std::uint32_t inflection;  // index into Inflections
};

struct InflectionRecord {
  std::uint32_t key;  // StringId of the canonical inflection set
};

// A precomputed lexical item: token (or NumberType) + inflection, as a feature structure.
struct LexEntryRecord {
  std::uint32_t lemma;         // StringId ("" for the number entries, which sorts first)
  std::uint32_t inflection;    // index into Inflections or kNone
  std::uint32_t construction;  // index: the token's parent
  std::uint32_t token;         // index into Tokens or kNone
  std::uint32_t nodes_begin, nodes_count;
  std::uint32_t value_node;  // NumberType entries: the node (relative) taking the digits
};

struct TokenRecord {
  std::uint32_t lemma;                                 // StringId
  std::uint32_t parent;                                // construction index
  std::uint32_t constraints_begin, constraints_count;  // into ConstraintText
};

enum ParameterFlags : std::uint32_t { kRobust = 1u << 0, kVariableBeam = 1u << 1 };

struct ParametersRecord {
  std::int32_t beam_size;
  std::int32_t beam_width;
  std::int32_t num_analyses;
  std::uint32_t flags;  // ParameterFlags
  double multi_root_penalty;
  double default_omission_prob;                  // NaN when the prefs file sets none
  std::uint32_t root;                            // construction index or kNone
  std::uint32_t unknown_word;                    // construction index or kNone
  std::uint32_t number_singular, number_plural;  // LexEntries index or kNone
  std::uint32_t general_type_cxn;                // construction index or kNone
  std::uint32_t grammar_name;                    // StringId
};

struct MappingRecord {
  std::uint32_t ontology_name, application_name;  // StringIds
};

// One entry of a grammar's reply file (docs/replies.md). `entry_class` is the index of its
// class in outcome::kEntryClasses (construe/outcome_kinds.hpp); `key` is an outcome::Kind
// for a "say" entry, else the StringId of the word, setting or list it gives; `features` the
// StringId of its features, sorted and joined with ',' ("" for none); `text` its StringId.
struct ReplyRecord {
  std::uint32_t entry_class;
  std::uint32_t key;
  std::uint32_t features;
  std::uint32_t text;
};

// ---- the n-tuple templates (docs/templates.md) ---------------------------------------
// Every name is resolved: types are TypeIds, groups, maps and values indices. Role paths stay
// StringIds of their dotted text, as the SemSpec is walked by role name. Lists a record owns
// are [begin, begin + count) of the section named.

// The version of the template records inside a table format; the specializer reads only its
// own.
inline constexpr std::uint32_t kTemplatesVersion = 1;

struct TemplateSetRecord {
  std::uint32_t version;     // kTemplatesVersion
  std::uint32_t root_path;   // StringId: where the root group applies, from the SemSpec's root
  std::uint32_t root_group;  // index into TemplateGroups
  std::uint32_t reserved;
};

struct TemplateGroupRecord {
  std::uint32_t name;                              // StringId
  std::uint32_t templates_begin, templates_count;  // into Templates, in the order tried
  std::uint32_t reserved;
};

struct TemplateRecord {
  std::uint32_t for_type;                    // TypeId or kNone (any node)
  std::uint32_t facts_begin, facts_count;    // into TemplateFacts
  std::uint32_t fields_begin, fields_count;  // into TemplateFields
  std::uint32_t reserved;
};

// A guard `PATH is TYPE`, `PATH = VALUE`, `PATH == PATH2`, `PATH exists`, `PATH absent`.
enum class FactOp : std::uint32_t {
  Is,          // a node at `path` is at or below `type` (or `type2`, see below)
  EqualsText,  // a node at `path` holds the string `other`
  EqualsType,  // a node at `path` has exactly the type `type` (or `type2`)
  Same,        // `path` and the path `other` reach a common node
  Exists,
  Absent,
};
inline constexpr std::uint32_t kFactOpCount = 6;

// `type` is an ontology type for `@name`; for a bare name, the schema of that name and
// `type2` the construction of that name (either may be kNone, not both).
struct TemplateFactRecord {
  std::uint32_t op;     // FactOp
  std::uint32_t path;   // StringId
  std::uint32_t other;  // StringId (EqualsText, Same) or kNone
  std::uint32_t type, type2;
  std::uint32_t reserved;
};

enum class Conversion : std::uint32_t { Group, Name, String, Number, Bool };
inline constexpr std::uint32_t kConversionCount = 5;

enum TemplateFieldFlags : std::uint32_t {
  kFieldList = 1u << 0,      // a list of sources, each element one value
  kFieldRequired = 1u << 1,  // no value: the template does not apply
};

// A field is a constant (`constant` set, no sources) or computed from its sources.
struct TemplateFieldRecord {
  std::uint32_t name;                          // StringId: the dotted field name ("distance.value")
  std::uint32_t flags;                         // TemplateFieldFlags
  std::uint32_t constant;                      // index into TemplateValues or kNone
  std::uint32_t fallback;                      // `default`: index into TemplateValues or kNone
  std::uint32_t map;                           // index into TemplateMaps or kNone
  std::uint32_t accepts;                       // TypeId or kNone
  std::uint32_t sources_begin, sources_count;  // into TemplateSources
  std::uint32_t skips_begin, skips_count;      // into TemplateSkips
};

struct TemplateSourceRecord {
  std::uint32_t path;        // StringId
  std::uint32_t conversion;  // Conversion
  std::uint32_t group;       // Conversion::Group: index into TemplateGroups, else kNone
  std::uint32_t reserved;
};

struct TemplateMapRecord {
  std::uint32_t name;                          // StringId
  std::uint32_t entries_begin, entries_count;  // into TemplateMapEntries, in the order tried
  std::uint32_t fallback;                      // `default`: index into TemplateValues or kNone
};

// A map entry's key is a type (`@type`: `type` set) or a string (`type` kNone, `text`).
struct TemplateMapEntryRecord {
  std::uint32_t type;   // TypeId or kNone
  std::uint32_t text;   // StringId or kNone
  std::uint32_t value;  // index into TemplateValues
  std::uint32_t reserved;
};

enum class ValueKind : std::uint32_t {
  Null,
  False,
  True,
  Integer,   // `bits` is the std::int64_t
  Unsigned,  // `bits` is the std::uint64_t
  Float,     // `bits` is the IEEE double
  String,    // `text`
  Array,     // the children in order
  Object,    // the children, each with its `key`
};
inline constexpr std::uint32_t kValueKindCount = 9;

// A JSON value as a tree of records; an array's or object's children come after it, so
// that a value never contains itself.
struct TemplateValueRecord {
  std::uint32_t kind;  // ValueKind
  std::uint32_t key;   // StringId: the member name in an Object, else kNone
  std::uint32_t text;  // StringId (String) or kNone
  std::uint32_t children_begin, children_count;  // into TemplateValues
  std::uint32_t reserved;
  std::uint64_t bits;
};

// Every record is trivially copyable, padded to a multiple of 4 bytes, with no implicit
// padding between fields, so that the bytes on disk are the bytes in memory.
template <class T>
constexpr bool kIsRecord = std::is_trivially_copyable_v<T>&& std::is_standard_layout_v<T> &&
                           sizeof(T) % 4 == 0 && std::has_unique_object_representations_v<T>;
static_assert(kIsRecord<Header> && kIsRecord<SectionEntry> && kIsRecord<StringRef>);
static_assert(kIsRecord<LatticeRecord> && kIsRecord<TypeRecord> && kIsRecord<RoleRecord>);
static_assert(kIsRecord<SchemaRecord> && kIsRecord<ConstructionRecord>);
static_assert(kIsRecord<NodeRecord> && kIsRecord<ArcRecord> && kIsRecord<OrthRecord>);
static_assert(kIsRecord<FormRecord> && kIsRecord<AnalysisRecord> && kIsRecord<InflectionRecord>);
static_assert(kIsRecord<LexEntryRecord> && kIsRecord<TokenRecord> && kIsRecord<MappingRecord>);
static_assert(kIsRecord<ReplyRecord> && kIsRecord<TemplateSetRecord>);
static_assert(kIsRecord<TemplateGroupRecord> && kIsRecord<TemplateRecord>);
static_assert(kIsRecord<TemplateFactRecord> && kIsRecord<TemplateFieldRecord>);
static_assert(kIsRecord<TemplateSourceRecord> && kIsRecord<TemplateMapRecord>);
static_assert(kIsRecord<TemplateMapEntryRecord> && kIsRecord<TemplateValueRecord>);
static_assert(sizeof(ConstituentRecord) == 72 && sizeof(ParametersRecord) == 56);
static_assert(sizeof(Header) == 48 && sizeof(SectionEntry) == 24);

}  // namespace construe::format
