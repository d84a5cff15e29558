// `ecgc lsp` as a process over stdio, with scripted sessions on the English robot grammar
// and on the ICSI compRobots grammar (skipped without ../shared): initialize, didOpen,
// didChange with a defect, diagnostics published, definition, references, hover,
// completion, symbols, code actions, shutdown and exit.
#include <catch2/catch.hpp>
#include <functional>

#include "test_lsp_support.hpp"

using namespace lsp_test;

namespace {

const fs::path kNominal = kSource / "grammars/en-general/nominal.grm";
const fs::path kMeaning = kSource / "grammars/general/general-meaning.grm";

bool has_label(const json& items, const std::string& label) {
  for (const json& i : items) {
    if (i["label"] == label) return true;
  }
  return false;
}

int line_of(const std::string& text, const std::string& needle) {
  return static_cast<int>(position_of(text, needle, needle)["line"]);
}

}  // namespace

TEST_CASE("lsp: a session on the robot grammar", "[lsp]") {
  const std::string text = slurp(kNominal);
  const std::string uri = uri_of(kNominal);
  REQUIRE(text.find("subcase of Kernel, GeneralTypeCxn") != std::string::npos);
  Script s;
  int init = s.initialize();
  s.open(uri, text);
  // `Kernel` in CountNounType's `subcase of Kernel`.
  int parent_def = s.at("textDocument/definition", uri,
                        position_of(text, "construction CountNounType", "Kernel", 2));
  // `category` in `self.m.category`: the meaning pole's type (Referent), then its role.
  json category = position_of(text, "construction CountNounType", "category", 3);
  int role_def = s.at("textDocument/definition", uri, category);
  int role_refs =
      s.at("textDocument/references", uri, category, {{"context", {{"includeDeclaration", true}}}});
  int role_hover = s.at("textDocument/hover", uri, category);
  int type_hover = s.at("textDocument/hover", uri,
                        position_of(text, "construction CountNounType", "CountNounType", 1));
  // A constituent: `head` in ColorKernel's `self.features <--> head.features`.
  int constituent_def = s.at("textDocument/definition", uri,
                             position_of(text, "self.features <--> head.features", "head", 1));
  int roles = s.at("textDocument/completion", uri,
                   position_of(text, "construction CountNounType", "category"));
  int symbols = s.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}});
  int workspace = s.request("workspace/symbol", {{"query", "referent"}});
  // A misspelt parent: diagnosed, with a quick fix.
  std::string bad = text;
  bad.replace(bad.find("subcase of Kernel, GeneralTypeCxn"), 17, "subcase of Kernal");
  s.change(uri, 2, bad);
  json bad_at = position_of(bad, "construction CountNounType", "Kernal");
  json bad_range = {
      {"start", bad_at},
      {"end", {{"line", bad_at["line"]}, {"character", int(bad_at["character"]) + 6}}}};
  int fix = s.request(
      "textDocument/codeAction",
      {{"textDocument", {{"uri", uri}}},
       {"range", bad_range},
       {"context",
        {{"diagnostics", json::array({json{{"range", bad_range},
                                           {"code", "undefined-type"},
                                           {"message", "parent 'Kernal' is not defined"}}})}}}});
  // Type names after `subcase of`.
  std::string typing = bad + "\nconstruction Typing\n  subcase of Ker";
  s.change(uri, 3, typing);
  int subcase = s.at("textDocument/completion", uri,
                     {{"line", line_of(typing, "  subcase of Ker") + 0}, {"character", 16}});
  // Check ids in a suppression comment.
  std::string comment = text + "\n// ecgc-ignore: unused-";
  s.change(uri, 4, comment);
  int ids = s.at("textDocument/completion", uri,
                 {{"line", line_of(comment, "// ecgc-ignore: unused-")}, {"character", 23}});
  Transcript t = run_session(s.finish());

  REQUIRE_FALSE(t.run.timed_out);
  CHECK(t.run.status == 0);
  CHECK(t.result(init)["capabilities"]["definitionProvider"] == true);
  CHECK(t.result(parent_def)["uri"] == uri);
  CHECK(t.result(parent_def)["range"]["start"]["line"] ==
        line_of(text, "general construction Kernel"));
  CHECK(t.result(role_def)["uri"] == uri_of(kMeaning));
  CHECK(t.result(role_def)["range"]["start"]["line"] ==
        line_of(slurp(kMeaning), "    category: @entity"));
  json refs = t.result(role_refs);
  REQUIRE(refs.is_array());
  CHECK(refs.size() > 5);  // every self.m.category of the grammar, and the token lines
  bool in_tokens = false;
  for (const json& r : refs)
    in_tokens = in_tokens || r["uri"] == uri_of(kSource / "tokens/en-robot.tokens");
  CHECK(in_tokens);
  std::string hover_text = t.result(role_hover)["contents"]["value"];
  CHECK(hover_text.find("`category`: @entity") != std::string::npos);
  CHECK(hover_text.find("schema `Referent`") != std::string::npos);
  std::string type_text = t.result(type_hover)["contents"]["value"];
  CHECK(type_text.find("**construction** `CountNounType`") != std::string::npos);
  CHECK(type_text.find("subcase of Kernel, GeneralTypeCxn") != std::string::npos);
  CHECK(type_text.find("meaning: Referent") != std::string::npos);
  CHECK(t.result(constituent_def)["range"]["start"] ==
        position_of(text, "construction ColorKernel", "head: Kernel"));
  CHECK(has_label(t.result(roles), "category"));
  CHECK(has_label(t.result(roles), "givenness"));
  json outline = t.result(symbols);
  REQUIRE(outline.is_array());
  CHECK(outline.size() > 10);
  CHECK(outline[0]["name"] == "Kernel");
  bool referent = false;
  for (const json& w : t.result(workspace))
    referent = referent || w["name"] == "Referent";
  CHECK(referent);

  std::vector<json> published = t.diagnostics(uri);
  REQUIRE(published.size() >= 2);
  CHECK(published.front().empty());  // the grammar as it is has no diagnostics
  bool undefined = false;
  for (const json& d : published[1]) {
    undefined = undefined || (d["code"] == "undefined-type" && d["range"]["start"] == bad_at &&
                              d["severity"] == 1);
  }
  CHECK(undefined);
  json actions = t.result(fix);
  REQUIRE(actions.size() == 1);
  CHECK(actions[0]["title"] == "Change 'Kernal' to 'Kernel'");
  CHECK(actions[0]["edit"]["changes"][uri][0]["newText"] == "Kernel");
  CHECK(has_label(t.result(subcase), "Kernel"));
  CHECK_FALSE(has_label(t.result(subcase), "Referent"));  // a schema: not a construction's parent
  CHECK(has_label(t.result(ids), "unused-construction"));
  CHECK(t.logged("nominal.grm: parsed in"));
}

