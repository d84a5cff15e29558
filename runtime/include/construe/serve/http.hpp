// A small HTTP/1.1 server (Boost.Beast): every connection is served on its own thread, so a
// slow request never holds up the others; request heads and bodies are bounded, and what
// cannot be read as HTTP gets a 4xx with a JSON error before the connection is closed.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "construe/result.hpp"

namespace construe::serve {

struct Request {
  std::string method;  // "GET", "POST", ...
  std::string target;  // the path with its query, as sent
  std::string content_type;
  std::string body;
};

struct Response {
  unsigned status = 200;
  std::string content_type = "application/json";
  std::string body;
};

// Answers one request; must not throw (a throw becomes a 500 with a JSON error).
using Handler = std::function<Response(const Request&)>;

struct HttpOptions {
  std::string host = "127.0.0.1";
  unsigned short port = 0;  // 0: any free port
  std::size_t max_body = 64 * 1024;
  std::size_t max_header = 16 * 1024;
  std::size_t max_connections = 128;  // more at once get 503
};

// {"error": message} with a status.
Response json_error(unsigned status, std::string_view message);

class HttpServer {
 public:
  // Binds and starts accepting; the handler runs on the connections' threads.
  static Result<std::unique_ptr<HttpServer>, Error> start(const HttpOptions& options,
                                                          Handler handler);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  unsigned short port() const;
  // Stops accepting, closes every open connection and waits for their threads.
  void stop();

  struct Impl;

 private:
  explicit HttpServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace construe::serve
