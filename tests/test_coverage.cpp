// `ecg coverage` as a user runs it (docs/eval.md): on the ICSI compRobots grammar with
// its example sentences and on the project grammar with its corpus, as text and as
// self-contained HTML, checked against `ecg analyze` as the oracle of which constructions
// an analysis uses; and a headless Chromium screenshot of the HTML report.
#include "test_eval_support.hpp"

using namespace eval_test;

namespace {

// ---- running ecg analyze as the oracle of which constructions an analysis uses ------------

void constructions_of(const json& node, std::set<std::string>& out) {
  if (node.contains("cxn")) out.insert(node["cxn"].get<std::string>());
  if (node.contains("children")) {
    for (const json& c : node["children"])
      constructions_of(c, out);
  }
}

// The constructions in the best analysis (or best partial cover) of each sentence.
std::set<std::string> used_by_analyses(const std::string& table,
                                       const std::vector<std::string>& sentences,
                                       const TempDir& dir) {
  std::string text;
  for (const std::string& s : sentences)
    text += s + "\n";
  const std::string input = dir / "sentences.txt";
  write_file(input, text);
  const Ran r = ecg({"analyze", "-t", table, "--n", "1"}, dir, input);
  INFO(r.err);
  REQUIRE(r.status <= 1);
  std::set<std::string> used;
  std::size_t records = 0;
  for (const std::string& l : lines_of(r.out)) {
    const json j = json::parse(l);
    ++records;
    if (j.contains("tree")) constructions_of(j["tree"], used);
    if (j.contains("roots")) {
      for (const json& root : j["roots"])
        constructions_of(root, used);
    }
  }
  CHECK(records == sentences.size());
  return used;
}

// ---- the coverage report ------------------------------------------------------------------

struct TextCoverage {
  long used = -1, total = -1, general = -1, general_used = -1;
  long sentences = -1, complete = -1, partial = -1, none = -1;
  std::vector<std::string> dead;  // "never used" constructions
};

TextCoverage parse_text_coverage(const std::string& out) {
  TextCoverage c;
  static const std::regex sent(
      R"(^sentences: (\d+) \((\d+) complete, (\d+) partial, (\d+) none\)$)");
  static const std::regex head(R"(^constructions: (\d+) of (\d+) used .*$)");
  static const std::regex general(R"(^  \((\d+) of (\d+) general constructions .*$)");
  static const std::regex never(R"(^  never used \((\d+)\):$)");
  bool in_cxns = false, in_dead = false;
  for (const std::string& l : lines_of(out)) {
    std::smatch m;
    if (std::regex_match(l, m, sent)) {
      c.sentences = std::stol(m[1]);
      c.complete = std::stol(m[2]);
      c.partial = std::stol(m[3]);
      c.none = std::stol(m[4]);
    } else if (std::regex_match(l, m, head)) {
      c.used = std::stol(m[1]);
      c.total = std::stol(m[2]);
      in_cxns = true;
    } else if (in_cxns && std::regex_match(l, m, general)) {
      c.general_used = std::stol(m[1]);
      c.general = std::stol(m[2]);
    } else if (in_cxns && std::regex_match(l, m, never)) {
      in_dead = true;
    } else if (in_dead && l.rfind("    ", 0) == 0) {
      c.dead.push_back(l.substr(4, l.find("  (", 4) - 4));
    } else if (in_cxns && !l.empty() && l[0] != ' ') {
      in_cxns = in_dead = false;  // the next section (schemas)
    } else if (l.empty()) {
      in_dead = false;
    }
  }
  return c;
}

// The constructions listed under "Constructions never used" in the HTML report.
std::vector<std::string> html_dead_constructions(const std::string& html) {
  std::vector<std::string> out;
  const auto h = html.find("<h3>Constructions never used: ");
  if (h == std::string::npos) return out;
  const auto begin = html.find("<ul class=dead>", h), end = html.find("</ul>", h);
  if (begin == std::string::npos || end == std::string::npos || begin > end) return out;
  static const std::regex li(R"(<li>([^ <]+)[ <])");
  const std::string list = html.substr(begin, end - begin);
  for (auto it = std::sregex_iterator(list.begin(), list.end(), li); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1]);
  return out;
}

