// `.ont` ontology files (ecg-language.md section 5): `DEFS:` then parenthesised definitions,
// `INSTS:` then instance statements. Only type declarations are kept; relations,
// co-indexations and instances are checked for their shape and counted. The lexer pulls one
// token at a time, so a pathological file (a 10 MB line of parentheses) costs no memory.
#include <algorithm>
#include <string>

#include "ecgc/parse.hpp"
#include "parse_ontology_lexer.hpp"
#include "parse_text_files.hpp"

namespace ecgc {
namespace {

using ontology::Keyword;
using ontology::keyword_of;
using ontology::OntologyLexer;
using ontology::OntTok;
using ontology::OntToken;
using text_files::FileReporter;
using text_files::in_quotes;

bool is_instance_statement(Keyword k) {
  return k == Keyword::Ind || k == Keyword::Inst || k == Keyword::Fil || k == Keyword::Rem ||
         k == Keyword::SetCurrentInterval;
}

enum class Section : std::uint8_t { BeforeDefs, Defs, Insts };

constexpr int kMaxValueNesting = 64;

class OntologyParser {
 public:
  OntologyParser(FileReporter& out, std::string_view text, bool combined, ast::OntologyFile& result)
      : out_(out), lex_(out, text), combined_(combined), result_(result) {
    section_ = combined ? Section::Defs : Section::BeforeDefs;
    tok_ = lex_.next();
  }

  void run() {
    while (tok_.kind != OntTok::End) {
      switch (tok_.kind) {
        case OntTok::Defs:
        case OntTok::Insts:
          marker();
          break;
        case OntTok::LParen:
          statement();
          break;
        case OntTok::RParen:
          error(tok_, "a ')' that closes nothing");
          consume();
          break;
        default:
          stray_tokens();
          break;
      }
    }
    if (!combined_) check_markers_seen();
  }

 private:
  Span span(const OntToken& t) const { return out_.span(t.begin, t.end); }
  Span span(std::uint32_t b, std::uint32_t e) const { return out_.span(b, e); }
  // An error at the end of the file means the statement being read is not closed: say so
  // where it starts, once.
  void error(const OntToken& t, std::string message) {
    if (in_statement_ && (t.kind == OntTok::End || is_marker(t))) {
      report_unclosed();
      return;
    }
    out_.report("ontology-syntax", span(t), std::move(message));
  }

  void report_unclosed() {
    if (unclosed_reported_) return;
    unclosed_reported_ = true;
    out_.report("ontology-syntax", span(open_),
                is_marker(tok_) ? "this statement is not closed with ')' before the next "
                                  "section marker"
                                : "this statement is never closed with ')': the file ends "
                                  "inside it");
  }

  static bool is_marker(const OntToken& t) {
    return t.kind == OntTok::Defs || t.kind == OntTok::Insts;
  }

  void consume() {
    if (tok_.kind == OntTok::LParen) ++depth_;
    if (tok_.kind == OntTok::RParen && depth_ > 0) --depth_;
    last_end_ = tok_.end;
    tok_ = lex_.next();
  }

  bool is_word() const { return tok_.kind == OntTok::Word; }
  Keyword keyword() const { return is_word() ? keyword_of(tok_.text) : Keyword::None; }

  void marker() {
    bool defs = tok_.kind == OntTok::Defs;
    if (combined_) {
      error(tok_,
            "in a combined ontology only lines holding 'DEFS:' or 'INSTS:' exactly "
            "(in that case) are dropped; this marker stays and breaks the file");
    } else if (defs && section_ != Section::BeforeDefs) {
      error(tok_, section_ == Section::Defs ? "a second 'DEFS:'" : "'DEFS:' after 'INSTS:'");
    } else if (!defs && section_ != Section::Defs) {
      error(tok_, section_ == Section::Insts ? "a second 'INSTS:'" : "'INSTS:' before 'DEFS:'");
    }
    if (defs && section_ == Section::BeforeDefs) section_ = Section::Defs;
    if (!defs) section_ = Section::Insts;
    seen_defs_ = seen_defs_ || defs;
    seen_insts_ = seen_insts_ || !defs;
    consume();
  }

