// server/http_transport.h on Boost.Beast and Asio: one io_context (epoll) run by a few
// threads, a strand per connection, the handler on a pool of its own. The only file that
// includes Beast or Asio: they take long to compile.
#include "server/http_transport.h"

#include "common/error.h"

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/asio/thread_pool.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core/flat_buffer.hpp>
#include <boost/beast/core/string.hpp>
#include <boost/beast/core/tcp_stream.hpp>
#include <boost/beast/http/error.hpp>
#include <boost/beast/http/parser.hpp>
#include <boost/beast/http/read.hpp>
#include <boost/beast/http/string_body.hpp>
#include <boost/beast/http/write.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <vector>

namespace hamilton::server {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = net::ip::tcp;

namespace {

class Connection;

/// After the last reply of a connection, the unread rest of what the client sent is read
/// and dropped for up to this long before closing: closing with unread bytes makes the
/// kernel send a reset, which can destroy the reply (a 413 to a 1 MiB upload) in flight.
constexpr std::chrono::seconds kLingerTime{2};
constexpr std::size_t kLingerBytes = 4 << 20;

/// Backing off when accept() fails (out of file descriptors): retry after this, do not spin.
constexpr std::chrono::milliseconds kAcceptRetry{100};

constexpr std::string_view kContinue = "HTTP/1.1 100 Continue\r\n\r\n";

/// What the listener and every connection share (HttpTransport::Impl).
struct Shared {
    TransportLimits limits;
    HttpHandler handler;
    HttpRefusal refusal;
    std::atomic<bool> stopping{false};
    std::atomic<std::size_t> connections{0};
    std::mutex open_mutex;
    std::unordered_map<Connection*, std::weak_ptr<Connection>> open;  ///< to close the idle ones at stop()
    // declared after what a Connection's destructor touches: destroying `io` destroys the
    // connections its pending handlers still hold
    net::io_context io;
    tcp::acceptor acceptor;
    net::steady_timer accept_retry;
    net::thread_pool handlers;

    Shared(TransportLimits l, HttpHandler h, HttpRefusal r)
        : limits(l),
          handler(std::move(h)),
          refusal(std::move(r)),
          io(std::max(1, limits.io_threads)),
          acceptor(io),
          accept_retry(io),
          handlers(static_cast<std::size_t>(std::max(1, limits.handler_threads))) {}

    void accept();
    void close_idle();
};

/// One client connection: read a request (within the limits), hand it to the handler pool,
/// write the reply, again while keep-alive lasts. Everything on it runs on its strand.
class Connection : public std::enable_shared_from_this<Connection> {
public:
    Connection(Shared& t, tcp::socket socket)
        : t_(t), stream_(std::move(socket)), buffer_(t.limits.max_header + 8192) {
        ++t_.connections;
    }
    ~Connection() {
        --t_.connections;
        std::lock_guard<std::mutex> lock(t_.open_mutex);
        t_.open.erase(this);
    }

    void start() {
        {
            std::lock_guard<std::mutex> lock(t_.open_mutex);
            t_.open.emplace(this, weak_from_this());
        }
        wait_for_request();
    }

    /// Answers `status` (503: too many connections) without reading anything, then closes.
    void refuse_now(int status) { refuse(status); }

    /// At stop(): a connection with no request in hand closes now.
    void close_if_idle() {
        if (!busy_) close();
    }

    net::any_io_executor executor() { return stream_.get_executor(); }

private:
    Shared& t_;
    beast::tcp_stream stream_;
    beast::flat_buffer buffer_;
    std::optional<http::request_parser<http::string_body>> parser_;
    http::response<http::string_body> reply_;
    std::size_t served_ = 0;
    bool busy_ = false;  ///< a request is with the handler, or its reply is being written
    std::size_t drained_ = 0;

    static std::chrono::seconds seconds(int n) { return std::chrono::seconds(n); }

