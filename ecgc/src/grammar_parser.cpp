// Recursive-descent parser for `.grm` files (ecg-language.md section 3). It is lenient where
// the intent is clear (blocks out of order, a missing ':' between a constituent and its
// type): it reports the problem and reads on, so that one run shows every independent error.
// Anything else ends the current definition; reading resumes at the next definition keyword.
#include <algorithm>
#include <charconv>
#include <string>

#include "ecgc/parse.hpp"
#include "lexer.hpp"

namespace ecgc {
namespace {

using ast::Block;
using ast::Constraint;
using ast::ConstraintOp;
using ast::Definition;
using ast::DefinitionKind;

// Which part of a definition body is being read, to report blocks out of order.
enum class Part { Start, Evokes, Roles, Constituents, Constraints };

// Quotes source text for a message, shortening the rare giant token (a 10 MB line).
std::string quoted(std::string_view s) {
  constexpr std::size_t kLongest = 80;
  if (s.size() > kLongest) return "'" + std::string(s.substr(0, kLongest - 20)) + "...'";
  return "'" + std::string(s) + "'";
}

// More steps than any grammar writes; beyond it a chain is garbage, and splitting it into
// millions of parts would only cost time and memory.
constexpr std::size_t kMaxChainSteps = 256;

class GrammarParser {
 public:
  GrammarParser(FileId file, std::vector<Token> tokens, Diagnostics& diags, std::string& package)
      : tokens_(std::move(tokens)), diags_(diags), package_(package) {
    out_.file = file;
  }

  ast::GrammarFile run() {
    while (peek().kind != Tok::End) {
      if (!parse_item()) synchronize();
    }
    return std::move(out_);
  }

 private:
  // ---- token access ---------------------------------------------------------------------

  const Token& peek(std::size_t ahead = 0) const {
    std::size_t i = pos_ + ahead;
    return i < tokens_.size() ? tokens_[i] : tokens_.back();
  }
  const Token& next() {
    const Token& t = peek();
    if (pos_ + 1 < tokens_.size()) ++pos_;
    last_end_ = t.span.end;
    return t;
  }
  bool accept(Tok kind) {
    if (peek().kind != kind) return false;
    next();
    return true;
  }

  bool at_definition_start() const {
    switch (peek().kind) {
      case Tok::End:
      case Tok::KwSchema:
      case Tok::KwConstruction:
      case Tok::KwGeneral:
      case Tok::KwMap:
      case Tok::KwSituation:
      case Tok::KwPackage:
      case Tok::KwImport:
        return true;
      case Tok::KwFeature:
      case Tok::KwSemantic:
        return peek(1).kind == Tok::KwSchema;
      default:
        return false;
    }
  }

  void synchronize() {
    while (!at_definition_start())
      next();
  }

  // ---- diagnostics ----------------------------------------------------------------------

  std::string describe(const Token& t) const {
    if (t.kind == Tok::End) return "end of file";
    if (is_keyword(t.kind)) return "keyword " + quoted(t.text);
    return std::string(token_description(t.kind)) + " " + quoted(t.text);
  }

  // Reports a syntax error, up to a limit per file: a file of garbage (binary, a truncated
  // dump) would otherwise bury the output under one error per definition attempt.
  void report(CheckRef check, Span span, std::string message) {
    if (++errors_ > kMaxSyntaxErrorsPerFile) {
      if (errors_ == kMaxSyntaxErrorsPerFile + 1) {
        diags_.report(check, span,
                      "too many syntax errors in this file; later ones are not reported");
      }
      return;
    }
    diags_.report(check, span, std::move(message));
  }

  bool fail(CheckRef check, const Token& at, std::string message) {
    report(check, at.span, std::move(message));
    if (current_) current_->damaged = true;
    return false;
  }

  bool unexpected(const Token& at, std::string_view expected) {
    if (is_keyword(at.kind) && peek(1).kind == Tok::Colon && &at == &peek()) {
      return fail("keyword-as-identifier", at,
                  quoted(at.text) + " is a keyword and cannot be used as a name here");
    }
    if (at.kind == Tok::Number) {
      return fail("bad-number", at,
                  "unexpected number " + quoted(at.text) + "; ECG has no number literals " +
                      "outside constituent annotations (write values as strings: \"3\")");
    }
    return fail("unexpected-token", at,
                "unexpected " + describe(at) + "; expected " + std::string(expected));
  }

  // ---- pieces -----------------------------------------------------------------------------

