// `hamilton serve` as a process: first and later starts, LINKS.csv, a changed spec, kill -9 durability.
#include "server_fixture.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>

#include <atomic>
#include <chrono>
#include <sstream>

extern char** environ;

using hamilton::test::Browser;
using hamilton::test::json_of;
using nlohmann::json;

namespace {

/// A port that was free a moment ago (bound to 0 and released).
int free_port() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    REQUIRE(s >= 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    socklen_t len = sizeof a;
    ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(s);
    return ntohs(a.sin_port);
}

/// `hamilton serve` running in the background; SIGKILLed by the destructor if still alive.
struct ServeProcess {
    pid_t pid = -1;
    int port = 0;
    std::filesystem::path err;

    ServeProcess(const std::filesystem::path& dir, int port_, const std::string& spec = "spec.yaml") : port(port_) {
        static int n = 0;
        err = dir / ("stderr-" + std::to_string(n++) + ".txt");
        const std::string listen = "127.0.0.1:" + std::to_string(port);
        std::vector<std::string> args = {HAMILTON_BINARY, "serve", (dir / spec).string(), "--roster", (dir / "roster.csv").string(),
                                         "--db", (dir / "course.db").string(), "--listen", listen, "--links",
                                         (dir / "links.csv").string()};
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
        REQUIRE(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ) == 0);
        posix_spawn_file_actions_destroy(&fa);
    }
    ~ServeProcess() {
        if (pid > 0) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, nullptr, 0);
        }
    }

    /// Waits (at most 60 s: the first start solves every variant) until it answers, or it exits.
    bool ready() {
        hamilton::test::Client c("127.0.0.1", port);
        c.set_connection_timeout(0, 200000);
        for (int i = 0; i < 600; ++i) {
            if (auto r = c.Get("/api/me")) return r->status == 401;
            int status = 0;
            if (::waitpid(pid, &status, WNOHANG) == pid) {
                pid = -1;
                return false;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return false;
    }

    /// The exit status after waiting (-1 if killed by a signal).
    int wait() {
        int status = 0;
        ::waitpid(pid, &status, 0);
        pid = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    void kill9() {
        ::kill(pid, SIGKILL);
        wait();
    }

    std::string stderr_text() const { return hamilton::test::slurp(err); }
};

/// The url column of links.csv, by student id.
std::map<std::string, std::string> read_links(const std::filesystem::path& file) {
    std::map<std::string, std::string> out;
    std::istringstream in(hamilton::test::slurp(file));
    std::string line;
    std::getline(in, line);
    CHECK(line == "student,name,url\r");
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::size_t first = line.find(','), last = line.rfind(',');
        out[line.substr(0, first)] = line.substr(last + 1);
    }
    return out;
}

/// The path part of a link (http://127.0.0.1:PORT/s/TOKEN → /s/TOKEN).
std::string path_of(const std::string& url) { return url.substr(url.find('/', std::string("http://").size())); }

std::filesystem::path course_dir(const std::string& name, const std::string& spec = hamilton::test::kServeSpec) {
    const auto dir = hamilton::test::scratch("serve-binary", name);
    hamilton::test::spit(dir / "spec.yaml", spec);
    hamilton::test::spit(dir / "roster.csv", hamilton::test::kServeRoster);
    return dir;
}

}  // namespace

TEST_CASE("serve binary: the first start writes links and prints the teacher link; a later start reuses the course") {
    const auto dir = course_dir("starts");
    const int port = free_port();
    std::string teacher;
    {
        ServeProcess p(dir, port);
        REQUIRE(p.ready());
        const auto links = read_links(dir / "links.csv");
        REQUIRE(links.size() == 3);
        CHECK(links.at("s1").rfind("http://127.0.0.1:" + std::to_string(port) + "/s/", 0) == 0);
        CHECK((std::filesystem::status(dir / "links.csv").permissions() & std::filesystem::perms::others_read) ==
              std::filesystem::perms::none);
        const std::string err = p.stderr_text();
        const std::size_t t = err.find("/t/");
        REQUIRE(t != std::string::npos);
        teacher = err.substr(t, 3 + 43);
        Browser b(port);
        b.login(path_of(links.at("s1")));
        REQUIRE(b.answer("q1", "2+13i+8j+13k")->status == 200);
        ::kill(p.pid, SIGTERM);
        CHECK(p.wait() == 0);
    }
    const std::string links_before = hamilton::test::slurp(dir / "links.csv");
    ServeProcess again(dir, port);
    REQUIRE(again.ready());
    CHECK(again.stderr_text().find("/t/") == std::string::npos);  // no new teacher link
    CHECK(hamilton::test::slurp(dir / "links.csv") == links_before);
    Browser t(port);
    t.login(teacher);
    CHECK(json_of(t.get("/api/attempts")).at("attempts").size() == 1);
}

TEST_CASE("serve binary: a database made from another spec is a one-line error, exit 2") {
    const auto dir = course_dir("mismatch");
    const int port = free_port();
    {
        ServeProcess p(dir, port);
        REQUIRE(p.ready());
    }
    std::string changed = hamilton::test::kServeSpec;
    changed.replace(changed.find("4+2i+3j"), 7, "4+2i+5j");
    hamilton::test::spit(dir / "changed.yaml", changed);
    ServeProcess q(dir, port, "changed.yaml");
    CHECK(q.wait() == 2);
    const std::string err = q.stderr_text();
    CHECK(err.find("course.db") != std::string::npos);
    CHECK(err.find("another spec") != std::string::npos);
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}

