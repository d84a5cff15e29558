// Requests `ecg serve` refuses, each with the right 4xx and a JSON error, and the server
// going on serving afterwards: bad JSON, bodies and sentences over the bounds, unknown
// sessions, routes and languages, path traversal, bytes that are not HTTP.
#include "test_serve_support.hpp"

using namespace serve_test;

namespace {

// Bytes written on a raw connection and what comes back until the server closes it.
std::string raw_exchange(unsigned short port, const std::string& bytes) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket(io);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  boost::system::error_code ec;
  boost::asio::write(socket, boost::asio::buffer(bytes), ec);
  std::string got;
  char buf[4096];
  for (;;) {
    const std::size_t n = socket.read_some(boost::asio::buffer(buf), ec);
    got.append(buf, n);
    if (ec) break;
  }
  return got;
}

void check_error(const Reply& r, unsigned status) {
  INFO(r.body);
  CHECK(r.status == status);
  CHECK(r.content_type == "application/json");
  const json j = r.data();
  REQUIRE(j.is_object());
  CHECK(j.at("error").is_string());
  CHECK(j.at("status") == status);
}

}  // namespace

TEST_CASE("serve: malformed JSON and wrong shapes get 400", "[serve]") {
  Served s;
  check_error(http(s.port, "POST", "/api/analyze", "{\"sentence\": "), 400);
  check_error(http(s.port, "POST", "/api/analyze", "[1, 2]"), 400);
  check_error(http(s.port, "POST", "/api/analyze", "{\"sentence\": 3}"), 400);
  check_error(http(s.port, "POST", "/api/analyze", "{}"), 400);
  check_error(http(s.port, "POST", "/api/analyze", "{\"sentence\": \"\xff\xfe\"}"), 400);
  check_error(
      http(s.port, "POST", "/api/analyze", "sentence=hi", "application/x-www-form-urlencoded"),
      400);
  check_error(post(s.port, "/api/analyze", {{"sentence", "hi"}, {"lang", "fr"}}), 400);
  check_error(post(s.port, "/api/sessions", {{"lang", "en"}, {"seed", "x"}}), 400);
}

TEST_CASE("serve: bodies and sentences over the bounds get 413", "[serve]") {
  Served s;
  check_error(post(s.port, "/api/analyze", {{"sentence", std::string(5000, 'a')}}), 413);
  // A body over the limit is refused from its Content-Length, before it is read.
  const std::string head =
      "POST /api/analyze HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
      "Content-Length: 100000000\r\n\r\n{\"sentence\": \"";
  const std::string got = raw_exchange(s.port, head + std::string(1000, 'a'));
  CHECK(got.rfind("HTTP/1.1 413", 0) == 0);
  CHECK(got.find("\"error\"") != std::string::npos);
  // A sentence of more words than the analyzer takes is answered with its error.
  std::string many;
  for (int i = 0; i < 100; ++i)
    many += "box ";
  const Reply r = post(s.port, "/api/analyze", {{"sentence", many}});
  CHECK(r.status == 200);
  CHECK(r.data().at("ok") == false);
  CHECK(r.data().at("error").get<std::string>().find("words") != std::string::npos);
}

TEST_CASE("serve: unknown sessions, routes and methods get 404 or 405", "[serve]") {
  Served s;
  check_error(post(s.port, "/api/sessions/0123456789abcdef/say", {{"utterance", "hi"}}), 404);
  check_error(http(s.port, "GET", "/api/sessions/nope/world"), 404);
  check_error(http(s.port, "DELETE", "/api/sessions/nope"), 404);
  check_error(http(s.port, "GET", "/api/nothing"), 404);
  check_error(http(s.port, "GET", "/api/analyze"), 405);
  check_error(http(s.port, "PUT", "/api/sessions"), 405);
  check_error(http(s.port, "POST", "/"), 405);
}

TEST_CASE("serve: paths outside the page and the grammar are refused", "[serve]") {
  Served s;
  check_error(http(s.port, "GET", "/../../etc/passwd"), 400);
  check_error(http(s.port, "GET", "/%2e%2e/%2e%2e/etc/passwd"), 400);
  check_error(http(s.port, "GET", "/a%2fb"), 400);
  check_error(http(s.port, "GET", "/api/grammar/source?lang=en&file=/etc/passwd"), 403);
  check_error(http(s.port, "GET",
                   "/api/grammar/source?lang=en&file=" +
                       (source_dir() / "grammars" / ".." / "README.md").string()),
              403);
  check_error(http(s.port, "GET", "/api/grammar/source?lang=en"), 400);
}

TEST_CASE("serve: bytes that are not HTTP get 400 and the server goes on", "[serve]") {
  Served s;
  const std::string got = raw_exchange(s.port, "HELLO THERE\x01\x02\r\n\r\n");
  CHECK(got.rfind("HTTP/1.1 400", 0) == 0);
  const std::string big_head =
      "GET / HTTP/1.1\r\nHost: x\r\nX-Long: " + std::string(64 * 1024, 'a') + "\r\n\r\n";
  CHECK(raw_exchange(s.port, big_head).rfind("HTTP/1.1 431", 0) == 0);
  CHECK(http(s.port, "GET", "/api/status").status == 200);
}

TEST_CASE("serve: a connection that hangs half-way holds up no other request", "[serve]") {
  Served s;
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket stalled(io);
  stalled.connect({boost::asio::ip::make_address("127.0.0.1"), s.port});
  boost::asio::write(stalled,
                     boost::asio::buffer(std::string("POST /api/analyze HTTP/1.1\r\nHost: x\r\n")));
  const Reply r = post(s.port, "/api/analyze", {{"sentence", "Robot1, move to location 1 2!"}});
  CHECK(r.status == 200);
  CHECK(r.data().at("ok") == true);
}

TEST_CASE("ecg serve: a host that is not loopback needs --allow-remote", "[serve]") {
  const test_support::Ran r =
      test_support::run(test_support::binary("ecg"), {"serve", "--host", "0.0.0.0"});
  CHECK(r.status == 2);
  CHECK(r.err.find("--allow-remote") != std::string::npos);
  const test_support::Ran help =
      test_support::run(test_support::binary("ecg"), {"serve", "--help"});
  CHECK(help.status == 0);
  CHECK(help.out.find("--port") != std::string::npos);
}

TEST_CASE("ecg serve: an unknown task or a bad starting state stops it at once", "[serve]") {
  const test_support::Ran chess =
      test_support::run(test_support::binary("ecg"), {"serve", "--task", "chess", "--port", "0"});
  CHECK(chess.status == 2);
  CHECK(chess.err.find("unknown task 'chess'") != std::string::npos);
  const fs::path bad = fs::temp_directory_path() / "ecg-serve-bad-world.json";
  std::ofstream(bad) << "{\"objects\": 3}";
  const test_support::Ran world =
      test_support::run(test_support::binary("ecg"), {"serve", "-w", bad.string(), "--port", "0"});
  CHECK(world.status == 2);
  CHECK(world.err.find(bad.filename().string()) != std::string::npos);
  fs::remove(bad);
}