  bool parse_name(ast::Name& out, std::string_view what) {
    const Token& t = peek();
    if (t.kind == Tok::Ident) {
      next();
      out.text = std::string(t.text);
      out.span = t.span;
      return true;
    }
    if (is_keyword(t.kind)) {
      return fail("keyword-as-identifier", t,
                  quoted(t.text) + " is a keyword and cannot be used as " + std::string(what));
    }
    if (t.kind == Tok::Chain) {
      return fail("bad-slot-chain", t,
                  "expected " + std::string(what) + ", found the slot chain " + quoted(t.text));
    }
    return unexpected(t, what);
  }

  bool parse_typespec(ast::TypeRef& out, std::string_view what) {
    const Token& t = peek();
    if (t.kind == Tok::ExtIdent) {
      next();
      out = ast::TypeRef{std::string(t.text), true, t.span};
      return true;
    }
    ast::Name n;
    if (!parse_name(n, what)) return false;
    out = ast::TypeRef{n.text, false, n.span};
    return true;
  }

  // A slot chain, joining pieces written with blanks around '.' (reported) so that the
  // constraint can still be read.
  bool parse_chain(ast::SlotChain& out) {
    const Token& first = peek();
    if (first.kind == Tok::Dot) {
      return fail("bad-slot-chain", first, "slot chain cannot start with '.'");
    }
    if (first.kind != Tok::Ident && first.kind != Tok::Chain) {
      if (is_keyword(first.kind)) {
        return fail("keyword-as-identifier", first,
                    quoted(first.text) + " is a keyword; it can only appear inside a slot " +
                        "chain (self.m." + std::string(first.text) + "), not alone");
      }
      return unexpected(first, "a slot chain");
    }
    next();
    std::string text(first.text);
    out.span = first.span;
    while (peek().kind == Tok::Dot) {
      const Token& dot = next();
      const Token& after = peek();
      if (after.kind == Tok::Ident || after.kind == Tok::Chain || is_keyword(after.kind)) {
        report("bad-slot-chain", Span{dot.span.file, out.span.begin, after.span.end},
               "blanks around '.' in slot chain " + quoted(text + "." + std::string(after.text)) +
                   "; write it without blanks");
        next();
        text += "." + std::string(after.text);
        out.span.end = after.span.end;
      } else {
        report("bad-slot-chain", dot.span, "slot chain " + quoted(text) + " ends with '.'");
      }
      if (current_) current_->damaged = true;
    }
    if (static_cast<std::size_t>(std::count(text.begin(), text.end(), '.')) >= kMaxChainSteps) {
      return fail("bad-slot-chain", first,
                  "a slot chain of more than " + std::to_string(kMaxChainSteps) + " steps");
    }
    if (!parse_chain_text(text, out.parts)) {
      return fail("bad-slot-chain", first, "malformed slot chain " + quoted(text));
    }
    return true;
  }

  bool parse_parents(Definition& d) {
    if (!accept(Tok::KwSubcase)) return true;
    accept(Tok::KwOf);
    do {
      ast::Name parent;
      if (!parse_name(parent, "a parent type name")) return false;
      d.parents.push_back(std::move(parent));
    } while (accept(Tok::Comma));
    return true;
  }

  bool parse_block_type(Block& b) {
    if (!accept(Tok::Colon)) return true;
    ast::TypeRef t;
    if (!parse_typespec(t, "a block type")) return false;
    b.type = std::move(t);
    return true;
  }

  bool parse_evoke(Block& b) {
    ast::Evoke e;
    e.span = next().span;  // `evokes`
    if (!parse_typespec(e.type, "the evoked type")) return false;
    if (!accept(Tok::KwAs)) {
      return fail("missing-token", peek(), "expected 'as NAME' after 'evokes " + e.type.name + "'");
    }
    if (!parse_name(e.as, "the name of an evoked element")) return false;
    e.span.end = last_end_;
    b.evokes.push_back(std::move(e));
    return true;
  }

  bool parse_roles(Block& b) {
    next();  // `roles`
    while (peek().kind == Tok::Ident) {
      ast::Role r;
      parse_name(r.name, "a role name");
      r.span = r.name.span;
      if (accept(Tok::Colon)) {
        ast::TypeRef t;
        if (!parse_typespec(t, "a role type")) return false;
        r.type = std::move(t);
      }
      r.span.end = last_end_;
      b.roles.push_back(std::move(r));
    }
    // `roles form`: a keyword where a role name belongs, rather than whatever may follow a
    // role list (the next block or definition).
    const Token& t = peek();
    if (is_keyword(t.kind) && !can_follow_roles(t.kind)) {
      return fail("keyword-as-identifier", t,
                  quoted(t.text) + " is a keyword and cannot be used as a role name");
    }
    return true;
  }

