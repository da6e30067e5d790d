// A small blocking HTTP/1.1 client for the server tests: one keep-alive connection to a loopback port.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace hamilton::test {

/// Header names compared without case, as HTTP does.
struct NoCase {
    bool operator()(const std::string& a, const std::string& b) const {
        return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
            return std::tolower(static_cast<unsigned char>(x)) < std::tolower(static_cast<unsigned char>(y));
        });
    }
};
using Headers = std::multimap<std::string, std::string, NoCase>;

struct Response {
    int status = 0;
    Headers headers;
    std::string body;

    bool has_header(const std::string& name) const { return headers.count(name) > 0; }
    std::string get_header_value(const std::string& name) const {
        auto it = headers.find(name);
        return it == headers.end() ? std::string() : it->second;
    }
};

/// A response, or nothing when the connection failed or timed out (like a failed request).
class Result {
public:
    Result() = default;
    explicit Result(Response r) : r_(std::move(r)) {}
    explicit operator bool() const { return r_.has_value(); }
    const Response* operator->() const { return &*r_; }
    const Response& operator*() const { return *r_; }

private:
    std::optional<Response> r_;
};

/// Sends each request on one kept-alive connection, opening a new one when the server has
/// closed it. The server must send Content-Length (it always does).
class Client {
public:
    Client(std::string host, int port) : host_(std::move(host)), port_(port) {}
    ~Client() { disconnect(); }
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;

    void set_read_timeout(int seconds, int microseconds) { read_ms_ = seconds * 1000 + microseconds / 1000; }
    void set_connection_timeout(int seconds, int microseconds) { connect_ms_ = seconds * 1000 + microseconds / 1000; }

    Result Get(const std::string& path, const Headers& headers = {}) { return send("GET", path, headers, std::nullopt, ""); }
    Result Post(const std::string& path, const Headers& headers, const std::string& body, const std::string& type) {
        return send("POST", path, headers, body, type);
    }

private:
    std::string host_;
    int port_;
    int fd_ = -1;
    int read_ms_ = 10000;
    int connect_ms_ = 5000;
    std::string pending_;  ///< bytes read past the last response

    void disconnect() {
        if (fd_ >= 0) ::close(fd_);
        fd_ = -1;
        pending_.clear();
    }

    bool connect() {
        fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
        if (fd_ < 0) return false;
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(port_));
        if (::inet_pton(AF_INET, host_.c_str(), &a.sin_addr) != 1) return false;
        if (::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
            pollfd p{fd_, POLLOUT, 0};
            int err = 0;
            socklen_t len = sizeof err;
            if (errno != EINPROGRESS || ::poll(&p, 1, connect_ms_) != 1 ||
                ::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &err, &len) != 0 || err != 0) {
                disconnect();
                return false;
            }
        }
        int yes = 1;
        ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
        return true;
    }

    bool write_all(const std::string& bytes) {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
            if (n > 0) {
                done += static_cast<std::size_t>(n);
                continue;
            }
            if (n < 0 && errno == EAGAIN) {
                pollfd p{fd_, POLLOUT, 0};
                if (::poll(&p, 1, read_ms_) == 1) continue;
            }
            return false;
        }
        return true;
    }

    /// Reads until `pending_` holds `want` bytes; false on end of stream, error or timeout.
    bool fill(std::size_t want, const std::chrono::steady_clock::time_point deadline) {
        while (pending_.size() < want) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            pollfd p{fd_, POLLIN, 0};
            if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) != 1) return false;
            char buf[65536];
            const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
            if (n <= 0) return false;
            pending_.append(buf, static_cast<std::size_t>(n));
        }
        return true;
    }

    std::optional<Response> read_response() {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(read_ms_);
        std::size_t end;
        while ((end = pending_.find("\r\n\r\n")) == std::string::npos)
            if (!fill(pending_.size() + 1, deadline)) return std::nullopt;
        Response r;
        const std::string head = pending_.substr(0, end);
        std::size_t line_end = head.find("\r\n");
        const std::string status_line = head.substr(0, line_end);
        if (status_line.size() < 12 || status_line.compare(0, 5, "HTTP/") != 0) return std::nullopt;
        r.status = std::stoi(status_line.substr(9, 3));
        while (line_end != std::string::npos) {
            const std::size_t start = line_end + 2;
            line_end = head.find("\r\n", start);
            const std::string line = head.substr(start, line_end == std::string::npos ? std::string::npos : line_end - start);
            const std::size_t colon = line.find(':');
            if (colon == std::string::npos) continue;
            std::size_t v = colon + 1;
            while (v < line.size() && line[v] == ' ') ++v;
            r.headers.emplace(line.substr(0, colon), line.substr(v));
        }
        const std::size_t length = r.has_header("Content-Length") ? std::stoul(r.get_header_value("Content-Length")) : 0;
        if (!fill(end + 4 + length, deadline)) return std::nullopt;
        r.body = pending_.substr(end + 4, length);
        pending_.erase(0, end + 4 + length);
        if (r.get_header_value("Connection") == "close") disconnect();
        return r;
    }

    Result send(const char* method, const std::string& path, const Headers& headers, const std::optional<std::string>& body,
                const std::string& type) {
        std::string request = std::string(method) + " " + path + " HTTP/1.1\r\nHost: " + host_ + ":" + std::to_string(port_) + "\r\n";
        for (const auto& [name, value] : headers) request += name + ": " + value + "\r\n";
        if (body) request += "Content-Type: " + type + "\r\nContent-Length: " + std::to_string(body->size()) + "\r\n";
        request += "\r\n";
        if (body) request += *body;
        // a kept-alive connection the server has closed meanwhile fails at once: one retry on a fresh one
        for (int attempt = 0; attempt < 2; ++attempt) {
            const bool reused = fd_ >= 0;
            if (!reused && !connect()) return Result();
            std::optional<Response> r;
            if (write_all(request)) r = read_response();
            if (r) return Result(std::move(*r));
            const bool got_nothing = pending_.empty();
            disconnect();
            if (!reused || !got_nothing) return Result();
        }
        return Result();
    }
};

}  // namespace hamilton::test
