// The transport's limits through raw sockets (no client library to tidy the bytes): the
// header deadline, silent clients, 413/414/431/400, the connection limit, keep-alive, stop.
#include "server_fixture.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <regex>

using hamilton::test::Browser;
using hamilton::test::ServedCourse;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A raw TCP connection to the served course on 127.0.0.1.
struct Raw {
    int fd = -1;

    explicit Raw(int port) {
        fd = ::socket(AF_INET, SOCK_STREAM, 0);
        REQUIRE(fd >= 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(port));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        REQUIRE(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    }
    ~Raw() {
        if (fd >= 0) ::close(fd);
    }
    Raw(const Raw&) = delete;
    Raw& operator=(const Raw&) = delete;

    /// False once the server has closed the connection (EPIPE, ECONNRESET).
    bool send(const std::string& bytes) {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
            if (n <= 0) return false;
            done += static_cast<std::size_t>(n);
        }
        return true;
    }

    /// Everything readable within `seconds`, stopping early at end of stream; `closed` says whether it came.
    std::string receive(double seconds, bool& closed, std::size_t stop_at_responses = 0) {
        std::string got;
        closed = false;
        const auto t0 = Clock::now();
        while (seconds_since(t0) < seconds) {
            pollfd p{fd, POLLIN, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            char buf[65536];
            const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
            if (n <= 0) {
                closed = true;
                break;
            }
            got.append(buf, static_cast<std::size_t>(n));
            if (stop_at_responses && complete_responses(got) >= stop_at_responses) break;
        }
        return got;
    }

    /// Responses in `s` whose Content-Length bytes have all arrived.
    static std::size_t complete_responses(const std::string& s) {
        std::size_t count = 0, at = 0;
        for (;;) {
            const std::size_t end = s.find("\r\n\r\n", at);
            if (end == std::string::npos) return count;
            std::smatch m;
            const std::string head = s.substr(at, end - at);
            std::size_t length = 0;
            if (std::regex_search(head, m, std::regex("[Cc]ontent-[Ll]ength: *([0-9]+)"))) length = std::stoul(m[1]);
            if (s.size() < end + 4 + length) return count;
            ++count;
            at = end + 4 + length;
        }
    }
};

/// The status codes of the responses in `s`, in order.
std::vector<int> statuses(const std::string& s) {
    std::vector<int> out;
    const std::regex status_line("HTTP/1\\.[01] ([0-9]{3}) ");
    for (auto it = std::sregex_iterator(s.begin(), s.end(), status_line); it != std::sregex_iterator(); ++it)
        out.push_back(std::stoi((*it)[1]));
    return out;
}

std::string get(const std::string& target, const std::string& more_headers = "") {
    return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + more_headers + "\r\n";
}

}  // namespace

TEST_CASE("transport: a client that dribbles its header a byte at a time is dropped at the header deadline") {
    hamilton::server::ServerOptions o;
    o.header_deadline_seconds = 2;
    o.read_timeout_seconds = 30;  // each byte comes well within any per-read timeout
    ServedCourse c("dribble", o);
    Raw r(c.port);
    const auto t0 = Clock::now();
    REQUIRE(r.send("GET /api/me HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: "));
    bool closed = false;
    std::string got;
    while (!closed && seconds_since(t0) < 10) {
        if (!r.send("a")) break;
        got += r.receive(0.2, closed);
    }
    const double after = seconds_since(t0);
    CAPTURE(after);
    CHECK(after >= 1.5);
    CHECK(after < 4.0);
    CHECK(got.empty());  // dropped, not answered
    // the service goes on
    Browser b(c.port);
    CHECK(b.get("/api/me")->status == 401);
}

TEST_CASE("transport: a connection that sends nothing is closed after the read timeout") {
    hamilton::server::ServerOptions o;
    o.read_timeout_seconds = 1;
    ServedCourse c("silent", o);
    Raw r(c.port);
    const auto t0 = Clock::now();
    bool closed = false;
    CHECK(r.receive(5, closed).empty());
    CHECK(closed);
    CHECK(seconds_since(t0) >= 0.8);
    CHECK(seconds_since(t0) < 3.0);
}

TEST_CASE("transport: a long address is 414, a huge header 431, a declared huge body 413, garbage 400; each with {\"error\"}") {
    ServedCourse c("limits");
    struct Case {
        std::string request;
        int status;
    };
    const std::vector<Case> cases = {
        {get("/api/me?" + std::string(9 * 1024, 'a')), 414},
        {get("/" + std::string(70 * 1024, 'a')), 414},
        {get("/api/me", "X-Big: " + std::string(20 * 1024, 'b') + "\r\n"), 431},
        {"POST /api/answer HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 1048576\r\n\r\n", 413},
        {"POST /api/answer HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n5000\r\n" + std::string(0x5000, 'x') +
             "\r\n0\r\n\r\n",
         413},
        {std::string("\x00\x01\x02 garbage \xff\r\n\r\n", 16), 400},
        {"GET /api/me HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 12abc\r\n\r\n", 400},
    };
    for (const Case& k : cases) {
        CAPTURE(k.request.substr(0, 60));
        Raw r(c.port);
        r.send(k.request);
        bool closed = false;
        const std::string got = r.receive(5, closed);
        CAPTURE(got.substr(0, 200));
        REQUIRE(statuses(got) == std::vector<int>{k.status});
        CHECK(got.find("{\"error\":") != std::string::npos);
        CHECK(got.find("X-Content-Type-Options: nosniff") != std::string::npos);
        CHECK(got.find("Connection: close") != std::string::npos);
        CHECK(closed);
    }
    // an address just under the limit is routed as usual
    Raw r(c.port);
    r.send(get("/api/me?" + std::string(7 * 1024, 'a')));
    bool closed = false;
    CHECK(statuses(r.receive(5, closed, 1)) == std::vector<int>{401});
}