  bool can_follow_roles(Tok kind) const {
    switch (kind) {
      case Tok::KwEvokes:
      case Tok::KwRoles:
      case Tok::KwConstraints:
        return true;
      case Tok::KwConstructional:
      case Tok::KwForm:
      case Tok::KwMeaning:
        return current_ && current_->kind == DefinitionKind::Construction;
      default:
        return at_definition_start();
    }
  }

  bool parse_probability(const Token& t, double& value) {
    std::string_view s = t.text;
    bool prob_form = s == "1" || s == "1.0" ||
                     (s.size() > 2 && s.substr(0, 2) == "0." &&
                      s.find_first_not_of("0123456789", 2) == std::string_view::npos) ||
                     (s.size() > 1 && s[0] == '.' &&
                      s.find_first_not_of("0123456789", 1) == std::string_view::npos);
    if (!prob_form) {
      return fail("bad-number", t, quoted(s) + " is not a probability (write 0.9, .9, 1 or 1.0)");
    }
    // from_chars, not stod: stod throws on a long run of zeros that underflows.
    std::string digits = s[0] == '.' ? "0" + std::string(s) : std::string(s);
    value = 0;
    std::from_chars(digits.data(), digits.data() + digits.size(), value);
    return true;
  }

  bool parse_annotation(ast::Constituent& c) {
    const Token& open = next();  // `[`
    c.annotation_span = open.span;
    do {
      const Token& t = peek();
      if (t.kind != Tok::Number) return unexpected(t, "a probability");
      next();
      double p = 0;
      if (!parse_probability(t, p)) return false;
      c.probabilities.push_back(p);
    } while (accept(Tok::Comma));
    if (!accept(Tok::RBracket)) return unexpected(peek(), "']' to close the annotation");
    c.annotation_span.end = last_end_;
    if (c.probabilities.size() > 2) {
      report("bad-annotation", c.annotation_span,
             "an annotation holds one or two probabilities ([local] or [local, "
             "non-local]); the ICSI analyzer refuses three");
      if (current_) current_->damaged = true;
    }
    return true;
  }

  bool parse_constituent(Block& b) {
    ast::Constituent c;
    c.span = peek().span;
    if (accept(Tok::KwOptional)) {
      c.marker = ast::ConstituentMarker::Optional;
    } else if (accept(Tok::KwExtraposed)) {
      c.marker = ast::ConstituentMarker::Extraposed;
    }
    if (peek().kind == Tok::KwOptional || peek().kind == Tok::KwExtraposed) {
      return fail("unexpected-token", peek(),
                  "a constituent takes at most one of 'optional' and 'extraposed'");
    }
    if (!parse_name(c.name, "a constituent name")) return false;
    if (!accept(Tok::Colon)) {
      if (peek().kind != Tok::Ident) {
        return fail(
            "missing-token", peek(),
            "expected ':' and a construction type after constituent " + quoted(c.name.text));
      }
      // `det TheWord`: the intent is clear, so report and read on.
      report("missing-token", Span{c.name.span.file, c.name.span.end, peek().span.begin},
             "missing ':' between constituent " + quoted(c.name.text) + " and its type " +
                 quoted(peek().text));
      if (current_) current_->damaged = true;
    }
    if (!parse_name(c.type, "a construction type")) return false;
    if (peek().kind == Tok::LBracket && !parse_annotation(c)) return false;
    c.span.end = last_end_;
    b.constituents.push_back(std::move(c));
    return true;
  }

  bool parse_constituents(Block& b) {
    b.has_constituents_keyword = true;
    next();  // `constituents`
    while (peek().kind == Tok::Ident || peek().kind == Tok::KwOptional ||
           peek().kind == Tok::KwExtraposed) {
      if (!parse_constituent(b)) return false;
    }
    return true;
  }

  bool parse_value(ast::Value& v, bool types_only) {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::ExtIdent:
        v.kind = ast::Value::Kind::Ontology;
        break;
      case Tok::String:
        v.kind = ast::Value::Kind::String;
        break;
      case Tok::Ident:
      case Tok::Chain:
        if (types_only) return unexpected(t, "an @type or a string");
        v.kind = t.kind == Tok::Ident ? ast::Value::Kind::Name : ast::Value::Kind::Chain;
        break;
      case Tok::Number:
        return fail("bad-number", t,
                    "number " + quoted(t.text) + " must be written as a string: \"" +
                        std::string(t.text) + "\"");
      default:
        return unexpected(t, "a value (@type, \"string\" or a type name)");
    }
    next();
    v.text = std::string(t.text);
    v.span = t.span;
    return true;
  }