// Nothing the page would fetch: no scripts, style sheets, images, fonts or frames from
// elsewhere, no network address at all.
void check_self_contained(const std::string& html) {
  for (const char* banned :
       {"http://", "https://", "<script", "<link", "<img", "<iframe", "@import", "url(", "src="}) {
    INFO("the HTML report holds " << banned);
    CHECK(html.find(banned) == std::string::npos);
  }
  CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(html.find("</html>") != std::string::npos);
}

// The row of `name` in one of the HTML's use tables: {uses, sentences}.
std::optional<std::pair<long, long>> html_use_row(const std::string& html,
                                                  const std::string& name) {
  const std::regex row("<tr><td class=(?:words|name)>" + name +
                       "</td><td class=n>(\\d+)</td><td class=n>(\\d+)</td>");
  std::smatch m;
  if (!std::regex_search(html, m, row)) return std::nullopt;
  return std::make_pair(std::stol(m[1]), std::stol(m[2]));
}

// Checks the text report against `ecg analyze` of the same sentences, and the HTML report
// against the text one.
void check_coverage(const Ran& r, const std::string& html, const std::string& table,
                    const std::vector<std::string>& sentences, const std::string& known_dead,
                    const std::string& known_used, const TempDir& dir) {
  const TextCoverage c = parse_text_coverage(r.out);
  CHECK(c.sentences == static_cast<long>(sentences.size()));
  CHECK(c.complete + c.partial + c.none == c.sentences);
  REQUIRE(c.total > 0);
  REQUIRE(c.general >= 0);
  CHECK(c.used + static_cast<long>(c.dead.size()) == c.total);
  const std::set<std::string> dead(c.dead.begin(), c.dead.end());
  CHECK(dead.size() == c.dead.size());
  CHECK(dead.count(known_dead) == 1);
  CHECK(dead.count(known_used) == 0);
  // What the analyses use is not dead; what they do not use (and no general construction
  // counts for) is: the used ones are those plus the general ones used through a subtype.
  const std::set<std::string> used = used_by_analyses(table, sentences, dir);
  CHECK(used.count(known_used) == 1);
  CHECK(used.count(known_dead) == 0);
  for (const std::string& u : used) {
    INFO(u << " is in a best analysis but reported never used");
    CHECK(dead.count(u) == 0);
  }
  CHECK(static_cast<long>(used.size()) + c.general_used == c.used);
  // The HTML report: self-contained, its chart, and the same dead grammar.
  check_self_contained(html);
  CHECK(html.find("<table class=chart>") != std::string::npos);
  CHECK(html.find("<div class=\"bar ") != std::string::npos);
  CHECK(html.find("<h2 id=dead>Dead grammar</h2>") != std::string::npos);
  const std::vector<std::string> html_dead = html_dead_constructions(html);
  CHECK(std::set<std::string>(html_dead.begin(), html_dead.end()) == dead);
  const auto row = html_use_row(html, known_used);
  REQUIRE(row.has_value());
  CHECK(row->first >= row->second);
  CHECK(row->second >= 1);
}

