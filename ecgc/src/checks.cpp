#include "ecgc/checks.hpp"

#include <algorithm>
#include <array>

namespace ecgc {
namespace {

constexpr Severity E = Severity::Error;
constexpr Severity W = Severity::Warning;

// Keep sorted by id: find_check() searches it by binary search. docs/lint.md documents
// every entry with an example; tests/lint corpus exercises every one.
constexpr std::array kChecks{
    CheckInfo{"assign-from-chain", E, "`<--` with a slot chain or a non-type name on the right"},
    CheckInfo{"assign-type-mismatch", W, "an assigned type is incompatible with the role's type"},
    CheckInfo{"bad-annotation", E, "a constituent annotation is not one or two probabilities"},
    CheckInfo{"bad-filler", E, "`#`/`<=` with a string, or a bare filler that names no schema"},
    CheckInfo{"bad-number", E, "a number where ECG allows none, or not a probability"},
    CheckInfo{"bad-slot-chain", E, "a malformed slot chain (blanks around '.', empty step)"},
    CheckInfo{"block-order", E, "blocks out of order (constructional, form, meaning)"},
    CheckInfo{"comment-swallows-definitions", W,
              "an unclosed block comment hides definitions (ICSI drops them)", true},
    CheckInfo{"competing-meets", E, "a constituent on the same side of two `meets`"},
    CheckInfo{"conflicting-ontology-type", W, "an ontology type declared twice with other parents"},
    CheckInfo{"constituent-not-construction", E, "a constituent typed by a non-construction"},
    CheckInfo{"constraints-do-not-unify", E,
              "a definition's own constraints contradict each other"},
    CheckInfo{"double-assignment", W, "two different values assigned to one slot"},
    CheckInfo{"duplicate-definition", E, "a name defined twice in one lattice"},
    CheckInfo{"duplicate-token", E, "the same token entry twice"},
    CheckInfo{"empty-import-path", W, "IMPORT_PATHS, or one entry, yields no grammar file"},
    CheckInfo{"file-without-package", W, "a grammar file without a `package` statement"},
    CheckInfo{"form-constraint-on-non-constituent", E, "before/meets naming a non-constituent"},
    CheckInfo{"ignored-ontology-file", W, "an ontology file skipped (several files, not .ont)"},
    CheckInfo{"ignored-prefs-line", W, "a prefs line that the ICSI reader misreads"},
    CheckInfo{"import-not-followed", W,
              "an import the ICSI loader does not follow (its one pass per import path)", true},
    CheckInfo{"incompatible-role-override", E, "a role redeclared with an incompatible type"},
    CheckInfo{"inconsistent-pole-type", E, "inherited pole types that do not form a chain"},
    CheckInfo{"ineffective-override", W, "an override whose chain differs from the inherited one"},
    CheckInfo{"inflection-bad-format", E, "a malformed .morph inflection-table line"},
    CheckInfo{"inflection-before-section", W,
              "a .morph entry before the first section line (read as Constructional)", true},
    CheckInfo{"inflection-empty-constraints", W, "a .morph entry with an empty constraint field",
              true},
    CheckInfo{"inflection-extra-field", W, "a .morph entry with more than three fields", true},
    CheckInfo{"inflection-in-one-section", W, "an inflection in only one .morph table section"},
    CheckInfo{"inflection-key-never-matches", W,
              "a .morph key not in canonical form (no word form matches it)", true},
    CheckInfo{"inflection-missing", W, "a word-form inflection missing from the .morph table"},
    CheckInfo{"inflection-repeated-key", W, "an inflection twice in one .morph table section"},
    CheckInfo{"inflection-stray-comma", W, "a doubled comma in a .morph constraint list", true},
    CheckInfo{"inflection-unknown-construction", W,
              "a .morph entry admits a construction that is not defined", true},
    CheckInfo{"inflection-unpaired-item", W,
              "a .morph constraint list with an odd item (ICSI ignores it)", true},
    CheckInfo{"invalid-utf8", E, "bytes that are not UTF-8"},
    CheckInfo{"keyword-as-identifier", E, "a reserved keyword used as a name"},
    CheckInfo{"lexical-without-orth", E,
              "a concrete construction with no constituents and no orth"},
    CheckInfo{"line-too-long", E, "a line longer than ecgc reads (16384 bytes)"},
    CheckInfo{"map-or-situation-dropped", W, "a map or situation definition (dropped by loading)"},
    CheckInfo{"mapping-bad-format", E, "a .mappings line without ` :: `"},
    CheckInfo{"mapping-repeated", W, "an ontology type mapped twice in .mappings"},
    CheckInfo{"missing-file", E, "a file or folder named by the prefs file does not exist"},
    CheckInfo{"missing-general-type-cxn", W, "no GeneralTypeCxn construction"},
    CheckInfo{"missing-root", E, "no construction named ROOT"},
    CheckInfo{"missing-table-path", E, "the prefs file sets no TABLE_PATH"},
    CheckInfo{"missing-token", E, "an expected token is missing (colon, name, type, ...)"},
    CheckInfo{"missing-unknown-word", E, "no lexical construction with orth \"UNKNOWN-ITEM\""},
    CheckInfo{"morph-bad-format", E, "a malformed .ecgmorph line"},
    CheckInfo{"morph-invalid-utf8", W,
              "bytes that are not UTF-8 in a .ecgmorph line (read as U+FFFD)", true},
    CheckInfo{"nested-comment", W, "`/*` inside a block comment (comments do not nest)"},
    CheckInfo{"non-order-in-phrasal-form", E, "a phrasal form block holds other than before/meets"},
    CheckInfo{"ontology-line-dropped", W, "text lost with a DEFS:/INSTS: line (several files)"},
    CheckInfo{"ontology-syntax", E, "a malformed ontology statement"},
    CheckInfo{"ontology-unknown-character", W,
              "a character outside the ontology token set (skipped)", true},
    CheckInfo{"order-cycle", E, "before/meets constraints that form a cycle"},
    CheckInfo{"order-outside-form", E, "before/meets outside a form block"},
    CheckInfo{"prefs-bad-value", E, "a prefs setting whose value is not of its type"},
    CheckInfo{"prefs-repeated-setting", W, "a prefs setting given twice (the last wins)"},
    CheckInfo{"prefs-syntax", E, "a malformed prefs block or include"},
    CheckInfo{"reply-duplicate", W, "a reply file entry given twice (the last wins)"},
    CheckInfo{"reply-missing-wording", E, "an outcome kind, setting or list the reply file lacks"},
    CheckInfo{"reply-syntax", E, "a malformed reply file line"},
    CheckInfo{"reply-unknown-feature", E,
              "a reply entry feature that is neither fixed nor a gender"},
    CheckInfo{"reply-unknown-name", E, "an unknown outcome kind, setting or list in a reply file"},
    CheckInfo{"reply-unknown-slot", E, "a wording uses a slot (or form) its outcome kind lacks"},
    CheckInfo{"reserved-role-name", E, "a role, constituent or evoked element named m or f"},
    CheckInfo{"root-without-constituent", E, "ROOT has no constituent"},
    CheckInfo{"shadowed-package", W, "a package hidden by one of the same name earlier"},
    CheckInfo{"subcase-cycle", E, "a cycle in the subcase hierarchy"},
    CheckInfo{"template-syntax", E, "a malformed n-tuple template line"},
    CheckInfo{"template-unknown-name", E, "a template or map name that is not defined"},
    CheckInfo{"template-unknown-role", E, "a template path step no type could have"},
    CheckInfo{"template-unknown-type", E, "a template names a type the grammar lacks"},
    CheckInfo{"token-bad-format", E, "a malformed .tokens line"},
    CheckInfo{"token-chain-not-in-parent", E, "a token constraint the parent does not declare"},
    CheckInfo{"token-type-missing", E, "a token's parent construction does not exist"},
    CheckInfo{"token-value-not-subtype", E, "a token's type is not a subtype of the parent's"},
    CheckInfo{"token-without-morphology", W, "a token lemma no .ecgmorph form leads to"},
    CheckInfo{"too-many-constituents", E, "more constituents than the table can order (64)"},
    CheckInfo{"too-many-definitions", E, "more types in one lattice than ecgc handles (16384)"},
    CheckInfo{"two-extraposed", E, "two extraposed constituents in one construction"},
    CheckInfo{"type-clash-in-binding", E, "an identification of incompatible types"},
    CheckInfo{"undefined-type", E, "a reference to a type that is not defined"},
    CheckInfo{"unexpected-token", E, "a token that cannot appear here"},
    CheckInfo{"unknown-character", E, "a character outside the ECG token set"},
    CheckInfo{"unknown-import", W, "an import of a package that no file defines"},
    CheckInfo{"unknown-ontology-type", E, "an @type not in the ontology"},
    CheckInfo{"unknown-package", W, "a prefs PACKAGE_NAME that no file defines", true},
    CheckInfo{"unknown-role", E, "a slot chain step that names no role"},
    CheckInfo{"unreachable-declaration", W, "a declaration the language accepts but ignores"},
    CheckInfo{"unterminated-comment", E, "a block comment that swallows the rest of the file"},
    CheckInfo{"unterminated-comment-at-eof", W, "a block comment left open at the end of a file"},
    CheckInfo{"unterminated-string", E, "a string literal not closed on its line"},
    CheckInfo{"unused-construction", W, "a construction no parse can ever use"},
};

constexpr bool sorted_by_id() {
  for (std::size_t i = 1; i < kChecks.size(); ++i) {
    if (!(kChecks[i - 1].id < kChecks[i].id)) return false;
  }
  return true;
}
static_assert(sorted_by_id(), "keep kChecks sorted by id");

}  // namespace

std::span<const CheckInfo> check_catalogue() {
  return kChecks;
}

const CheckInfo* find_check(std::string_view id) {
  auto it = std::lower_bound(kChecks.begin(), kChecks.end(), id,
                             [](const CheckInfo& c, std::string_view v) { return c.id < v; });
  return it != kChecks.end() && it->id == id ? &*it : nullptr;
}

}  // namespace ecgc