namespace {

// The codes published last for `uri` in a session on `a.grm`, started with `configure`.
std::vector<json> last_diagnostics(const fs::path& file,
                                   const std::function<void(Script&)>& configure) {
  Script s;
  configure(s);
  s.open(uri_of(file), slurp(file));
  Transcript t = run_session(s.finish());
  REQUIRE_FALSE(t.run.timed_out);
  std::vector<json> published = t.diagnostics(uri_of(file));
  REQUIRE_FALSE(published.empty());
  return {published.back().begin(), published.back().end()};
}

bool has_code(const std::vector<json>& diags, const std::string& code) {
  return std::any_of(diags.begin(), diags.end(), [&](const json& d) { return d["code"] == code; });
}

}  // namespace

TEST_CASE(
    "lsp: the project named by the client wins over the nearest; notes become related "
    "information",
    "[lsp]") {
  fs::path dir = fs::temp_directory_path() / ("construe-lsp-" + std::to_string(getpid()));
  fs::create_directories(dir / "g");
  fs::path grm = dir / "g/a.grm";
  std::ofstream(grm) << "package p\nschema Thing\n  roles\n    x\nschema Thing\n";
  // The nearest prefs selects a package no file defines; the other one selects p.
  std::ofstream(dir / "g/near.prefs") << "PACKAGE_NAME ::==\n  q\n;\nIMPORT_PATHS ::==\n  .\n;\n"
                                         "TABLE_PATH = ../t.morph\n";
  std::ofstream(dir / "other.prefs") << "PACKAGE_NAME ::==\n  p\n;\nIMPORT_PATHS ::==\n  g\n;\n"
                                        "TABLE_PATH = t.morph\n";
  std::ofstream(dir / "t.morph") << "Constructional\nMeaning\n";
  std::string other = (dir / "other.prefs").string();
  std::vector<json> nearest = last_diagnostics(grm, [](Script& s) { s.initialize(); });
  std::vector<json> by_options = last_diagnostics(grm, [&](Script& s) {
    s.initialize({{"prefs", other}});
  });
  std::vector<json> by_settings = last_diagnostics(grm, [&](Script& s) {
    s.initialize();
    s.notify("workspace/didChangeConfiguration", {{"settings", {{"ecg", {{"prefs", other}}}}}});
  });
  fs::remove_all(dir);
  // With near.prefs package p is not selected, so its duplicate is not reported.
  CHECK_FALSE(has_code(nearest, "duplicate-definition"));
  for (const std::vector<json>* diags : {&by_options, &by_settings}) {
    const json* duplicate = nullptr;
    for (const json& d : *diags) {
      if (d["code"] == "duplicate-definition") duplicate = &d;
    }
    REQUIRE(duplicate);
    REQUIRE((*duplicate)["relatedInformation"].size() == 1);
    CHECK((*duplicate)["relatedInformation"][0]["location"]["uri"] == uri_of(grm));
    CHECK((*duplicate)["relatedInformation"][0]["location"]["range"]["start"]["line"] == 1);
  }
}