TEST_CASE("serve binary: --listen on an address other than loopback is refused") {
    const auto dir = course_dir("listen");
    const auto r = hamilton::test::run_hamilton("serve " + (dir / "spec.yaml").string() + " --roster " +
                                                (dir / "roster.csv").string() + " --db " + (dir / "c.db").string() +
                                                " --listen 0.0.0.0:8080");
    CHECK(r.status == 2);
    CHECK(r.err.find("loopback") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir / "c.db"));
}

TEST_CASE("serve binary: every answer acknowledged before a kill -9 is in the database after the restart") {
    std::string spec = hamilton::test::kServeSpec;
    spec.replace(spec.find("attempts: 2"), 11, "attempts: unlimited");
    const auto dir = course_dir("kill9", spec);
    const int port = free_port();
    auto p = std::make_unique<ServeProcess>(dir, port);
    REQUIRE(p->ready());
    const auto links = read_links(dir / "links.csv");
    Browser b(port);
    b.login(path_of(links.at("s2")));

    // answers go in one after another; the process is killed while they do
    std::atomic<int> acknowledged{0};
    std::atomic<bool> stop{false};
    std::thread writer([&] {
        Browser w(port);
        w.cookie = b.cookie;
        w.csrf = b.csrf;
        for (int i = 0; i < 2000 && !stop; ++i) {
            auto r = w.answer("q1", std::to_string(i) + "+13i+8j+13k");
            if (!r || r->status != 200) break;
            acknowledged = i + 1;
        }
    });
    const auto start = std::chrono::steady_clock::now();
    while (acknowledged < 20 && std::chrono::steady_clock::now() - start < std::chrono::seconds(20))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    p->kill9();
    stop = true;
    writer.join();
    const int acked = acknowledged;
    MESSAGE("acknowledged before the kill: " << acked);
    REQUIRE(acked >= 20);

    p = std::make_unique<ServeProcess>(dir, port);
    REQUIRE(p->ready());
    // the session survives the restart too (it is in the database)
    const json attempts = json_of(b.get("/api/attempts")).at("attempts");
    REQUIRE(attempts.size() >= static_cast<std::size_t>(acked));
    for (int i = 0; i < acked; ++i) CHECK(attempts.at(static_cast<std::size_t>(i)).at("answer") == std::to_string(i) + "+13i+8j+13k");
    CHECK(attempts.size() <= static_cast<std::size_t>(acked) + 1);  // at most the one in flight
}

TEST_CASE("serve binary: a later start with late students adds them, appends their links and says how many") {
    const auto dir = course_dir("late");
    const int port = free_port();
    {
        ServeProcess p(dir, port);
        REQUIRE(p.ready());
        Browser b(port);
        b.login(path_of(read_links(dir / "links.csv").at("s2")));
        REQUIRE(b.answer("q1", "2+13i+8j+13k")->status == 200);
        ::kill(p.pid, SIGTERM);
        CHECK(p.wait() == 0);
    }
    const std::string links_before = hamilton::test::slurp(dir / "links.csv");
    hamilton::test::spit(dir / "roster.csv", std::string("student,name\r\ns4,Dee\r\n") + (hamilton::test::kServeRoster + 14) + "s5,Eve\r\n");
    std::string s4;
    {
        ServeProcess p(dir, port);
        REQUIRE(p.ready());
        const std::string err = p.stderr_text();
        CHECK(err.find("hamilton serve: 2 late students added to " + (dir / "course.db").string() + " (s4, s5); their login links appended to " +
                       (dir / "links.csv").string() + "\n") != std::string::npos);
        CHECK(err.find("/t/") == std::string::npos);
        // the links of the first start unchanged, the late ones after them
        const std::string links = hamilton::test::slurp(dir / "links.csv");
        CHECK(links.rfind(links_before, 0) == 0);
        const auto all = read_links(dir / "links.csv");
        REQUIRE(all.size() == 5);
        s4 = all.at("s4");
        Browser late(port);
        late.login(path_of(s4));
        CHECK(json_of(late.get("/api/me")).at("student") == "s4");
        CHECK(json_of(late.get("/api/exercises")).at("exercises").size() == 3);
        REQUIRE(late.answer("q1", "2+13i+8j+13k")->status == 200);
        // an earlier student's link and attempts are as they were
        Browser early(port);
        early.login(path_of(all.at("s2")));
        CHECK(json_of(early.get("/api/attempts")).at("attempts").size() == 1);
        ::kill(p.pid, SIGTERM);
        CHECK(p.wait() == 0);
    }
    // the same roster again: no one added, the links file untouched
    const std::string links_now = hamilton::test::slurp(dir / "links.csv");
    {
        ServeProcess p(dir, port);
        REQUIRE(p.ready());
        CHECK(p.stderr_text().find("late student") == std::string::npos);
        CHECK(hamilton::test::slurp(dir / "links.csv") == links_now);
    }
    // a roster without s2: one line, exit 2, nothing changed
    hamilton::test::spit(dir / "roster.csv", "student,name\r\ns1,Ada Lovelace\r\ns3,Cy\r\ns4,Dee\r\ns5,Eve\r\ns6,Fay\r\n");
    ServeProcess q(dir, port);
    CHECK(q.wait() == 2);
    const std::string err = q.stderr_text();
    CHECK(err.find("student s2, who is not in the roster") != std::string::npos);
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK(hamilton::test::slurp(dir / "links.csv") == links_now);
}
