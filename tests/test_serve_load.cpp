// Load on `ecg serve`: 20 sessions at once, each on its own keep-alive connection, saying
// the seed dialog's English sentences over and over for 30 s (CONSTRUE_SERVE_LOAD_SECONDS
// changes it) against 127.0.0.1. Every request must be answered with a turn's record; the
// latencies of the turns are printed (p50, p99, max) with the number of turns.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "test_serve_support.hpp"

using namespace serve_test;

namespace {

namespace bhttp = boost::beast::http;

std::vector<std::string> seed_sentences() {
  std::vector<std::string> out;
  std::istringstream in(slurp(source_dir() / "corpora" / "demo" / "seed-dialog.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(":lang", 0) == 0) break;  // the English half
    if (line.empty() || line[0] == '#' || line[0] == ':') continue;
    out.push_back(line);
  }
  return out;
}

// One client: a connection kept open, requests one after the other.
struct Client {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket{io};
  boost::beast::flat_buffer buffer;
  explicit Client(unsigned short port) {
    socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  }
  std::pair<unsigned, std::string> request(bhttp::verb verb, const std::string& target,
                                           const std::string& body) {
    bhttp::request<bhttp::string_body> req{verb, target, 11};
    req.set(bhttp::field::host, "127.0.0.1");
    req.set(bhttp::field::content_type, "application/json");
    req.keep_alive(true);
    req.body() = body;
    req.prepare_payload();
    bhttp::write(socket, req);
    bhttp::response<bhttp::string_body> res;
    bhttp::read(socket, buffer, res);
    return {res.result_int(), res.body()};
  }
};

double percentile(std::vector<double>& v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

TEST_CASE("serve: 20 concurrent sessions for 30 s, no error, latencies reported", "[serve][load]") {
  const char* env = std::getenv("CONSTRUE_SERVE_LOAD_SECONDS");
  const double seconds = env ? std::atof(env) : 30.0;
  constexpr int kSessions = 20;
  const std::vector<std::string> sentences = seed_sentences();
  REQUIRE(sentences.size() > 10);
  Served s;
  std::mutex mutex;
  std::vector<double> latencies;
  std::vector<std::string> errors;
  std::atomic<int> ready{0};
  const auto stop_at = std::chrono::steady_clock::now() +
                       std::chrono::milliseconds(static_cast<int>(seconds * 1000));
  auto client = [&](int n) {
    std::vector<double> mine;
    std::vector<std::string> bad;
    try {
      Client c(s.port);
      auto [status, body] =
          c.request(bhttp::verb::post, "/api/sessions", json{{"lang", "en"}, {"seed", n}}.dump());
      if (status != 201) throw std::runtime_error("create: " + body);
      const std::string id = json::parse(body).at("id");
      ++ready;
      for (std::size_t i = static_cast<std::size_t>(n); std::chrono::steady_clock::now() < stop_at;
           ++i) {
        const std::string& u = sentences[i % sentences.size()];
        const auto t0 = std::chrono::steady_clock::now();
        auto [st, reply] = c.request(bhttp::verb::post, "/api/sessions/" + id + "/say",
                                     json{{"utterance", u}}.dump());
        mine.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        const json r = json::parse(reply, nullptr, false);
        // "status": "error" is a reply too (the seed dialog has a word the grammar lacks).
        if (st != 200 || !r.is_object() || !r.contains("reply") || !r.contains("status"))
          bad.push_back(std::to_string(st) + " " + u + ": " + reply.substr(0, 200));
      }
      c.request(bhttp::verb::delete_, "/api/sessions/" + id, "");
    } catch (const std::exception& e) {
      bad.push_back(std::string("client ") + std::to_string(n) + ": " + e.what());
    }
    std::lock_guard lock(mutex);
    latencies.insert(latencies.end(), mine.begin(), mine.end());
    errors.insert(errors.end(), bad.begin(), bad.end());
  };
  std::vector<std::thread> threads;
  for (int n = 0; n < kSessions; ++n)
    threads.emplace_back(client, n);
  for (std::thread& t : threads)
    t.join();
  for (const std::string& e : errors)
    UNSCOPED_INFO(e);
  CHECK(errors.empty());
  CHECK(ready == kSessions);
  REQUIRE(!latencies.empty());
  const std::size_t turns = latencies.size();
  const double p50 = percentile(latencies, 0.50), p99 = percentile(latencies, 0.99),
               max = latencies.back();
  std::printf(
      "serve load: %d sessions, %.0f s, %zu turns (%.1f turns/s); latency p50 %.1f ms, "
      "p99 %.1f ms, max %.1f ms\n",
      kSessions, seconds, turns, static_cast<double>(turns) / seconds, p50, p99, max);
  CHECK(turns >= static_cast<std::size_t>(kSessions));
}