TEST_CASE("lsp: a session on the ICSI compRobots grammar", "[lsp][icsi]") {
  if (!fs::exists(kCompRobots)) {
    WARN("skipped: " << kCompRobots.string() << " is absent");
    return;
  }
  const fs::path grammars = kCompRobots.parent_path();
  fs::path file;
  for (const auto& e : fs::recursive_directory_iterator(grammars / "compRobots")) {
    if (e.path().extension() == ".grm" && slurp(e.path()).find("self.m.") != std::string::npos) {
      file = e.path();
      break;
    }
  }
  REQUIRE_FALSE(file.empty());
  const std::string text = slurp(file);
  const std::string uri = uri_of(file);
  Script s;
  s.initialize();  // the nearest prefs including the file: compRobots.prefs
  s.open(uri, text);
  json chain = position_of(text, "self.m.", "self.m.", 7);
  int def = s.at("textDocument/definition", uri, chain);
  int hov = s.at("textDocument/hover", uri, chain);
  int done = s.at("textDocument/completion", uri, position_of(text, "self.m.", "self.m.", 7));
  s.change(uri, 2, text + "\nschema Broken\n  subcase of NoSuchSchema\n");
  int symbols = s.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}});
  Transcript t = run_session(s.finish(), 120);
  REQUIRE_FALSE(t.run.timed_out);
  CHECK(t.run.status == 0);
  CHECK(t.logged("compRobots.prefs"));
  CHECK(t.result(def).contains("uri"));
  CHECK(t.result(hov).contains("contents"));
  CHECK(t.result(done).size() > 0);
  CHECK(t.result(symbols).size() > 0);
  std::vector<json> published = t.diagnostics(uri);
  REQUIRE_FALSE(published.empty());
  bool undefined = false;
  for (const json& d : published.back())
    undefined = undefined || d["code"] == "undefined-type";
  CHECK(undefined);
  for (const std::string& l : t.logs()) {
    if (l.find(file.filename().string() + ": parsed in") != std::string::npos) {
      std::cout << "compRobots, after a change: " << l << '\n';
    }
  }
}

TEST_CASE("lsp: the lexicon on hover, completion after ':' and 'evokes', save, a package fix",
          "[lsp]") {
  const fs::path tokens = kSource / "tokens/en-robot.tokens";
  const std::string token_text = slurp(tokens);
  const std::string token_uri = uri_of(tokens);
  const std::string text = slurp(kNominal);
  const std::string uri = uri_of(kNominal);
  Script s;
  s.initialize();
  s.open(token_uri, token_text);
  int word = s.at("textDocument/hover", token_uri, position_of(token_text, "box ::", "box", 1));
  int parent =
      s.at("textDocument/completion", token_uri, position_of(token_text, "box ::", ":: ", 3));
  s.open(uri, text);
  std::string typing = text +
                       "\nconstruction Typing\n  constructional\n    constituents\n      x: Colo\n"
                       "  meaning\n    evokes Refe";
  s.change(uri, 2, typing);
  int constituent =
      s.at("textDocument/completion", uri, position_of(typing, "      x: Colo", "Colo", 4));
  int evoked =
      s.at("textDocument/completion", uri, position_of(typing, "    evokes Refe", "Refe", 4));
  s.notify("textDocument/didSave", {{"textDocument", {{"uri", uri}}}});
  std::string no_package = text.substr(text.find("\nimport general-meaning") + 1);
  s.change(uri, 3, no_package);
  json start = {{"line", 0}, {"character", 0}};
  int fix = s.request(
      "textDocument/codeAction",
      {{"textDocument", {{"uri", uri}}},
       {"range", {{"start", start}, {"end", start}}},
       {"context",
        {{"diagnostics",
          json::array({json{{"range", {{"start", start}, {"end", start}}},
                            {"code", "file-without-package"},
                            {"message",
                             "this file has no 'package' statement before its first "
                             "definition, so its definitions get the package in force "
                             "from the previous file ('en-base'); declare a package"}}})}}}});
  Transcript t = run_session(s.finish());
  REQUIRE_FALSE(t.run.timed_out);
  std::string lexicon = t.result(word)["contents"]["value"];
  CHECK(lexicon.find("**lexicon** `box`") != std::string::npos);
  CHECK(lexicon.find("token `box` :: CountNounType :: m.category <-- @box") != std::string::npos);
  CHECK(lexicon.find("form `boxes`: box Plural") != std::string::npos);
  CHECK(has_label(t.result(parent), "CountNounType"));
  CHECK(has_label(t.result(constituent), "ColorAdjType"));
  CHECK_FALSE(has_label(t.result(constituent), "Referent"));
  CHECK(has_label(t.result(evoked), "Referent"));
  CHECK_FALSE(has_label(t.result(evoked), "ColorAdjType"));
  // The change, the save and the last change each publish the document's diagnostics.
  std::vector<json> published = t.diagnostics(uri);
  CHECK(published.size() >= 4);
  bool without_package = false;
  for (const json& d : published.back())
    without_package = without_package || d["code"] == "file-without-package";
  CHECK(without_package);
  json actions = t.result(fix);
  REQUIRE(actions.size() == 1);
  CHECK(actions[0]["edit"]["changes"][uri][0]["newText"] == "package en-base\n");
}
