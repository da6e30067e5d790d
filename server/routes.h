// The HTTP server of `hamilton serve`: routes, the JSON API of CONTRACT.md, limits and headers.
#pragma once

#include "server/course.h"
#include "server/page.h"
#include "server/storage.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace hamilton::server {

struct ServerOptions {
    std::string host = "127.0.0.1";
    int port = 8080;                    ///< 0: any free port (tests)
    /// Connections served at once (cpp-httplib holds a worker for each open keep-alive
    /// connection); more wait. A class of 300 browsers keeps 300 connections open.
    std::size_t threads = 512;
    int listen_backlog = 1024;          ///< connections waiting to be accepted (cpp-httplib's own is 5)
    std::size_t max_body = 16 * 1024;   ///< larger bodies get 413
    int read_timeout_seconds = 5;       ///< a slow or half-open client is dropped after this
    int write_timeout_seconds = 5;
    /// An idle keep-alive connection frees its worker after this. cpp-httplib 0.11 waits for
    /// the next request by polling every 10 ms (and sleeping 1 ms), so each idle connection
    /// costs CPU: 300 of them about half a core (docs/PERFORMANCE.md). Short, then.
    int keep_alive_seconds = 2;
    std::size_t keep_alive_requests = 1000;  ///< … or after this many requests
    double session_rate = 20;           ///< requests per second per session, on average
    double session_burst = 60;          ///< … and at once
    double anonymous_rate = 50;         ///< requests without a valid session, all together
    double anonymous_burst = 200;
    std::int64_t session_seconds = 14 * 24 * 3600;
    std::string asset_dir;              ///< empty: default_asset_dir()
    std::string katex_dir;              ///< empty: default_katex_dir()
};

/// Serves a course. Construct, bind(), then run() (blocks until stop(), which any thread may call).
class Server {
public:
    Server(const Course& course, Storage& db, ServerOptions options);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    /// Binds the listening socket; returns the port (useful with port 0). Throws
    /// std::runtime_error when the address cannot be bound.
    int bind();
    /// Serves until stop(). Returns false if the server could not run.
    bool run();
    void stop();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace hamilton::server
