// What the `ecg serve` tests share: a workbench and its HTTP server started in the test on
// 127.0.0.1 and a free port, a real HTTP client (Boost.Beast) to talk to it, and a copy of
// the English robot grammar in a temporary folder for the tests that edit grammar files.
#pragma once

#include <unistd.h>

// Before Boost.Asio: 1.74's awaitable.hpp uses std::exchange without including <utility>.
#include <utility>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "construe/robot/robot_app.hpp"
#include "construe/serve/http.hpp"
#include "construe/serve/workbench.hpp"
#include "construe/world/world_file.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace serve_test {

namespace fs = std::filesystem;
namespace serve = construe::serve;
using nlohmann::json;

inline fs::path source_dir() {
  return CONSTRUE_SOURCE_DIR;
}
inline fs::path binary_dir() {
  return CONSTRUE_BINARY_DIR;
}

struct TempFolder {
  fs::path path;
  explicit TempFolder(const std::string& what) {
    path =
        fs::temp_directory_path() / ("ecg_serve_test_" + std::to_string(::getpid()) + "_" + what);
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
};

using test_support::slurp;

// The English grammar with the packages it imports and its tokens, laid out as in the
// repository (grammars/, tokens/) under `dir`; returns the prefs.
inline fs::path copy_english_grammar(const fs::path& dir) {
  fs::create_directories(dir);
  fs::copy(source_dir() / "grammars", dir / "grammars", fs::copy_options::recursive);
  fs::copy(source_dir() / "tokens", dir / "tokens", fs::copy_options::recursive);
  return dir / "grammars" / "en-robot" / "en-robot.prefs";
}

struct Reply {
  unsigned status = 0;
  std::string content_type, body;
  json data() const { return json::parse(body, nullptr, false); }
};

// One request on a new connection.
inline Reply http(unsigned short port, const std::string& method, const std::string& target,
                  const std::string& body = "", const std::string& type = "application/json") {
  namespace beast = boost::beast;
  namespace bhttp = beast::http;
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket(io);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  bhttp::request<bhttp::string_body> req{bhttp::string_to_verb(method), target, 11};
  req.set(bhttp::field::host, "127.0.0.1");
  if (!body.empty()) req.set(bhttp::field::content_type, type);
  req.body() = body;
  req.prepare_payload();
  bhttp::write(socket, req);
  beast::flat_buffer buffer;
  bhttp::response_parser<bhttp::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  bhttp::read(socket, buffer, parser);
  const auto& res = parser.get();
  return {res.result_int(), std::string(res[bhttp::field::content_type]), res.body()};
}

inline Reply post(unsigned short port, const std::string& target, const json& body) {
  return http(port, "POST", target, body.dump());
}

inline construe::world::WorldSpec default_world() {
  auto w = construe::world::load_world(source_dir() / "corpora" / "worlds" / "default.json");
  REQUIRE(w);
  return w.value();
}

// A workbench on the tables the build made (fast: nothing is compiled), or on the grammars
// given, and its server on a free loopback port.
struct Served {
  std::unique_ptr<serve::Workbench> bench;
  std::unique_ptr<serve::HttpServer> server;
  unsigned short port = 0;

  explicit Served(std::vector<serve::GrammarSpec> grammars = {}, const fs::path& work = {},
                  std::optional<serve::TaskSpec> task = std::nullopt) {
    serve::WorkbenchConfig config;
    if (grammars.empty()) {
      for (const char* lang : {"en", "es"}) {
        config.grammars.push_back({lang,
                                   {},
                                   binary_dir() / "share" / (std::string(lang) + "-robot.ecgt"),
                                   source_dir() / "corpora" / (std::string(lang) + "-robot")});
      }
    } else {
      config.grammars = std::move(grammars);
    }
    config.ecgc = binary_dir() / "bin" / "ecgc";
    config.work_dir = work.empty() ? fs::temp_directory_path() : work;
    config.assets = binary_dir() / "share" / "serve";
    config.world = default_world();
    // The robot's sessions start in its seed scene, or in the world a request brings.
    config.task = {"robot",
                   [world = config.world](const nlohmann::json& state, std::uint64_t seed)
                       -> construe::Result<construe::app::Factory, construe::Error> {
                     if (state.is_null()) return construe::robot::factory(world, seed);
                     return construe::robot::factory_of_json(state, "world", seed);
                   }};
    if (task) config.task = std::move(*task);
    config.corpus_jobs = 2;
    auto b = serve::Workbench::open(config);
    if (!b) FAIL(b.error().message);
    bench = std::move(b).value();
    auto s = serve::HttpServer::start(
        {}, [w = bench.get()](const serve::Request& r) { return w->handle(r); });
    if (!s) FAIL(s.error().message);
    server = std::move(s).value();
    port = server->port();
  }
  ~Served() {
    if (server) server->stop();
  }
};

}  // namespace serve_test