    /// Idle: wait for the first byte of the next request (a new connection gets the read
    /// timeout, a kept-alive one the keep-alive time).
    void wait_for_request() {
        busy_ = false;
        if (t_.stopping) return close();
        parser_.emplace();
        parser_->header_limit(static_cast<std::uint32_t>(t_.limits.max_header));
        parser_->body_limit(static_cast<std::uint64_t>(t_.limits.max_body));
        if (buffer_.size() > 0) return read_header();  // pipelined: the next request is here already
        stream_.expires_after(seconds(served_ == 0 ? t_.limits.read_timeout_seconds : t_.limits.keep_alive_seconds));
        stream_.async_read_some(buffer_.prepare(4096), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
            self->buffer_.commit(n);
            if (ec) return self->close();
            self->read_header();
        });
    }

    /// The whole head within the header deadline, counted from its first byte.
    void read_header() {
        stream_.expires_after(seconds(t_.limits.header_deadline_seconds));
        http::async_read_header(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
            self->on_header(ec);
        });
    }

    void on_header(beast::error_code ec) {
        if (ec) return on_read_error(ec);
        const auto& head = parser_->get();
        if (head.target().size() > t_.limits.max_target) return refuse(414);
        if (parser_->is_done()) return dispatch();
        if (beast::iequals(head[http::field::expect], "100-continue")) {
            stream_.expires_after(seconds(t_.limits.write_timeout_seconds));
            net::async_write(stream_, net::buffer(kContinue.data(), kContinue.size()),
                             [self = shared_from_this()](beast::error_code ec, std::size_t) {
                                 if (ec) return self->close();
                                 self->read_body();
                             });
            return;
        }
        read_body();
    }

    void read_body() {
        stream_.expires_after(seconds(t_.limits.read_timeout_seconds));
        http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
            if (ec) return self->on_read_error(ec);
            self->dispatch();
        });
    }

    /// A limit, a malformed request (a reply, then close), or the client gone or too slow (close).
    void on_read_error(beast::error_code ec) {
        if (ec == http::error::header_limit || ec == http::error::buffer_overflow)
            return refuse(request_line_too_long() ? 414 : 431);
        if (ec == http::error::body_limit) return refuse(413);
        if (ec == http::error::end_of_stream || ec == http::error::partial_message || ec == http::error::short_read)
            return close();
        if (ec.category() == http::make_error_code(http::error::bad_method).category()) return refuse(400);  // malformed
        close();  // timeout, reset, aborted at stop()
    }

    /// Whether the head went over its limit inside the request line: the parser had not
    /// finished that line (it stores the target as soon as it has).
    bool request_line_too_long() const { return parser_->get().target().empty(); }

    void dispatch() {
        busy_ = true;
        ++served_;
        http::request<http::string_body>& in = parser_->get();
        const bool keep = in.keep_alive() && served_ < t_.limits.keep_alive_requests && !t_.stopping;
        const bool head = in.method() == http::verb::head;
        const unsigned version = in.version();
        HttpRequest req;
        req.method = std::string(in.method_string());
        split_target(std::string_view(in.target().data(), in.target().size()), req);
        for (const auto& f : in) req.headers.emplace_back(std::string(f.name_string()), std::string(f.value()));
        req.body = std::move(in.body());
        // the work guard keeps run() from returning while a request is with the handler
        net::post(t_.handlers, [self = shared_from_this(), req = std::move(req), keep, head, version,
                                work = net::make_work_guard(t_.io)]() mutable {
            HttpResponse res;
            try {
                self->t_.handler(req, res);
            } catch (...) {
                res = HttpResponse{};
                self->t_.refusal(500, res);
            }
            net::post(self->executor(), [self, res = std::move(res), keep, head, version]() mutable {
                self->write(std::move(res), keep, head, version);
            });
        });
    }

    void refuse(int status) {
        busy_ = true;
        HttpResponse res;
        t_.refusal(status, res);
        write(std::move(res), false, false, 11);
    }

    void write(HttpResponse res, bool keep, bool head, unsigned version) {
        reply_ = {};
        reply_.version(version);
        reply_.result(static_cast<unsigned>(res.status));
        for (auto& [name, value] : res.headers) reply_.insert(name, value);
        reply_.body() = std::move(res.body);
        reply_.prepare_payload();
        if (head) reply_.body().clear();  // the Content-Length of the GET, no body
        reply_.keep_alive(keep);
        stream_.expires_after(seconds(t_.limits.write_timeout_seconds));
        http::async_write(stream_, reply_, [self = shared_from_this(), keep](beast::error_code ec, std::size_t) {
            if (ec) return self->close();
            if (keep) return self->wait_for_request();
            self->linger();
        });
    }

    /// The last reply is out: stop sending, read and drop what the client still sends, close.
    void linger() {
        beast::error_code ignored;
        stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        stream_.expires_after(kLingerTime);
        drain();
    }

    /// Reads into the request buffer's free space and never commits it: the bytes are dropped.
    void drain() {
        buffer_.consume(buffer_.size());
        stream_.async_read_some(buffer_.prepare(4096), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
            self->drained_ += n;
            if (ec || self->drained_ > kLingerBytes) return self->close();
            self->drain();
        });
    }

    void close() {
        beast::error_code ignored;
        stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
        stream_.close();
    }
};