  void check_markers_seen() {
    Span at_start = span(0, 0);
    if (!seen_defs_) {
      out_.report("ontology-syntax", at_start,
                  "no 'DEFS:' line: a single ontology file starts its definitions with 'DEFS:'");
    }
    if (!seen_insts_) {
      out_.report("ontology-syntax", out_.end_of_text(),
                  "no 'INSTS:' line: a single ontology file ends its definitions with "
                  "'INSTS:' (the ICSI reader requires it even without instances)");
    }
  }

  // Words outside parentheses: one report for the whole run of them.
  void stray_tokens() {
    error(tok_, "expected '(' to start a statement, found " + in_quotes(tok_.text));
    while (tok_.kind == OntTok::Word || tok_.kind == OntTok::BadWord ||
           tok_.kind == OntTok::String) {
      consume();
    }
  }

  void statement() {
    open_ = tok_;
    in_statement_ = true;
    std::size_t outer = depth_;
    consume();
    if (!statement_body(open_) || depth_ > outer) recover(outer);
    in_statement_ = false;
  }

  // Skips to the ')' that closes the statement opened at depth `outer`; a section marker
  // cannot be inside a statement, so it ends the skipping too.
  void recover(std::size_t outer) {
    while (tok_.kind != OntTok::End && !is_marker(tok_) && depth_ > outer)
      consume();
    if (depth_ > outer) {
      report_unclosed();
      depth_ = outer;
    }
  }

  bool statement_body(const OntToken& open) {
    bool modifiers = skip_modifiers();
    Keyword kw = keyword();
    if (kw == Keyword::None) {
      error(tok_, tok_.kind == OntTok::End ? "the file ends inside a statement"
                                           : "expected a statement keyword (type, sub, rel, "
                                             "...), found " +
                                                 describe(tok_));
      return false;
    }
    if (modifiers && kw != Keyword::Rel && kw != Keyword::Fun) {
      error(tok_, "'persistent' and 'nonblocking' only modify 'rel' and 'fun'");
      return false;
    }
    if (!in_right_section(kw)) return false;
    OntToken keyword_token = tok_;
    consume();
    switch (kw) {
      case Keyword::Type:
        return type_statement(open);
      case Keyword::Sub:
        return sub_statement(open);
      case Keyword::Rel:
      case Keyword::Fun:
        return counted(names(3, "a relation name, domain and range"), result_.relations);
      case Keyword::Eq:
        return counted(names(3, "a type and two relations"), result_.relations);
      case Keyword::Package:
      case Keyword::Import:
        return any_words_then_close();
      case Keyword::Ind:
        return counted(names(2, "an instance name and its type"), result_.instances);
      case Keyword::Inst:
        return counted(inst_statement(0), result_.instances);
      case Keyword::Fil:
        return counted(fil_statement(0), result_.instances);
      case Keyword::Rem:
        return counted(rem_statement(), result_.instances);
      case Keyword::SetCurrentInterval:
        return counted(names(1, "an interval name"), result_.instances);
      default:
        error(keyword_token, in_quotes(keyword_token.text) + " cannot start a statement");
        return false;
    }
  }

  static bool counted(bool ok, std::uint32_t& counter) {
    if (ok) ++counter;
    return ok;
  }

  bool in_right_section(Keyword kw) {
    bool instance = is_instance_statement(kw);
    if (section_ == Section::BeforeDefs) {
      if (!reported_before_defs_) {
        error(tok_, "a statement before 'DEFS:'");
        reported_before_defs_ = true;
      }
      return !instance;
    }
    if (instance && section_ == Section::Defs) {
      error(tok_, combined_ ? "an instance statement in a combined ontology: the ICSI loader "
                              "puts every statement of several files among the definitions, "
                              "where instances fail"
                            : "an instance statement in the 'DEFS:' section");
      return false;
    }
    if (!instance && section_ == Section::Insts) {
      error(tok_, "a definition in the 'INSTS:' section");
      return false;
    }
    return true;
  }

