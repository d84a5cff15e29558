// The HTML coverage report: one page, its style inline, the bar chart drawn with CSS widths,
// so that it opens anywhere (a browser without network, a CI artifact viewer).
#include <algorithm>
#include <iomanip>
#include <sstream>

#include "construe/coverage/coverage.hpp"
#include "construe/text/markup.hpp"

namespace construe::coverage {

using text::escape_markup;
namespace {

constexpr const char* kStyle = R"css(
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px auto; max-width: 1100px; color: #1d2330; padding: 0 16px; }
h1 { font-size: 22px; margin: 0 0 4px; }
h2 { font-size: 17px; margin: 28px 0 8px; border-bottom: 1px solid #d9dde5; padding-bottom: 4px; }
.sub { color: #5a6475; margin: 0 0 16px; }
.cards { display: flex; flex-wrap: wrap; gap: 12px; }
.card { border: 1px solid #d9dde5; border-radius: 6px; padding: 10px 14px; min-width: 150px; }
.card b { display: block; font-size: 20px; }
.card span { color: #5a6475; font-size: 12px; }
.meter { height: 6px; background: #e6e9ef; border-radius: 3px; margin-top: 6px; overflow: hidden; display: flex; }
.meter i { display: block; height: 100%; }
table { border-collapse: collapse; width: 100%; }
th, td { text-align: left; padding: 3px 8px; border-bottom: 1px solid #eef0f4; vertical-align: top; }
th { background: #f5f6f9; font-weight: 600; }
td.n { text-align: right; font-variant-numeric: tabular-nums; width: 4em; }
.chart td.name { width: 32%; font-family: ui-monospace, monospace; font-size: 12.5px; word-break: break-all; }
.bar { height: 14px; border-radius: 2px; min-width: 2px; }
.lexical { background: #6b9bd1; } .phrasal { background: #d1896b; } .general { background: #8fbf7f; } .morph { background: #b08fd1; }
.legend span { display: inline-block; margin-right: 14px; font-size: 12px; }
.legend i { display: inline-block; width: 10px; height: 10px; margin-right: 4px; border-radius: 2px; }
.badge { display: inline-block; padding: 0 6px; border-radius: 3px; font-size: 12px; color: #fff; }
.complete { background: #3c8d4f; } .partial { background: #c58a1b; } .none { background: #b8423a; }
.words { font-family: ui-monospace, monospace; font-size: 12.5px; }
.dead { columns: 3 220px; font-family: ui-monospace, monospace; font-size: 12.5px; margin: 0; padding-left: 18px; }
details { margin: 8px 0; } summary { cursor: pointer; color: #2c5d9c; }
.note { color: #5a6475; font-size: 12.5px; }
.nav { font-size: 13px; margin: 14px 0 0; } .nav a { color: #2c5d9c; }
)css";

std::string esc(std::string_view s) {
  return escape_markup(s);
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v)
    out += (out.empty() ? "" : " ") + s;
  return out;
}

double pct(std::size_t part, std::size_t whole) {
  return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << v;
  return s.str();
}

void card(std::ostringstream& out, const std::string& label, const Counts& c) {
  out << "<div class=card><b>" << c.used << " / " << c.total << "</b><span>" << esc(label)
      << " used (" << fmt(pct(c.used, c.total))
      << "%)</span><div class=meter><i class=complete style=\"width:" << fmt(pct(c.used, c.total))
      << "%\"></i></div></div>\n";
}

void sentence_card(std::ostringstream& out, const Report& r) {
  std::size_t n[3] = {0, 0, 0};
  for (const Sentence& s : r.sentences)
    ++n[s.kind == "complete" ? 0 : s.kind == "partial" ? 1 : 2];
  const std::size_t total = r.sentences.size();
  out << "<div class=card><b>" << n[0] << " / " << total
      << "</b><span>sentences analysed completely; " << n[1] << " partially, " << n[2]
      << " not at all</span><div class=meter>";
  const char* cls[] = {"complete", "partial", "none"};
  for (int k = 0; k < 3; ++k)
    out << "<i class=" << cls[k] << " style=\"width:" << fmt(pct(n[k], total)) << "%\"></i>";
  out << "</div></div>\n";
}

void chart(std::ostringstream& out, const std::vector<Use>& cxns) {
  std::vector<const Use*> used;
  for (const Use& u : cxns) {
    if (u.count && u.kind != "general") used.push_back(&u);
  }
  std::stable_sort(used.begin(), used.end(),
                   [](const Use* a, const Use* b) { return a->count > b->count; });
  const std::size_t top = used.empty() ? 1 : used.front()->count;
  out << "<h2 id=use>Construction use</h2>\n<p class=note>Occurrences of each construction in "
         "the best analysis of each sentence (bars scaled to the most used). General "
         "constructions, which count the uses of the constructions below them, are listed after "
         "the chart.</p>\n<div class=legend>";
  for (const char* k : {"phrasal", "lexical", "morph"})
    out << "<span><i class=" << k << "></i>" << k << "</span>";
  out << "</div>\n<table "
         "class=chart><tr><th>construction</th><th>uses</th><th>sentences</th><th></th></tr>\n";
  for (const Use* u : used) {
    out << "<tr><td class=name>" << esc(u->name) << "</td><td class=n>" << u->count
        << "</td><td class=n>" << u->sentences << "</td><td><div class=\"bar " << u->kind
        << "\" style=\"width:" << fmt(pct(u->count, top)) << "%\"></div></td></tr>\n";
  }
  out << "</table>\n";
}

void dead(std::ostringstream& out, const std::string& title, const std::vector<Use>& list,
          bool kind, bool folded) {
  std::vector<const Use*> unused;
  for (const Use& u : list) {
    if (!u.count) unused.push_back(&u);
  }
  if (folded) {
    out << "<details><summary>";
  } else {
    out << "<h3>";
  }
  out << esc(title) << " never used: " << unused.size() << (folded ? "</summary>\n" : "</h3>\n");
  if (unused.empty()) {
    out << "<p class=note>none</p>\n";
  } else {
    out << "<ul class=dead>";
    for (const Use* u : unused) {
      out << "<li>" << esc(u->name) << (kind ? " <span class=note>" + esc(u->kind) + "</span>" : "")
          << "</li>";
    }
    out << "</ul>\n";
  }
  if (folded) out << "</details>\n";
}

void used_table(std::ostringstream& out, const std::string& title, const std::vector<Use>& list,
                const char* only_kind = nullptr) {
  std::vector<const Use*> used;
  for (const Use& u : list) {
    if (u.count && (!only_kind || u.kind == only_kind)) used.push_back(&u);
  }
  std::stable_sort(used.begin(), used.end(),
                   [](const Use* a, const Use* b) { return a->count > b->count; });
  out << "<details><summary>" << esc(title) << " used: " << used.size()
      << "</summary>\n<table><tr><th>name</th>"
      << "<th>uses</th><th>sentences</th></tr>";
  for (const Use* u : used) {
    out << "<tr><td class=words>" << esc(u->name) << "</td><td class=n>" << u->count
        << "</td><td class=n>" << u->sentences << "</td></tr>";
  }
  out << "</table></details>\n";
}

void sentence_rows(std::ostringstream& out, const Report& r, bool only_uncovered) {
  out << "<table><tr><th>coverage</th><th>sentence</th><th>not covered</th><th>source</th></tr>\n";
  for (const Sentence& s : r.sentences) {
    if (only_uncovered && s.kind == "complete") continue;
    std::string missing;
    if (!s.unknown.empty()) missing += "unknown: " + join(s.unknown);
    if (!s.uncovered.empty())
      missing += (missing.empty() ? "" : "; ") + std::string("uncovered: ") + join(s.uncovered);
    if (!s.error.empty()) missing += (missing.empty() ? "" : "; ") + s.error;
    // Every word is known, yet no analysis covers any part of the sentence.
    if (missing.empty() && s.kind == "none") missing = "no analysis of any part";
    out << "<tr><td><span class=\"badge " << s.kind << "\">" << s.kind << "</span></td><td>"
        << esc(s.text) << "</td><td class=words>" << esc(missing) << "</td><td class=note>"
        << esc(s.source) << "</td></tr>\n";
  }
  out << "</table>\n";
}

// The sentences that are not covered completely first, where they are seen; every sentence
// at the end of the page, folded.
void uncovered_sentences(std::ostringstream& out, const Report& r) {
  std::size_t n = 0;
  for (const Sentence& s : r.sentences)
    n += s.kind != "complete";
  out << "<h2 id=uncovered>Sentences not covered completely: " << n << "</h2>\n";
  if (n == 0) {
    out << "<p class=note>Every sentence has a complete analysis.</p>\n";
    return;
  }
  out << "<p class=note>Partial: the best cover has several roots; the words no multi-word root "
         "covers are listed. None: no analysis at all.</p>\n";
  sentence_rows(out, r, true);
}

void all_sentences(std::ostringstream& out, const Report& r) {
  out << "<h2 id=sentences>All sentences</h2>\n<details><summary>" << r.sentences.size()
      << " sentences</summary>\n";
  sentence_rows(out, r, false);
  out << "</details>\n";
}

}  // namespace

std::string format_html(const Report& r) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>Coverage: "
      << esc(r.title) << "</title>\n<style>" << kStyle
      << "</style></head><body>\n<h1>Grammar coverage: " << esc(r.title)
      << "</h1>\n<p class=sub>table " << esc(r.table) << "</p>\n<div class=cards>\n";
  sentence_card(out, r);
  card(out, "constructions", counts(r.constructions));
  card(out, "schemas", counts(r.schemas));
  card(out, "tokens", counts(r.tokens));
  card(out, "word forms", counts(r.forms));
  out << "</div>\n<p class=nav>On this page: <a href=#uncovered>sentences not covered</a> · "
         "<a href=#dead>dead grammar</a> · <a href=#use>construction use</a> · "
         "<a href=#in-use>schemas, tokens and forms in use</a> · <a href=#sentences>all "
         "sentences</a></p>\n";
  uncovered_sentences(out, r);
  out << "<h2 id=dead>Dead grammar</h2>\n<p class=note>Entries of the table that no sentence's "
         "best analysis uses. A general construction or a parent schema counts as used when "
         "something below it is.</p>\n";
  dead(out, "Constructions", r.constructions, true, false);
  dead(out, "Schemas", r.schemas, false, false);
  dead(out, "Tokens", r.tokens, true, true);
  dead(out, "Word forms", r.forms, false, true);
  chart(out, r.constructions);
  used_table(out, "General constructions", r.constructions, "general");
  out << "<h2 id=in-use>Schemas, tokens and word forms in use</h2>\n";
  used_table(out, "Schemas", r.schemas);
  used_table(out, "Tokens", r.tokens);
  used_table(out, "Word forms", r.forms);
  all_sentences(out, r);
  out << "</body></html>\n";
  return out.str();
}

}  // namespace construe::coverage
