// `ecgc lsp` given what a broken or hostile client sends: malformed JSON-RPC, a
// Content-Length that lies, an oversized message or document, a file outside any project.
// Each gets an error response or a log message; the server never crashes or hangs, and
// answers the requests that follow.
#include <catch2/catch.hpp>

#include "test_lsp_support.hpp"

using namespace lsp_test;

namespace {

const json* error_of(const Transcript& t, int id) {
  const json* r = t.response(id);
  return r && r->contains("error") ? &(*r)["error"] : nullptr;
}

bool has_null_id_error(const Transcript& t, int code) {
  for (const json& m : t.all) {
    if (m.contains("error") && m["id"].is_null() && m["error"]["code"] == code) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("lsp hostile: malformed JSON-RPC gets error responses and the session goes on",
          "[lsp][hostile]") {
  Script s;
  int early = s.request("textDocument/hover", json::object());  // before initialize
  s.initialize();
  s.raw("Content-Length: 9\r\n\r\n{not json");
  s.raw(frame(json::array({1, 2})));                                 // not a request object
  s.raw(frame({{"jsonrpc", "2.0"}, {"id", 1.5}, {"method", "x"}}));  // a fractional id
  int unknown = s.request("textDocument/noSuchThing", json::object());
  int bad_params = s.request("textDocument/definition", {{"textDocument", 3}});
  int negative =
      s.request("textDocument/hover", {{"textDocument", {{"uri", "file:///nowhere.grm"}}},
                                       {"position", {{"line", -1}, {"character", 0}}}});
  int later = s.request("workspace/symbol", {{"query", ""}});
  s.request("shutdown", nullptr);
  int after_shutdown = s.request("workspace/symbol", {{"query", ""}});
  Transcript t = run_session(s.finish());
  REQUIRE_FALSE(t.run.timed_out);
  CHECK(t.run.status == 0);
  REQUIRE(error_of(t, early));
  CHECK((*error_of(t, early))["code"] == -32002);
  CHECK(has_null_id_error(t, -32700));
  CHECK(has_null_id_error(t, -32600));
  CHECK(t.response(77) == nullptr);
  REQUIRE(error_of(t, unknown));
  CHECK((*error_of(t, unknown))["code"] == -32601);
  REQUIRE(error_of(t, bad_params));
  CHECK((*error_of(t, bad_params))["code"] == -32602);
  REQUIRE(t.response(negative));
  CHECK(t.result(negative).is_null());
  CHECK(t.result(later).is_array());
  REQUIRE(error_of(t, after_shutdown));
  CHECK((*error_of(t, after_shutdown))["code"] == -32600);
}

TEST_CASE("lsp hostile: a Content-Length that lies", "[lsp][hostile]") {
  SECTION("shorter than the body: the rest is skipped up to the next header") {
    Script s;
    s.initialize();
    std::string body = json({{"jsonrpc", "2.0"}, {"id", 50}, {"method", "shutdown"}}).dump();
    s.raw("Content-Length: 10\r\n\r\n" + body);
    int after = s.request("workspace/symbol", {{"query", "x"}});
    Transcript t = run_session(s.finish());
    REQUIRE_FALSE(t.run.timed_out);
    CHECK(has_null_id_error(t, -32700));
    CHECK(t.result(after).is_array());
    CHECK(t.run.status == 0);
  }
  SECTION("longer than the input: the input ends inside the message") {
    Script s;
    s.initialize();
    s.raw("Content-Length: 100000\r\n\r\n{\"jsonrpc\":\"2.0\"}");
    Transcript t = run_session(s.input());
    REQUIRE_FALSE(t.run.timed_out);
    CHECK(t.run.status == 1);  // no exit notification: the protocol's status for that
    CHECK(t.run.err.find("the stream ended inside a message") != std::string::npos);
  }
  SECTION("an announced size over the limit is read past, not kept") {
    Script s;
    s.initialize();
    s.raw("Content-Length: 30000000\r\n\r\n" + std::string(30000000, ' '));
    s.raw("Garbage line\r\nContent-Type: x\r\n");
    int after = s.request("workspace/symbol", {{"query", "x"}});
    Transcript t = run_session(s.finish());
    REQUIRE_FALSE(t.run.timed_out);
    CHECK(t.logged("over the limit"));
    CHECK(t.result(after).is_array());
  }
  SECTION("no header at all, then the end of the input") {
    Transcript t = run_session("just some bytes\n\n\nand more");
    REQUIRE_FALSE(t.run.timed_out);
    CHECK(t.run.status == 1);
    CHECK(t.all.empty());
  }
}

TEST_CASE("lsp hostile: a 10 MB document is refused with a log message", "[lsp][hostile]") {
  fs::path nominal = kSource / "grammars/en-general/nominal.grm";
  std::string uri = uri_of(nominal);
  Script s;
  s.initialize();
  std::string huge(10u << 20, 'a');
  s.open(uri, huge);
  int hov = s.at("textDocument/hover", uri, {{"line", 0}, {"character", 0}});
  Transcript t = run_session(s.finish());
  REQUIRE_FALSE(t.run.timed_out);
  CHECK(t.run.status == 0);
  CHECK(t.logged("is not analysed"));
  CHECK(t.response(hov));
  // The disk version was analysed, not the huge text.
  CHECK(t.diagnostics(uri).empty());
}

TEST_CASE("lsp hostile: files outside any project", "[lsp][hostile]") {
  fs::path dir = fs::temp_directory_path() / ("construe-lsp-out-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "lone.grm") << "schema A\n  subcase of B\n";
  std::ofstream(dir / "notes.txt") << "hello";
  Script s;
  s.initialize();
  std::string grm = uri_of(dir / "lone.grm");
  std::string txt = uri_of(dir / "notes.txt");
  s.open(grm, slurp(dir / "lone.grm"));
  s.open(txt, "hello");
  s.open("untitled:Untitled-1", "schema X");
  int hov = s.at("textDocument/hover", txt, {{"line", 0}, {"character", 1}});
  Transcript t = run_session(s.finish());
  fs::remove_all(dir);
  REQUIRE_FALSE(t.run.timed_out);
  CHECK(t.run.status == 0);
  CHECK(t.logged("it is checked on its own"));
  CHECK(t.logged("it is not checked"));
  CHECK(t.logged("not a local file: untitled:Untitled-1"));
  std::vector<json> published = t.diagnostics(grm);
  REQUIRE(published.size() == 1);
  std::vector<std::string> codes;
  for (const json& d : published[0])
    codes.push_back(d["code"]);
  CHECK(codes == std::vector<std::string>{"file-without-package", "undefined-type"});
  CHECK(t.result(hov).is_null());
}