  bool parse_constraint(Block& b) {
    Constraint c;
    c.span = peek().span;
    c.ignored = accept(Tok::KwIgnore);
    if (!parse_chain(c.lhs)) return false;
    const Token& op = peek();
    switch (op.kind) {
      case Tok::Identify:
      case Tok::KwBefore:
      case Tok::KwMeets: {
        next();
        c.op = op.kind == Tok::Identify   ? ConstraintOp::Identify
               : op.kind == Tok::KwBefore ? ConstraintOp::Before
                                          : ConstraintOp::Meets;
        ast::SlotChain rhs;
        if (!parse_chain(rhs)) return false;
        c.rhs = std::move(rhs);
        break;
      }
      case Tok::Assign:
      case Tok::Negate:
      case Tok::UniAssign: {
        next();
        c.op = op.kind == Tok::Assign   ? ConstraintOp::Assign
               : op.kind == Tok::Negate ? ConstraintOp::Negate
                                        : ConstraintOp::Unidirectional;
        ast::Value v;
        if (!parse_value(v, c.op != ConstraintOp::Assign)) return false;
        c.value = std::move(v);
        break;
      }
      default:
        return fail("missing-token", op,
                    "expected a constraint operator (<-->, <--, #, <=, before, meets) after " +
                        quoted(c.lhs.text()) + ", found " + describe(op));
    }
    c.span.end = last_end_;
    b.constraints.push_back(std::move(c));
    return true;
  }

  bool parse_constraints(Block& b) {
    next();  // `constraints`
    while (peek().kind == Tok::Ident || peek().kind == Tok::Chain || peek().kind == Tok::KwIgnore ||
           peek().kind == Tok::Dot) {
      if (!parse_constraint(b)) return false;
    }
    return true;
  }

  // The items of one body or block, in the fixed order evokes, roles/constituents,
  // constraints. Items out of order are read anyway and reported.
  bool parse_block_items(Block& b, bool allow_evokes, bool allow_roles, bool allow_constituents,
                         std::string_view where) {
    Part part = Part::Start;
    auto enter = [&](Part p, const Token& t, std::string_view what) {
      if (p < part || (p == part && p != Part::Evokes)) {
        report("block-order", t.span,
               std::string(what) + " out of order in " + std::string(where) +
                   " (the order is evokes, roles or constituents, constraints)");
        if (current_) current_->damaged = true;
      }
      if (p > part) part = p;
    };
    while (true) {
      const Token& t = peek();
      if (t.kind == Tok::KwEvokes && allow_evokes) {
        enter(Part::Evokes, t, "'evokes'");
        if (!parse_evoke(b)) return false;
      } else if (t.kind == Tok::KwRoles && allow_roles) {
        enter(Part::Roles, t, "'roles'");
        if (!parse_roles(b)) return false;
      } else if (t.kind == Tok::KwConstituents && allow_constituents) {
        enter(Part::Constituents, t, "'constituents'");
        if (!parse_constituents(b)) return false;
      } else if (t.kind == Tok::KwConstraints) {
        enter(Part::Constraints, t, "'constraints'");
        if (!parse_constraints(b)) return false;
      } else {
        return true;
      }
    }
  }

  // After a definition: the next token must begin another one.
  bool expect_definition_end(std::string_view expected) {
    if (at_definition_start()) return true;
    return unexpected(peek(), expected);
  }

  // ---- definitions ------------------------------------------------------------------------

  Definition& begin_definition(DefinitionKind kind, Span start) {
    out_.definitions.emplace_back();
    Definition& d = out_.definitions.back();
    d.kind = kind;
    d.package = package_;
    d.package_declared_in_file = package_seen_;
    d.span = start;
    current_ = &d;
    return d;
  }

  bool finish_definition(bool ok) {
    if (current_) current_->span.end = last_end_;
    current_ = nullptr;
    return ok;
  }

  bool parse_schema_like(DefinitionKind kind, Span start, bool general, std::string prefix) {
    Definition& d = begin_definition(kind, start);
    d.general = general;
    d.schema_prefix = std::move(prefix);
    std::string_view what = kind == DefinitionKind::Schema ? "a schema name"
                            : kind == DefinitionKind::Map  ? "a map name"
                                                           : "a situation name";
    bool ok = parse_name(d.name, what) && parse_parents(d);
    if (ok) {
      d.body.present = true;
      ok = parse_block_items(d.body, true, true, false, "schema " + d.name.text) &&
           expect_definition_end("'evokes', 'roles', 'constraints' or the next definition");
    }
    return finish_definition(ok);
  }