  bool skip_modifiers() {
    bool any = false;
    while (keyword() == Keyword::Persistent || keyword() == Keyword::Nonblocking) {
      consume();
      any = true;
    }
    return any;
  }

  static std::string describe(const OntToken& t) {
    switch (t.kind) {
      case OntTok::End:
        return "the end of the file";
      case OntTok::LParen:
        return "'('";
      case OntTok::RParen:
        return "')'";
      default:
        return in_quotes(t.text);
    }
  }

  bool name(std::string_view what, ast::Name* out) {
    if (!is_word() || keyword() != Keyword::None) {
      error(tok_, "expected " + std::string(what) + ", found " + describe(tok_) +
                      (is_word()                      ? " (a keyword)"
                       : tok_.kind == OntTok::BadWord ? " (names start with a letter)"
                                                      : ""));
      return false;
    }
    if (out) *out = ast::Name{std::string(tok_.text), span(tok_)};
    consume();
    return true;
  }

  bool close() {
    if (tok_.kind == OntTok::RParen) {
      consume();
      return true;
    }
    error(tok_, "expected ')', found " + describe(tok_));
    return false;
  }

  bool names(int count, std::string_view what) {
    for (int i = 0; i < count; ++i) {
      if (!name(what, nullptr)) return false;
    }
    return close();
  }

  bool any_words_then_close() {
    while (is_word())
      consume();
    return close();
  }

  // (type NAME [sub P ...] [rel (R RANGE) ...] [eq (R1 R2) ...])
  bool type_statement(const OntToken& open) {
    ast::OntologyType type;
    if (!name("a type name", &type.name)) return false;
    int stage = 0;
    while (tok_.kind != OntTok::RParen) {
      Keyword kw = keyword();
      int clause = kw == Keyword::Sub ? 1 : kw == Keyword::Rel ? 2 : kw == Keyword::Eq ? 3 : 0;
      if (clause == 0) {
        error(tok_, "expected 'sub', 'rel', 'eq' or ')', found " + describe(tok_));
        return false;
      }
      if (clause <= stage) {
        error(tok_, "the parts of a type declaration come in the order sub, rel, eq, each once");
        return false;
      }
      stage = clause;
      consume();
      bool ok = clause == 1 ? parents(type.parents) : clause == 2 ? pairs(true) : pairs(false);
      if (!ok) return false;
    }
    consume();
    type.span = span(open.begin, last_end_);
    result_.types.push_back(std::move(type));
    return true;
  }

  // (sub NAME P1 P2 ...)
  bool sub_statement(const OntToken& open) {
    ast::OntologyType type;
    if (!name("a type name", &type.name) || !parents(type.parents) || !close()) return false;
    type.span = span(open.begin, last_end_);
    result_.types.push_back(std::move(type));
    return true;
  }

  bool parents(std::vector<ast::Name>& out) {
    while (is_word() && keyword() == Keyword::None) {
      out.push_back(ast::Name{std::string(tok_.text), span(tok_)});
      consume();
    }
    if (out.empty()) {
      error(tok_, "expected a parent type after 'sub', found " + describe(tok_));
      return false;
    }
    return true;
  }

  // `rel (R RANGE) ...` (each pair may carry persistent/nonblocking) or `eq (R1 R2) ...`.
  bool pairs(bool relations) {
    int count = 0;
    while (true) {
      if (relations) skip_modifiers();
      if (tok_.kind != OntTok::LParen) break;
      consume();
      if (relations) skip_modifiers();
      if (!name(relations ? "a relation name" : "a relation", nullptr) ||
          !name(relations ? "the relation's range" : "a second relation", nullptr) || !close()) {
        return false;
      }
      ++result_.relations;
      ++count;
    }
    if (count == 0) {
      error(tok_, std::string("expected '(' after '") + (relations ? "rel" : "eq") + "', found " +
                      describe(tok_));
      return false;
    }
    return true;
  }