// The grammar's EXAMPLE_SENTENCES block of a prefs file.
std::vector<std::string> example_sentences(const fs::path& prefs) {
  std::vector<std::string> out;
  bool in = false;
  for (const std::string& raw : lines_of(slurp(prefs))) {
    const std::string l = trim(raw);
    if (!in) {
      in = l.rfind("EXAMPLE_SENTENCES", 0) == 0;
      continue;
    }
    if (l == ";") break;
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

}  // namespace

TEST_CASE("ecg coverage: the compRobots grammar with its example sentences", "[coverage]") {
  const fs::path prefs = fs::path(CONSTRUE_SHARED_DIR) / "ecg-grammars/compRobots.prefs";
  if (!fs::exists(prefs)) {
    WARN("skipped: " << prefs.string()
                     << " is absent (../shared/ecg-grammars; set CONSTRUE_SHARED_DIR)");
    return;
  }
  TempDir dir("cov_icsi");
  const std::string table = dir / "compRobots.ecgt", html = dir / "coverage.html";
  const Ran built = run(binary("ecgc"), {"build", prefs.string(), "-o", table, "-w"}, dir);
  INFO(built.both());
  REQUIRE(built.status == 0);
  const std::vector<std::string> sentences = example_sentences(prefs);
  REQUIRE(sentences.size() >= 10);
  const Ran r = ecg({"coverage", "-t", table, "--examples", "--html", html}, dir);
  INFO(r.both());
  REQUIRE(r.status == 0);
  CHECK(r.out.find("HTML report: " + html) != std::string::npos);
  // No example says "himself"; every addressed command ("robot1, ...") is an
  // AddressedImperative.
  for (const std::string& s : sentences)
    REQUIRE(s.find("himself") == std::string::npos);
  check_coverage(r, slurp(html), table, sentences, "Himself", "AddressedImperative", dir);
  // Without sentences there is nothing to measure.
  CHECK(ecg({"coverage", "-t", table}, dir).status == 2);
}

TEST_CASE("ecg coverage: the English robot grammar with its corpus", "[coverage]") {
  TempDir dir("cov_en");
  const std::string html = dir / "coverage.html";
  const fs::path corpus = source("corpora/en-robot");
  const Ran r = ecg({"coverage", corpus.string(), "--html", html}, dir);
  INFO(r.both());
  REQUIRE(r.status == 0);
  const CorpusCounts want = count_corpus(corpus);
  const std::string page = slurp(html);
  // UnknownWord is the fallback for words the lexicon lacks: no analysis here needs it.
  // BetweenPhrase covers the three "between" items.
  check_coverage(r, page, (fs::path(CONSTRUE_BINARY_DIR) / "share/en-robot.ecgt").string(),
                 want.utterances, "UnknownWord", "BetweenPhrase", dir);
  const TextCoverage c = parse_text_coverage(r.out);
  // A general construction counts each sentence that uses something below it once: every
  // sentence with an analysis has a word in it.
  const auto word = html_use_row(page, "Word");
  REQUIRE(word.has_value());
  CHECK(word->second == c.complete + c.partial);
  // Schemas roll up the same way: Process is used through Motion and the others.
  CHECK(r.out.find("\n    Process\n") == std::string::npos);
  const auto process = html_use_row(page, "Process"), motion = html_use_row(page, "Motion");
  REQUIRE(process.has_value());
  REQUIRE(motion.has_value());
  CHECK(process->first > motion->first);
  CHECK(process->second >= motion->second);
  // The sentences that are not covered come first in the page, each with why.
  const auto uncovered = page.find("<h2 id=uncovered>"), dead = page.find("<h2 id=dead>");
  REQUIRE(uncovered != std::string::npos);
  REQUIRE(dead != std::string::npos);
  CHECK(uncovered < dead);
  CHECK(page.find("Sentences not covered completely: " + S(c.partial + c.none) + "</h2>") !=
        std::string::npos);
  CHECK(page.find("box the push!") < dead);
}

TEST_CASE("ecg coverage: the HTML report renders in headless Chromium", "[coverage][html]") {
  const fs::path chromium = "/usr/bin/chromium";
  if (!fs::exists(chromium)) {
    WARN("chromium not installed: skipped");
    return;
  }
  TempDir dir("cov_png");
  const std::string html = dir / "coverage.html", png = dir / "coverage.png";
  const Ran r = ecg({"coverage", source("corpora/en-robot").string(), "--html", html}, dir);
  INFO(r.both());
  REQUIRE(r.status == 0);
  const Ran shot = run("/usr/bin/timeout",
                       {"120", chromium.string(), "--headless", "--no-sandbox", "--disable-gpu",
                        "--user-data-dir=" + (dir / "profile"), "--screenshot=" + png,
                        "--window-size=1200,1600", "file://" + html},
                       dir);
  INFO(shot.both());
  CHECK(shot.status == 0);
  REQUIRE(fs::exists(png));
  const std::string bytes = slurp(png);
  REQUIRE(bytes.size() > 24);
  CHECK(bytes.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: width and height, big-endian, at bytes 16..23.
  auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 3]));
  };
  CHECK(bytes.substr(12, 4) == "IHDR");
  CHECK(be32(16) == 1200);
  CHECK(be32(20) == 1600);
  CHECK(bytes.size() > 50 * 1024);  // a page of text, tables and bars, not a blank one
}
