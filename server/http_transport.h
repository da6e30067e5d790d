// HTTP/1.1 on a loopback socket for `hamilton serve`: connections, limits and timeouts; the routes are a handler.
#pragma once

#include "server/http_message.h"

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace hamilton::server {

/// What the transport enforces before and around a handler. A request over a limit never
/// reaches the handler: it gets the status named here (the refusal's page, below) and its
/// connection closes.
struct TransportLimits {
    std::size_t max_body = 16 * 1024;    ///< a larger body (declared or chunked): 413
    std::size_t max_target = 8 * 1024;   ///< a longer request line: 414
    std::size_t max_header = 16 * 1024;  ///< a longer request head (request line and headers): 431
    /// A new connection that sends nothing, or a body that stops coming, is dropped after this.
    int read_timeout_seconds = 5;
    /// The whole request head must arrive within this of its first byte: a client that
    /// dribbles a byte a second is dropped, not only one that falls silent.
    int header_deadline_seconds = 5;
    int write_timeout_seconds = 5;       ///< a reader that stops reading the reply is dropped
    int keep_alive_seconds = 30;         ///< an idle keep-alive connection closes after this
    std::size_t keep_alive_requests = 1000;  ///< … or after this many requests
    /// Connections open at once; one more is answered 503 and closed at once.
    std::size_t max_connections = 4096;
    int listen_backlog = 1024;
    int io_threads = 2;                  ///< threads reading and writing sockets (epoll)
    int handler_threads = 32;            ///< threads running the handler (it may block: grading, fsync)
};

/// Runs `handler(request, response)` on one of `handler_threads` for each request; the
/// handler may block. It fills the response; the transport writes it back.
using HttpHandler = std::function<void(HttpRequest&, HttpResponse&)>;

/// Fills the reply to a request the transport refused itself (400, 413, 414, 431, 503,
/// and 500 when the handler threw): runs on an I/O thread, so it must not block.
using HttpRefusal = std::function<void(int status, HttpResponse&)>;

/// One listening socket and its connections. bind(), then run() (blocks until stop(),
/// which any thread may call, before or during run()).
class HttpTransport {
public:
    HttpTransport(TransportLimits limits, HttpHandler handler, HttpRefusal refusal);
    ~HttpTransport();
    HttpTransport(const HttpTransport&) = delete;
    HttpTransport& operator=(const HttpTransport&) = delete;

    /// Listens on host:port (0: a free port); returns the port. Throws std::runtime_error
    /// when the address cannot be bound.
    int bind(const std::string& host, int port);
    /// Serves until stop(): then refuses new connections, closes the idle ones, lets the
    /// requests being handled finish and their replies go out, and returns.
    void run();
    void stop();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hamilton::server
