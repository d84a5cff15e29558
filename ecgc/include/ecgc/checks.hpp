// The lint catalogue: every diagnostic ecgc can emit has a stable check, listed once here
// with its id, severity and one-line summary; docs/lint.md documents each with a bad example.
// The checks, --disable, `ecgc checks`, the LSP and the suppression comments all go through
// CheckId and this table: an id is text only where a user reads or writes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string_view>

namespace ecgc {

enum class Severity { Warning, Error };

// X(Name, "id", severity, "summary", ICSI tolerates), sorted by id. A warning for input the
// ICSI reader accepts and ecgc reads as it does is marked "ICSI tolerates": `--strict`
// makes it an error again.
#define ECGC_CHECKS(X)                                                                             \
  X(AssignFromChain, "assign-from-chain", Error,                                                   \
    "`<--` with a slot chain or a non-type name on the right", false)                              \
  X(AssignTypeMismatch, "assign-type-mismatch", Warning,                                           \
    "an assigned type is incompatible with the role's type", false)                                \
  X(BadAnnotation, "bad-annotation", Error,                                                        \
    "a constituent annotation is not one or two probabilities", false)                             \
  X(BadFiller, "bad-filler", Error,                                                                \
    "`#`/`<=` with a string, or a bare filler that names no schema", false)                        \
  X(BadNumber, "bad-number", Error, "a number where ECG allows none, or not a probability", false) \
  X(BadSlotChain, "bad-slot-chain", Error,                                                         \
    "a malformed slot chain (blanks around '.', empty step)", false)                               \
  X(BlockOrder, "block-order", Error, "blocks out of order (constructional, form, meaning)",       \
    false)                                                                                         \
  X(CommentSwallowsDefinitions, "comment-swallows-definitions", Warning,                           \
    "an unclosed block comment hides definitions (ICSI drops them)", true)                         \
  X(CompetingMeets, "competing-meets", Error, "a constituent on the same side of two `meets`",     \
    false)                                                                                         \
  X(ConflictingOntologyType, "conflicting-ontology-type", Warning,                                 \
    "an ontology type declared twice with other parents", false)                                   \
  X(ConstituentNotConstruction, "constituent-not-construction", Error,                             \
    "a constituent typed by a non-construction", false)                                            \
  X(ConstraintsDoNotUnify, "constraints-do-not-unify", Error,                                      \
    "a definition's own constraints contradict each other", false)                                 \
  X(DoubleAssignment, "double-assignment", Warning, "two different values assigned to one slot",   \
    false)                                                                                         \
  X(DuplicateDefinition, "duplicate-definition", Error, "a name defined twice in one lattice",     \
    false)                                                                                         \
  X(DuplicateToken, "duplicate-token", Error, "the same token entry twice", false)                 \
  X(EmptyImportPath, "empty-import-path", Warning,                                                 \
    "IMPORT_PATHS, or one entry, yields no grammar file", false)                                   \
  X(FileWithoutPackage, "file-without-package", Warning,                                           \
    "a grammar file without a `package` statement", false)                                         \
  X(FormConstraintOnNonConstituent, "form-constraint-on-non-constituent", Error,                   \
    "before/meets naming a non-constituent", false)                                                \
  X(IgnoredOntologyFile, "ignored-ontology-file", Warning,                                         \
    "an ontology file skipped (several files, not .ont)", false)                                   \
  X(IgnoredPrefsLine, "ignored-prefs-line", Warning, "a prefs line that the ICSI reader misreads", \
    false)                                                                                         \
  X(ImportNotFollowed, "import-not-followed", Warning,                                             \
    "an import the ICSI loader does not follow (its one pass per import path)", true)              \
  X(IncompatibleRoleOverride, "incompatible-role-override", Error,                                 \
    "a role redeclared with an incompatible type", false)                                          \
  X(InconsistentPoleType, "inconsistent-pole-type", Error,                                         \
    "inherited pole types that do not form a chain", false)                                        \
  X(IneffectiveOverride, "ineffective-override", Warning,                                          \
    "an override whose chain differs from the inherited one", false)                               \
  X(InflectionBadFormat, "inflection-bad-format", Error,                                           \
    "a malformed .morph inflection-table line", false)                                             \
  X(InflectionBeforeSection, "inflection-before-section", Warning,                                 \
    "a .morph entry before the first section line (read as Constructional)", true)                 \
  X(InflectionEmptyConstraints, "inflection-empty-constraints", Warning,                           \
    "a .morph entry with an empty constraint field", true)                                         \
  X(InflectionExtraField, "inflection-extra-field", Warning,                                       \
    "a .morph entry with more than three fields", true)                                            \
  X(InflectionInOneSection, "inflection-in-one-section", Warning,                                  \
    "an inflection in only one .morph table section", false)                                       \
  X(InflectionKeyNeverMatches, "inflection-key-never-matches", Warning,                            \
    "a .morph key not in canonical form (no word form matches it)", true)                          \
  X(InflectionMissing, "inflection-missing", Warning,                                              \
    "a word-form inflection missing from the .morph table", false)                                 \
  X(InflectionRepeatedKey, "inflection-repeated-key", Warning,                                     \
    "an inflection twice in one .morph table section", false)                                      \
  X(InflectionStrayComma, "inflection-stray-comma", Warning,                                       \
    "a doubled comma in a .morph constraint list", true)                                           \
  X(InflectionUnknownConstruction, "inflection-unknown-construction", Warning,                     \
    "a .morph entry admits a construction that is not defined", true)                              \
  X(InflectionUnpairedItem, "inflection-unpaired-item", Warning,                                   \
    "a .morph constraint list with an odd item (ICSI ignores it)", true)                           \
  X(InvalidUtf8, "invalid-utf8", Error, "bytes that are not UTF-8", false)                         \
  X(KeywordAsIdentifier, "keyword-as-identifier", Error, "a reserved keyword used as a name",      \
    false)                                                                                         \
  X(LexicalWithoutOrth, "lexical-without-orth", Error,                                             \
    "a concrete construction with no constituents and no orth", false)                             \
  X(LineTooLong, "line-too-long", Error, "a line longer than ecgc reads (16384 bytes)", false)     \
  X(MapOrSituationDropped, "map-or-situation-dropped", Warning,                                    \
    "a map or situation definition (dropped by loading)", false)                                   \
  X(MappingBadFormat, "mapping-bad-format", Error, "a .mappings line without ` :: `", false)       \
  X(MappingRepeated, "mapping-repeated", Warning, "an ontology type mapped twice in .mappings",    \
    false)                                                                                         \
  X(MissingFile, "missing-file", Error, "a file or folder named by the prefs file does not exist", \
    false)                                                                                         \
  X(MissingGeneralTypeCxn, "missing-general-type-cxn", Warning, "no GeneralTypeCxn construction",  \
    false)                                                                                         \
  X(MissingRoot, "missing-root", Error, "no construction named ROOT", false)                       \
  X(MissingTablePath, "missing-table-path", Error, "the prefs file sets no TABLE_PATH", false)     \
  X(MissingToken, "missing-token", Error, "an expected token is missing (colon, name, type, ...)", \
    false)                                                                                         \
  X(MissingUnknownWord, "missing-unknown-word", Error,                                             \
    "no lexical construction with orth \"UNKNOWN-ITEM\"", false)                                   \
  X(MorphBadFormat, "morph-bad-format", Error, "a malformed .ecgmorph line", false)                \
  X(MorphInvalidUtf8, "morph-invalid-utf8", Warning,                                               \
    "bytes that are not UTF-8 in a .ecgmorph line (read as U+FFFD)", true)                         \
  X(NestedComment, "nested-comment", Warning,                                                      \
    "`/*` inside a block comment (comments do not nest)", false)                                   \
  X(NonOrderInPhrasalForm, "non-order-in-phrasal-form", Error,                                     \
    "a phrasal form block holds other than before/meets", false)                                   \
  X(OntologyLineDropped, "ontology-line-dropped", Warning,                                         \
    "text lost with a DEFS:/INSTS: line (several files)", false)                                   \
  X(OntologySyntax, "ontology-syntax", Error, "a malformed ontology statement", false)             \
  X(OntologyUnknownCharacter, "ontology-unknown-character", Warning,                               \
    "a character outside the ontology token set (skipped)", true)                                  \
  X(OrderCycle, "order-cycle", Error, "before/meets constraints that form a cycle", false)         \
  X(OrderOutsideForm, "order-outside-form", Error, "before/meets outside a form block", false)     \
  X(PrefsBadValue, "prefs-bad-value", Error, "a prefs setting whose value is not of its type",     \
    false)                                                                                         \
  X(PrefsRepeatedSetting, "prefs-repeated-setting", Warning,                                       \
    "a prefs setting given twice (the last wins)", false)                                          \
  X(PrefsSyntax, "prefs-syntax", Error, "a malformed prefs block or include", false)               \
  X(ReplyDuplicate, "reply-duplicate", Warning, "a reply file entry given twice (the last wins)",  \
    false)                                                                                         \
  X(ReplyMissingWording, "reply-missing-wording", Error,                                           \
    "an outcome kind, setting or list the reply file lacks", false)                                \
  X(ReplySyntax, "reply-syntax", Error, "a malformed reply file line", false)                      \
  X(ReplyUnknownFeature, "reply-unknown-feature", Error,                                           \
    "a reply entry feature that is neither fixed nor a gender", false)                             \
  X(ReplyUnknownName, "reply-unknown-name", Error,                                                 \
    "an unknown outcome kind, setting or list in a reply file", false)                             \
  X(ReplyUnknownSlot, "reply-unknown-slot", Error,                                                 \
    "a wording uses a slot (or form) its outcome kind lacks", false)                               \
  X(ReservedRoleName, "reserved-role-name", Error,                                                 \
    "a role, constituent or evoked element named m or f", false)                                   \
  X(RootWithoutConstituent, "root-without-constituent", Error, "ROOT has no constituent", false)   \
  X(ShadowedPackage, "shadowed-package", Warning,                                                  \
    "a package hidden by one of the same name earlier", false)                                     \
  X(SubcaseCycle, "subcase-cycle", Error, "a cycle in the subcase hierarchy", false)               \
  X(TemplateSyntax, "template-syntax", Error, "a malformed n-tuple template line", false)          \
  X(TemplateUnknownName, "template-unknown-name", Error,                                           \
    "a template or map name that is not defined", false)                                           \
  X(TemplateUnknownRole, "template-unknown-role", Error,                                           \
    "a template path step no type could have", false)                                              \
  X(TemplateUnknownType, "template-unknown-type", Error,                                           \
    "a template names a type the grammar lacks", false)                                            \
  X(TokenBadFormat, "token-bad-format", Error, "a malformed .tokens line", false)                  \
  X(TokenChainNotInParent, "token-chain-not-in-parent", Error,                                     \
    "a token constraint the parent does not declare", false)                                       \
  X(TokenTypeMissing, "token-type-missing", Error, "a token's parent construction does not exist", \
    false)                                                                                         \
  X(TokenValueNotSubtype, "token-value-not-subtype", Error,                                        \
    "a token's type is not a subtype of the parent's", false)                                      \
  X(TokenWithoutMorphology, "token-without-morphology", Warning,                                   \
    "a token lemma no .ecgmorph form leads to", false)                                             \
  X(TooManyConstituents, "too-many-constituents", Error,                                           \
    "more constituents than the table can order (64)", false)                                      \
  X(TooManyDefinitions, "too-many-definitions", Error,                                             \
    "more types in one lattice than ecgc handles (16384)", false)                                  \
  X(TwoExtraposed, "two-extraposed", Error, "two extraposed constituents in one construction",     \
    false)                                                                                         \
  X(TypeClashInBinding, "type-clash-in-binding", Error, "an identification of incompatible types", \
    false)                                                                                         \
  X(UndefinedType, "undefined-type", Error, "a reference to a type that is not defined", false)    \
  X(UnexpectedToken, "unexpected-token", Error, "a token that cannot appear here", false)          \
  X(UnknownCharacter, "unknown-character", Error, "a character outside the ECG token set", false)  \
  X(UnknownImport, "unknown-import", Warning, "an import of a package that no file defines",       \
    false)                                                                                         \
  X(UnknownOntologyType, "unknown-ontology-type", Error, "an @type not in the ontology", false)    \
  X(UnknownPackage, "unknown-package", Warning, "a prefs PACKAGE_NAME that no file defines", true) \
  X(UnknownRole, "unknown-role", Error, "a slot chain step that names no role", false)             \
  X(UnreachableDeclaration, "unreachable-declaration", Warning,                                    \
    "a declaration the language accepts but ignores", false)                                       \
  X(UnterminatedComment, "unterminated-comment", Error,                                            \
    "a block comment that swallows the rest of the file", false)                                   \
  X(UnterminatedCommentAtEof, "unterminated-comment-at-eof", Warning,                              \
    "a block comment left open at the end of a file", false)                                       \
  X(UnterminatedString, "unterminated-string", Error, "a string literal not closed on its line",   \
    false)                                                                                         \
  X(UnusedConstruction, "unused-construction", Warning, "a construction no parse can ever use",    \
    false)

enum class CheckId : std::uint16_t {
#define ECGC_CHECK_ENUM(name, id, severity, summary, tolerates) name,
  ECGC_CHECKS(ECGC_CHECK_ENUM)
#undef ECGC_CHECK_ENUM
};

struct CheckInfo {
  CheckId check;
  std::string_view id;
  Severity severity;
  std::string_view summary;
  bool icsi_tolerates = false;
};

inline constexpr CheckInfo kCheckCatalogue[] = {
#define ECGC_CHECK_INFO(name, id, severity, summary, tolerates) \
  {CheckId::name, id, Severity::severity, summary, tolerates},
    ECGC_CHECKS(ECGC_CHECK_INFO)
#undef ECGC_CHECK_INFO
};

// All checks, sorted by id (and so in CheckId order).
constexpr std::span<const CheckInfo> check_catalogue() {
  return kCheckCatalogue;
}

constexpr const CheckInfo& check_info(CheckId check) {
  return kCheckCatalogue[static_cast<std::size_t>(check)];
}

// The id a user reads and writes: "undefined-type".
constexpr std::string_view check_name(CheckId check) {
  return check_info(check).id;
}

// The check named `id`, or nothing for an id that is not in the catalogue: the one place ids
// are compared as text (a binary search of the sorted table).
constexpr std::optional<CheckId> find_check_id(std::string_view id) {
  std::size_t lo = 0, hi = std::size(kCheckCatalogue);
  while (lo < hi) {
    std::size_t mid = (lo + hi) / 2;
    if (kCheckCatalogue[mid].id < id)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo < std::size(kCheckCatalogue) && kCheckCatalogue[lo].id == id)
    return kCheckCatalogue[lo].check;
  return std::nullopt;
}

// The entry for `id`, or nullptr for an id that is not in the catalogue.
constexpr const CheckInfo* find_check(std::string_view id) {
  std::optional<CheckId> c = find_check_id(id);
  return c ? &check_info(*c) : nullptr;
}

// What a diagnostic is reported under. Written as the id in quotes at a report, it is looked
// up when ecgc is compiled, so that an id missing from the table does not compile; an id held
// in a variable is looked up when reported, and must be in the table.
class CheckRef {
 public:
  consteval CheckRef(const char* id) : check_(known(id)) {}
  constexpr CheckRef(CheckId check) : check_(check) {}
  CheckRef(std::string_view id) : check_(known(id)) {}
  constexpr CheckId check() const { return check_; }

 private:
  static constexpr CheckId known(std::string_view id) {
    std::optional<CheckId> c = find_check_id(id);
    if (!c) throw std::invalid_argument("not a check id of the lint catalogue");
    return *c;
  }
  CheckId check_;
};

}  // namespace ecgc
