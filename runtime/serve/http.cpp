#include "construe/serve/http.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <system_error>
#include <thread>

namespace construe::serve {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

Response json_error(unsigned status, std::string_view message) {
  nlohmann::json j{{"error", std::string(message)}, {"status", status}};
  return {status, "application/json",
          j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)};
}

namespace {

// What the accepting thread and the connection threads share; it outlives the server
// object until the last connection thread is gone.
struct Shared {
  HttpOptions options;
  Handler handler;
  tcp protocol = tcp::v4();
  std::mutex mutex;
  std::condition_variable idle;
  std::set<int> open;  // native handles of the open connections
  bool stopping = false;
};

void send(tcp::socket& socket, unsigned version, const Response& r, bool keep_alive) {
  http::response<http::string_body> res{static_cast<http::status>(r.status), version};
  res.set(http::field::server, "ecg serve");
  res.set(http::field::content_type, r.content_type);
  res.set(http::field::cache_control, "no-store");
  res.keep_alive(keep_alive);
  res.body() = r.body;
  res.prepare_payload();
  beast::error_code ec;
  http::write(socket, res, ec);
}

Response answer(const Shared& shared, const Request& request) {
  try {
    return shared.handler(request);
  } catch (const std::exception& e) {
    return json_error(500, std::string("internal error: ") + e.what());
  }
}

// Reads requests until the client closes, a request asks to close, or one cannot be read.
void serve_connection(Shared& shared, tcp::socket& socket) {
  beast::flat_buffer buffer;
  for (;;) {
    http::request_parser<http::string_body> parser;
    parser.body_limit(shared.options.max_body);
    parser.header_limit(static_cast<std::uint32_t>(shared.options.max_header));
    beast::error_code ec;
    http::read(socket, buffer, parser, ec);
    if (ec == http::error::end_of_stream || ec == asio::error::connection_reset ||
        ec == asio::error::operation_aborted || ec == asio::error::eof) {
      return;
    }
    if (ec == http::error::body_limit) {
      send(socket, 11,
           json_error(413, "the request body is larger than " +
                               std::to_string(shared.options.max_body) + " bytes"),
           false);
      return;
    }
    if (ec == http::error::header_limit) {
      send(socket, 11, json_error(431, "the request head is too large"), false);
      return;
    }
    if (ec) {
      if (buffer.size() > 0 || parser.got_some())
        send(socket, 11, json_error(400, "not an HTTP request: " + ec.message()), false);
      return;
    }
    const auto& req = parser.get();
    Request request{std::string(req.method_string()), std::string(req.target()),
                    std::string(req[http::field::content_type]), req.body()};
    const bool keep_alive = req.keep_alive();
    send(socket, req.version(), answer(shared, request), keep_alive);
    if (!keep_alive) return;
  }
}

// A connection thread owns its socket on an io_context of its own: stop() waits only
// until no thread can call the handler, so nothing a thread touches afterwards may
// belong to the server object, which is then destroyed.
void connection_thread(std::shared_ptr<Shared> shared, int fd) {
  asio::io_context io;
  tcp::socket socket(io);
  beast::error_code ec;
  socket.assign(shared->protocol, fd, ec);
  if (ec) {
    ::close(fd);
    return;
  }
  bool refused = false;
  {
    std::lock_guard lock(shared->mutex);
    refused = shared->stopping || shared->open.size() >= shared->options.max_connections;
    if (!refused) shared->open.insert(fd);
  }
  if (refused) {
    send(socket, 11, json_error(503, "too many connections; try again"), false);
    return;
  }
  serve_connection(*shared, socket);
  socket.shutdown(tcp::socket::shutdown_send, ec);
  {
    // Closed under the lock, so that stop() never shuts down a descriptor number that a
    // later connection has been given again.
    std::lock_guard lock(shared->mutex);
    socket.close(ec);
    shared->open.erase(fd);
  }
  shared->idle.notify_all();
}

}  // namespace

struct HttpServer::Impl {
  std::shared_ptr<Shared> shared = std::make_shared<Shared>();
  asio::io_context io;
  tcp::acceptor acceptor{io};
  std::thread accepting;
  unsigned short port = 0;
  bool stopped = false;

  void start_connection(int fd) {
    try {
      std::thread(connection_thread, shared, fd).detach();
    } catch (const std::system_error&) {
      ::close(fd);  // no thread to serve it: the client sees the connection closed
    }
  }

  void accept_next() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) return;  // closed by stop()
      beast::error_code released;
      const int fd = socket.release(released);
      if (!released) start_connection(fd);
      accept_next();
    });
  }
};

HttpServer::HttpServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

HttpServer::~HttpServer() {
  stop();
}

Result<std::unique_ptr<HttpServer>, Error> HttpServer::start(const HttpOptions& options,
                                                             Handler handler) {
  auto impl = std::make_unique<Impl>();
  impl->shared->options = options;
  impl->shared->handler = std::move(handler);
  beast::error_code ec;
  const auto address = asio::ip::make_address(options.host, ec);
  if (ec) return Error{"'" + options.host + "' is not an IP address"};
  const tcp::endpoint endpoint(address, options.port);
  impl->acceptor.open(endpoint.protocol(), ec);
  if (!ec) impl->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl->acceptor.bind(endpoint, ec);
  if (!ec) impl->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    return Error{"cannot listen on " + options.host + ":" + std::to_string(options.port) + ": " +
                 ec.message()};
  }
  impl->port = impl->acceptor.local_endpoint().port();
  impl->shared->protocol = endpoint.protocol();
  impl->accept_next();
  Impl* raw = impl.get();
  impl->accepting = std::thread([raw] { raw->io.run(); });
  return std::unique_ptr<HttpServer>(new HttpServer(std::move(impl)));
}

unsigned short HttpServer::port() const {
  return impl_->port;
}

void HttpServer::stop() {
  if (!impl_ || impl_->stopped) return;
  impl_->stopped = true;
  asio::post(impl_->io, [raw = impl_.get()] {
    beast::error_code ec;
    raw->acceptor.close(ec);
  });
  impl_->accepting.join();
  Shared& shared = *impl_->shared;
  std::unique_lock lock(shared.mutex);
  shared.stopping = true;
  // Wakes the connection threads blocked in a read; each one then closes its socket.
  for (int fd : shared.open)
    ::shutdown(fd, SHUT_RDWR);
  shared.idle.wait(lock, [&] { return shared.open.empty(); });
}

}  // namespace construe::serve
