// A served course on a loopback port for the tests: in-process (Server on a thread) or the real binary.
#pragma once

#include "../binary_runner.h"

#include "common/roster.h"
#include "generator/spec.h"
#include "server/course.h"
#include "server/routes.h"
#include "server/storage.h"

#include "http_client.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace hamilton::test {

/// Three exercises: a fixed product (key 2+13i+8j+13k), a triangle with parts, a drawn
/// product (so students' variants differ); two attempts each, a quarter off per retry.
inline const char* kServeSpec = R"yaml(title: Serve test
seed: 7
exercises:
  - id: q1
    family: quaternion.product
    params: {p: "2+3i+k", q: "4+2i+3j"}
  - id: q2
    family: rotation.triangle
    params: {a: "(1,-1,0)", b: "(2,1,-1)", c: "(-1,1,2)", axis: "(0,0,1)", angle: "60deg"}
  - id: q3
    family: complex.mul
serve: {mode: assignment, attempts: 2, penalty: 0.25, solutions: after-attempt}
)yaml";

inline const char* kServeRoster = "student,name\r\ns1,Ada Lovelace\r\ns2,Bob <b>Bold</b>\r\ns3,Cy\r\n";

/// A browser without JavaScript: keeps the session cookie, sends the CSRF token on POSTs.
struct Browser {
    Client http;
    std::string cookie;
    std::string csrf;

    explicit Browser(int port) : http("127.0.0.1", port) {
        http.set_read_timeout(10, 0);
        http.set_connection_timeout(5, 0);
    }

    Headers headers(bool with_csrf = true, const std::string& csrf_override = "\x01") const {
        Headers h;
        if (!cookie.empty()) h.emplace("Cookie", cookie);
        if (with_csrf) h.emplace("X-CSRF-Token", csrf_override == "\x01" ? csrf : csrf_override);
        return h;
    }

    /// Opens a login path (/s/TOKEN, /t/TOKEN); keeps the cookie; returns the response.
    Result open(const std::string& path) {
        Result r = http.Get(path.c_str(), headers(false));
        if (r && r->has_header("Set-Cookie")) {
            const std::string set = r->get_header_value("Set-Cookie");
            cookie = set.substr(0, set.find(';'));
        }
        return r;
    }

    /// Logs in and reads the CSRF token from /api/me.
    void login(const std::string& path) {
        Result r = open(path);
        REQUIRE(r);
        REQUIRE(r->status == 303);
        Result me = get("/api/me");
        REQUIRE(me);
        REQUIRE(me->status == 200);
        csrf = nlohmann::json::parse(me->body).at("csrf").get<std::string>();
    }

    Result get(const std::string& path) { return http.Get(path.c_str(), headers(false)); }

    Result post(const std::string& path, const std::string& body) {
        return http.Post(path.c_str(), headers(), body, "application/json");
    }

    Result answer(const std::string& question, const std::string& typed) {
        return post("/api/answer", nlohmann::json{{"question", question}, {"answer", typed}}.dump());
    }
};

inline nlohmann::json json_of(const Result& r) {
    REQUIRE(r);
    return nlohmann::json::parse(r->body);
}

/// The course served in this process on an ephemeral port, from kServeSpec and kServeRoster
/// (or a given spec and roster), with the login tokens of the first start.
struct ServedCourse {
    std::filesystem::path dir;
    std::unique_ptr<server::Storage> db;
    std::optional<server::FreshLinks> links;
    std::unique_ptr<server::Course> course;
    std::unique_ptr<server::Server> app;
    std::thread thread;
    int port = 0;

    explicit ServedCourse(const std::string& name, server::ServerOptions options = {}, const std::string& spec = kServeSpec,
                          const std::string& roster = kServeRoster) {
        dir = scratch("server", name);
        db = server::open_sqlite_storage((dir / "course.db").string());
        const SheetSpec s = parse_spec(spec, "spec.yaml");
        course = server::Course::open(s, parse_roster(roster, "roster.csv"), *db, "course.db", links);
        REQUIRE(links);
        options.port = 0;
        app = std::make_unique<server::Server>(*course, *db, options);
        port = app->bind();
        thread = std::thread([this] { app->run(); });
    }
    ~ServedCourse() {
        app->stop();
        thread.join();
    }

    std::string student_path(std::size_t i) const { return "/s/" + links->students.at(i).second; }
    std::string teacher_path() const { return "/t/" + links->teacher; }
};

}  // namespace hamilton::test