TEST_CASE("transport: beyond the connection limit a connection gets 503 and is closed; others go on") {
    hamilton::server::ServerOptions o;
    o.max_connections = 4;
    ServedCourse c("connections", o);
    std::vector<std::unique_ptr<Raw>> held;
    for (int i = 0; i < 4; ++i) {
        held.push_back(std::make_unique<Raw>(c.port));
        held.back()->send(get("/favicon.ico"));
        bool closed = false;
        REQUIRE(statuses(held.back()->receive(5, closed, 1)) == std::vector<int>{204});
        REQUIRE_FALSE(closed);  // kept alive
    }
    {
        Raw extra(c.port);
        extra.send(get("/favicon.ico"));
        bool closed = false;
        const std::string got = extra.receive(5, closed);
        CHECK(statuses(got) == std::vector<int>{503});
        CHECK(got.find("{\"error\":") != std::string::npos);
        CHECK(closed);
    }
    // the held ones still work
    held[0]->send(get("/favicon.ico"));
    bool closed = false;
    CHECK(statuses(held[0]->receive(5, closed, 1)) == std::vector<int>{204});
    // one closes: a newcomer is served (the server notices the close within a moment)
    held.pop_back();
    std::vector<int> seen;
    for (int attempt = 0; attempt < 20; ++attempt) {
        Raw next(c.port);
        next.send(get("/favicon.ico"));
        seen = statuses(next.receive(5, closed, 1));
        if (seen == std::vector<int>{204}) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    CHECK(seen == std::vector<int>{204});
}

TEST_CASE("transport: keep-alive, pipelining, Connection: close, HTTP/1.0 and HEAD") {
    ServedCourse c("keepalive");
    SUBCASE("many requests on one connection, two of them in one write") {
        Raw r(c.port);
        bool closed = false;
        for (int i = 0; i < 5; ++i) {
            r.send(get("/favicon.ico"));
            CHECK(statuses(r.receive(5, closed, 1)) == std::vector<int>{204});
        }
        r.send(get("/favicon.ico") + get("/api/me"));
        CHECK(statuses(r.receive(5, closed, 2)) == std::vector<int>{204, 401});
        CHECK_FALSE(closed);
    }
    SUBCASE("Connection: close is honoured") {
        Raw r(c.port);
        r.send(get("/api/me", "Connection: close\r\n"));
        bool closed = false;
        const std::string got = r.receive(5, closed);
        CHECK(statuses(got) == std::vector<int>{401});
        CHECK(closed);
    }
    SUBCASE("HTTP/1.0 without keep-alive: one reply, then closed") {
        Raw r(c.port);
        r.send("GET /api/me HTTP/1.0\r\n\r\n");
        bool closed = false;
        const std::string got = r.receive(5, closed);
        CHECK(got.rfind("HTTP/1.0 401 ", 0) == 0);
        CHECK(closed);
    }
    SUBCASE("HEAD: the GET's headers and length, no body") {
        Raw r(c.port);
        r.send("HEAD /static/app.js HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
        bool closed = false;
        const std::string got = r.receive(5, closed);
        CHECK(statuses(got) == std::vector<int>{200});
        std::smatch m;
        REQUIRE(std::regex_search(got, m, std::regex("Content-Length: ([0-9]+)")));
        CHECK(std::stoul(m[1]) > 100);
        CHECK(got.size() == got.find("\r\n\r\n") + 4);
    }
    SUBCASE("Expect: 100-continue gets its 100 before the body is sent") {
        Raw r(c.port);
        r.send("POST /api/answer HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: 2\r\nExpect: 100-continue\r\n\r\n");
        bool closed = false;
        CHECK(r.receive(5, closed, 1).rfind("HTTP/1.1 100 Continue\r\n\r\n", 0) == 0);
        r.send("{}");
        CHECK(statuses(r.receive(5, closed, 1)) == std::vector<int>{401});
    }
}

TEST_CASE("transport: stop() closes idle keep-alive connections at once and returns") {
    hamilton::server::ServerOptions o;
    o.keep_alive_seconds = 60;
    auto c = std::make_unique<ServedCourse>("stop", o);
    std::vector<std::unique_ptr<Raw>> idle;
    for (int i = 0; i < 20; ++i) {
        idle.push_back(std::make_unique<Raw>(c->port));
        idle.back()->send(get("/favicon.ico"));
        bool closed = false;
        REQUIRE(statuses(idle.back()->receive(5, closed, 1)) == std::vector<int>{204});
    }
    Raw dribbling(c->port);
    dribbling.send("GET /api/me HTTP/1.1\r\n");
    const auto t0 = Clock::now();
    c.reset();  // stop(), then join the thread in run()
    CHECK(seconds_since(t0) < 2.0);
    bool closed = false;
    idle[0]->receive(2, closed);
    CHECK(closed);
}