  bool parse_construction(Span start, bool general) {
    Definition& d = begin_definition(DefinitionKind::Construction, start);
    d.general = general;
    bool ok = parse_name(d.name, "a construction name") && parse_parents(d);
    int last_block = 0;  // 1 constructional, 2 form, 3 meaning
    while (ok) {
      const Token& t = peek();
      int block = t.kind == Tok::KwConstructional ? 1
                  : t.kind == Tok::KwForm         ? 2
                  : t.kind == Tok::KwMeaning      ? 3
                                                  : 0;
      if (block == 0) break;
      if (block <= last_block) {
        report("block-order", t.span,
               quoted(t.text) + " block out of order in construction " + d.name.text +
                   " (the order is constructional, form, meaning, each at most once)");
        d.damaged = true;
      }
      last_block = std::max(last_block, block);
      Block& b = block == 1 ? d.constructional : block == 2 ? d.form : d.meaning;
      b.present = true;
      b.keyword_span = next().span;
      std::string where = std::string(t.text) + " block of " + d.name.text;
      ok = parse_block_type(b) && parse_block_items(b, block != 2, block == 3, block == 1, where);
    }
    if (ok) {
      ok = expect_definition_end("'constructional', 'form', 'meaning' or the next definition");
    }
    return finish_definition(ok);
  }

  bool parse_package_or_import(bool package) {
    const Token& kw = next();
    ast::Name n;
    if (!parse_name(n, package ? "a package name" : "an imported package name")) return false;
    Span s{kw.span.file, kw.span.begin, last_end_};
    if (package) {
      package_ = n.text;
      package_seen_ = true;
      out_.packages.push_back(ast::PackageDecl{std::move(n), s});
    } else {
      out_.imports.push_back(ast::ImportDecl{package_, std::move(n), s});
    }
    return true;
  }

  bool parse_item() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::KwPackage:
        return parse_package_or_import(true);
      case Tok::KwImport:
        return parse_package_or_import(false);
      case Tok::KwSchema:
        next();
        return parse_schema_like(DefinitionKind::Schema, t.span, false, "");
      case Tok::KwFeature:
      case Tok::KwSemantic:
        if (peek(1).kind != Tok::KwSchema) break;
        next();
        next();
        return parse_schema_like(DefinitionKind::Schema, t.span, false, std::string(t.text));
      case Tok::KwConstruction:
        next();
        return parse_construction(t.span, false);
      case Tok::KwMap:
      case Tok::KwSituation:
        next();
        return parse_schema_like(
            t.kind == Tok::KwMap ? DefinitionKind::Map : DefinitionKind::Situation, t.span, false,
            "");
      case Tok::KwGeneral: {
        next();
        const Token& what = peek();
        if (what.kind == Tok::KwConstruction) {
          next();
          return parse_construction(t.span, true);
        }
        if (what.kind == Tok::KwMap || what.kind == Tok::KwSituation) {
          next();
          return parse_schema_like(
              what.kind == Tok::KwMap ? DefinitionKind::Map : DefinitionKind::Situation, t.span,
              true, "");
        }
        if (what.kind == Tok::KwSchema) {
          return fail("unexpected-token", what,
                      quoted(t.text) + " applies to constructions, maps and situations; " +
                          "there is no general schema");
        }
        return unexpected(what, "'construction' after " + quoted(t.text));
      }
      default:
        break;
    }
    fail("unexpected-token", t,
         "unexpected " + describe(t) + " at the top level; expected a definition " +
             "(schema, construction, general construction, ...), package or import");
    next();
    return false;
  }

  static constexpr std::size_t kMaxSyntaxErrorsPerFile = 100;

  std::vector<Token> tokens_;
  std::size_t errors_ = 0;
  std::size_t pos_ = 0;
  std::uint32_t last_end_ = 0;
  Diagnostics& diags_;
  std::string& package_;
  bool package_seen_ = false;
  ast::GrammarFile out_;
  Definition* current_ = nullptr;  // points into out_.definitions while one is read
};

}  // namespace

std::string ast::SlotChain::text() const {
  std::string s;
  for (const std::string& p : parts) {
    if (!s.empty()) s += '.';
    s += p;
  }
  return s;
}

ast::GrammarFile parse_grammar(FileId file, const SourceManager& sources, Diagnostics& diags,
                               std::string& current_package) {
  std::vector<Token> tokens = lex_grammar(file, sources, diags);
  return GrammarParser(file, std::move(tokens), diags, current_package).run();
}

}  // namespace ecgc
