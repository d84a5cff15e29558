// The plain-text coverage report.
#include <algorithm>
#include <iomanip>
#include <sstream>

#include "construe/coverage/coverage.hpp"

namespace construe::coverage {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v)
    out += (out.empty() ? "" : " ") + s;
  return out;
}

std::string percent(const Counts& c) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1)
    << (c.total ? 100.0 * static_cast<double>(c.used) / static_cast<double>(c.total) : 0.0) << '%';
  return s.str();
}

void sentences(std::ostringstream& out, const Report& r) {
  std::size_t complete = 0, partial = 0, none = 0;
  for (const Sentence& s : r.sentences) {
    complete += s.kind == "complete";
    partial += s.kind == "partial";
    none += s.kind == "none";
  }
  out << "sentences: " << r.sentences.size() << " (" << complete << " complete, " << partial
      << " partial, " << none << " none)\n";
  for (const Sentence& s : r.sentences) {
    out << "  " << std::left << std::setw(9) << s.kind << s.text;
    if (!s.uncovered.empty()) out << "   [uncovered: " << join(s.uncovered) << ']';
    if (!s.unknown.empty()) out << "   [unknown: " << join(s.unknown) << ']';
    if (!s.error.empty()) out << "   [" << s.error << ']';
    out << "   (" << s.source << ")\n";
  }
}

// The used entries, most used first (at most `top`), then every unused one (or the first
// `unused_limit` of them).
void uses(std::ostringstream& out, const std::string& title, const std::vector<Use>& list,
          std::size_t top, std::size_t unused_limit, bool show_kind) {
  const Counts c = counts(list);
  out << '\n' << title << ": " << c.used << " of " << c.total << " used (" << percent(c) << ")\n";
  std::vector<const Use*> used, unused;
  std::size_t general = 0, general_used = 0;
  for (const Use& u : list) {
    // General constructions count their subtypes' uses; listing them among the most used
    // would crowd out the constructions that actually matched words.
    if (u.kind == "general") {
      ++general;
      general_used += u.count > 0;
      if (u.count) continue;
    }
    (u.count ? used : unused).push_back(&u);
  }
  if (general) {
    out << "  (" << general_used << " of " << general
        << " general constructions are used through a subtype; the list is of the others)\n";
  }
  std::stable_sort(used.begin(), used.end(),
                   [](const Use* a, const Use* b) { return a->count > b->count; });
  for (std::size_t i = 0; i < used.size() && i < top; ++i) {
    out << "  " << std::right << std::setw(6) << used[i]->count << "  " << std::left
        << used[i]->name;
    if (show_kind) out << "  (" << used[i]->kind << ')';
    out << '\n';
  }
  if (used.size() > top) out << "  ... and " << used.size() - top << " more\n";
  out << "  never used (" << unused.size() << "):";
  std::size_t shown = 0;
  for (const Use* u : unused) {
    if (shown++ == unused_limit) {
      out << "\n    ... and " << unused.size() - unused_limit << " more (--all lists them)";
      break;
    }
    out << "\n    " << u->name;
    if (show_kind) out << "  (" << u->kind << ')';
  }
  out << '\n';
}

}  // namespace

std::string format_text(const Report& r, bool all) {
  std::ostringstream out;
  out << "coverage of " << r.title << " with " << r.table << "\n\n";
  sentences(out, r);
  const std::size_t many = static_cast<std::size_t>(-1);
  uses(out, "constructions", r.constructions, 30, many, true);
  uses(out, "schemas", r.schemas, 20, many, false);
  uses(out, "tokens", r.tokens, 20, all ? many : 60, true);
  uses(out, "word forms", r.forms, 20, all ? many : 60, false);
  return out.str();
}

}  // namespace construe::coverage