void Shared::accept() {
    acceptor.async_accept(net::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
        if (!acceptor.is_open() || stopping) return;
        if (ec) {
            // out of file descriptors, or the like: try again shortly instead of spinning
            accept_retry.expires_after(kAcceptRetry);
            accept_retry.async_wait([this](beast::error_code e) {
                if (!e && !stopping) accept();
            });
            return;
        }
        beast::error_code ignored;
        // without it a small reply waits for the client's delayed ACK (40 ms)
        socket.set_option(tcp::no_delay(true), ignored);
        const bool full = connections >= limits.max_connections;
        auto c = std::make_shared<Connection>(*this, std::move(socket));
        if (full) net::post(c->executor(), [c] { c->refuse_now(503); });
        else net::post(c->executor(), [c] { c->start(); });
        accept();
    });
}

void Shared::close_idle() {
    std::vector<std::shared_ptr<Connection>> all;
    {
        std::lock_guard<std::mutex> lock(open_mutex);
        for (auto& [raw, weak] : open)
            if (auto c = weak.lock()) all.push_back(std::move(c));
    }
    for (auto& c : all) net::post(c->executor(), [c] { c->close_if_idle(); });
}

}  // namespace

struct HttpTransport::Impl : Shared {
    using Shared::Shared;
};

HttpTransport::HttpTransport(TransportLimits limits, HttpHandler handler, HttpRefusal refusal)
    : impl_(std::make_unique<Impl>(limits, std::move(handler), std::move(refusal))) {}

HttpTransport::~HttpTransport() {
    impl_->handlers.join();
}

int HttpTransport::bind(const std::string& host, int port) {
    Impl& i = *impl_;
    beast::error_code ec;
    tcp::resolver resolver(i.io);
    const auto endpoints = resolver.resolve(host, std::to_string(port), tcp::resolver::passive | tcp::resolver::numeric_service, ec);
    if (!ec) {
        for (const auto& e : endpoints) {
            ec = {};
            i.acceptor.open(e.endpoint().protocol(), ec);
            // a restart binds while the last run's connections are still in TIME_WAIT
            if (!ec) i.acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
            if (!ec) i.acceptor.bind(e.endpoint(), ec);
            if (!ec) i.acceptor.listen(i.limits.listen_backlog, ec);
            if (!ec) return i.acceptor.local_endpoint().port();
            beast::error_code ignored;
            i.acceptor.close(ignored);
        }
    }
    throw SystemError("cannot listen on " + host + ":" + std::to_string(port) + " (" + ec.message() + ")");
}

void HttpTransport::run() {
    Impl& i = *impl_;
    if (!i.acceptor.is_open()) throw InternalError("HttpTransport::run(): bind() first");
    i.accept();
    std::vector<std::thread> more;
    for (int n = 1; n < i.limits.io_threads; ++n) more.emplace_back([&i] { i.io.run(); });
    i.io.run();
    for (auto& t : more) t.join();
    i.handlers.join();
}

void HttpTransport::stop() {
    Impl& i = *impl_;
    i.stopping = true;
    net::post(i.io, [&i] {
        beast::error_code ignored;
        i.acceptor.close(ignored);
        i.accept_retry.cancel();
        i.close_idle();
    });
}

}  // namespace hamilton::server