  // (inst [NAME] TYPE [PARENT PRECEDING] [fil (REL VALUE) ...])
  bool inst_statement(int nesting) {
    int words = 0;
    while (is_word() && keyword() == Keyword::None) {
      consume();
      ++words;
    }
    if (words != 1 && words != 2 && words != 4) {
      error(tok_,
            "an 'inst' statement names a type, a name and a type, or a name, type, "
            "parent and preceding interval");
      return false;
    }
    while (keyword() == Keyword::Fil) {
      consume();
      if (tok_.kind != OntTok::LParen) {
        error(tok_, "expected '(' after 'fil', found " + describe(tok_));
        return false;
      }
      consume();
      if (!name("a relation name", nullptr) || !value(nesting) || !close()) return false;
    }
    return close();
  }

  // (fil REL HOLDER VALUE)
  bool fil_statement(int nesting) {
    return name("a relation name", nullptr) && name("the holder", nullptr) && value(nesting) &&
           close();
  }

  // (rem REL HOLDER [VALUE])
  bool rem_statement() {
    if (!name("a relation name", nullptr) || !name("the holder", nullptr)) return false;
    if (tok_.kind != OntTok::RParen && !value(0)) return false;
    return close();
  }

  // A filler: a name, a string, or a nested (inst ...).
  bool value(int nesting) {
    if (tok_.kind == OntTok::String || (is_word() && keyword() == Keyword::None)) {
      consume();
      return true;
    }
    if (tok_.kind != OntTok::LParen) {
      error(tok_, "expected a name, a string or '(inst ...)', found " + describe(tok_));
      return false;
    }
    if (nesting >= kMaxValueNesting) {
      error(tok_, "instances nested too deeply");
      return false;
    }
    consume();
    if (keyword() != Keyword::Inst) {
      error(tok_, "expected 'inst' after '(', found " + describe(tok_));
      return false;
    }
    consume();
    return inst_statement(nesting + 1);
  }

  FileReporter& out_;
  OntologyLexer lex_;
  bool combined_;
  ast::OntologyFile& result_;
  OntToken tok_;
  std::size_t depth_ = 0;
  std::uint32_t last_end_ = 0;
  Section section_ = Section::BeforeDefs;
  bool seen_defs_ = false;
  bool seen_insts_ = false;
  bool reported_before_defs_ = false;
  OntToken open_;  // the '(' of the statement being read
  bool in_statement_ = false;
  bool unclosed_reported_ = false;
};

// In a combined ontology the ICSI loader drops every line containing `DEFS:` or `INSTS:`
// before lexing. Blanking those lines (terminators kept) has the same effect and keeps every
// offset, so spans still point into the real file. Anything else on such a line is lost.
std::string drop_marker_lines(FileReporter& out) {
  std::string masked(out.text());
  text_files::LineReader lines(out.text());
  text_files::Line line;
  while (lines.next(line)) {
    if (!text_files::contains(line.text, "DEFS:") && !text_files::contains(line.text, "INSTS:")) {
      continue;
    }
    auto begin = static_cast<std::size_t>(line.text.data() - out.text().data());
    std::fill_n(masked.begin() + static_cast<std::ptrdiff_t>(begin), line.text.size(), ' ');
    std::string rest(line.text);
    for (std::string_view marker : {std::string_view("DEFS:"), std::string_view("INSTS:")}) {
      for (std::size_t at = rest.find(marker); at != std::string::npos; at = rest.find(marker)) {
        rest.erase(at, marker.size());
      }
    }
    std::string_view left = text_files::trim(rest);
    if (!left.empty() && !left.starts_with("//")) {
      out.report("ontology-line-dropped", line.text,
                 "in a combined ontology this line is dropped because it holds a section "
                 "marker, and with it " +
                     in_quotes(left));
    }
  }
  return masked;
}

}  // namespace

ast::OntologyFile parse_ontology(FileId file, const SourceManager& sources, Diagnostics& diags,
                                 bool combined) {
  ast::OntologyFile result;
  result.file = file;
  result.combined = combined;
  FileReporter out(file, sources.text(file), diags);
  if (!out.check_not_binary()) return result;
  std::string masked;
  std::string_view text = out.text();
  if (combined) {
    masked = drop_marker_lines(out);
    text = masked;
  }
  OntologyParser(out, text, combined, result).run();
  return result;
}

}  // namespace ecgc
