// The JSON API of `hamilton serve` through real HTTP on a loopback port: sessions, roles, CSRF, limits, grading.
#include "server_fixture.h"

#include "server/page.h"

#include <set>

using hamilton::test::Browser;
using hamilton::test::json_of;
using hamilton::test::Result;
using hamilton::test::ServedCourse;
using nlohmann::json;

namespace {

const std::vector<std::string> kGetRoutes = {"/api/me", "/api/exercises", "/api/solution/q1", "/api/attempts",
                                             "/api/gradebook.csv"};
const std::vector<std::string> kPostRoutes = {"/api/preview", "/api/answer"};
const std::string kBody = R"({"question": "q1", "answer": "2+13i+8j+13k"})";

/// The teacher's gradebook after student `k` answered q1 right (its one point), fetched.
Result gradebook_after_one_answer(const ServedCourse& c, std::size_t k) {
    Browser s(c.port), t(c.port);
    s.login(c.student_path(k));
    REQUIRE(s.answer("q1", "2+13i+8j+13k")->status == 200);
    t.login(c.teacher_path());
    Result r = t.get("/api/gradebook.csv");
    REQUIRE(r);
    CHECK(r->status == 200);
    return r;
}

}  // namespace

TEST_CASE("serve: every API route without a session is 401 with {\"error\"}") {
    ServedCourse c("no-session");
    Browser b(c.port);
    for (const auto& path : kGetRoutes) {
        CAPTURE(path);
        auto r = b.get(path);
        REQUIRE(r);
        CHECK(r->status == 401);
        CHECK(json_of(r).at("error").is_string());
    }
    for (const auto& path : kPostRoutes) {
        CAPTURE(path);
        auto r = b.post(path, kBody);
        REQUIRE(r);
        CHECK(r->status == 401);
    }
    b.cookie = "hamilton_session=" + std::string(43, 'A');  // token-shaped, but no session
    CHECK(b.get("/api/me")->status == 401);
    CHECK(b.get("/")->status == 401);
}

TEST_CASE("serve: a login link sets an HttpOnly SameSite=Strict cookie and redirects to /; a wrong link is 404") {
    ServedCourse c("login");
    Browser b(c.port);
    auto r = b.open(c.student_path(0));
    REQUIRE(r);
    CHECK(r->status == 303);
    CHECK(r->get_header_value("Location") == "/");
    const std::string set = r->get_header_value("Set-Cookie");
    CHECK(set.find("HttpOnly") != std::string::npos);
    CHECK(set.find("SameSite=Strict") != std::string::npos);
    CHECK(set.find(c.links->students[0].second) == std::string::npos);  // the session is not the login token

    Browser wrong(c.port);
    std::string token = c.links->students[0].second;
    token[5] = token[5] == 'A' ? 'B' : 'A';
    auto w = wrong.open("/s/" + token);
    REQUIRE(w);
    CHECK(w->status == 404);
    CHECK_FALSE(w->has_header("Set-Cookie"));
    // a student's token is no teacher's link, and the teacher's is no student's
    CHECK(wrong.open("/t/" + c.links->students[0].second)->status == 404);
    CHECK(wrong.open("/s/" + c.links->teacher)->status == 404);
    CHECK(wrong.open("/s/../../etc/passwd")->status == 404);
}

TEST_CASE("serve: /api/me names the student and gives the CSRF token; the page has a strict CSP") {
    ServedCourse c("me");
    Browser b(c.port);
    b.login(c.student_path(0));
    const json me = json_of(b.get("/api/me"));
    CHECK(me.at("role") == "student");
    CHECK(me.at("student") == "s1");
    CHECK(me.at("name") == "Ada Lovelace");
    CHECK(me.at("csrf").get<std::string>().size() == 43);
    auto page = b.get("/");
    REQUIRE(page);
    CHECK(page->status == 200);
    const std::string csp = page->get_header_value("Content-Security-Policy");
    const std::size_t script = csp.find("script-src ");
    REQUIRE(script != std::string::npos);
    CHECK(csp.substr(script, csp.find(';', script) - script) == "script-src 'self'");
    CHECK(csp.find("default-src 'none'") != std::string::npos);
    CHECK(page->body.find("<script>") == std::string::npos);  // no inline script
    CHECK(page->body.find("data-question=\"q2.A\"") != std::string::npos);

    Browser t(c.port);
    t.login(c.teacher_path());
    const json tm = json_of(t.get("/api/me"));
    CHECK(tm.at("role") == "teacher");
    CHECK(tm.at("student").is_null());
}

TEST_CASE("serve: a POST without the X-CSRF-Token, or with another session's, is 403 and stores nothing") {
    ServedCourse c("csrf");
    Browser a(c.port), b(c.port);
    a.login(c.student_path(0));
    b.login(c.student_path(1));
    auto none = a.http.Post("/api/answer", a.headers(false), kBody, "application/json");
    REQUIRE(none);
    CHECK(none->status == 403);
    auto other = a.http.Post("/api/answer", a.headers(true, b.csrf), kBody, "application/json");
    REQUIRE(other);
    CHECK(other->status == 403);
    auto empty = a.http.Post("/api/preview", a.headers(true, ""), kBody, "application/json");
    CHECK(empty->status == 403);
    CHECK(json_of(a.get("/api/attempts")).at("attempts").empty());
}

TEST_CASE("serve: /api/answer gives check --json plus attempts_left, counts attempts and applies the penalty") {
    ServedCourse c("answer");
    Browser b(c.port);
    b.login(c.student_path(0));
    const json wrong = json_of(b.answer("q1", "2+11i+16j-5k"));
    CHECK(wrong.at("correct") == false);
    CHECK(wrong.at("score") == 0);
    CHECK(wrong.at("feedback").is_array());
    CHECK(wrong.at("message").is_string());
    CHECK(wrong.at("parsed").is_string());
    CHECK(wrong.at("parsed_latex").is_string());
    CHECK(wrong.at("attempts_left") == 1);
    // the same verdict `hamilton check --json` prints, plus attempts_left
    const auto run = hamilton::test::run_hamilton(
        "check quaternion.product p=\"2+3i+k\" q=\"4+2i+3j\" --answer \"2+11i+16j-5k\" --json");
    REQUIRE(run.status == 0);
    json check = json::parse(run.out);
    json served = wrong;
    for (const char* added : {"attempts_left", "awarded", "best", "points"}) served.erase(added);
    CHECK(served == check);
    // and the points as the page states them: this attempt's, the best so far, out of the question's
    CHECK(wrong.at("awarded") == 0);
    CHECK(wrong.at("best") == 0);
    CHECK(wrong.at("points") == 1);

    const json right = json_of(b.answer("q1", "2 + 13i + 8j + 13k"));
    CHECK(right.at("correct") == true);
    CHECK(right.at("attempts_left") == 0);
    CHECK(right.at("score") == 1);       // the verdict's score, as check gives it
    CHECK(right.at("awarded") == 0.75);  // right at the second attempt: a quarter off
    CHECK(right.at("best") == 0.75);
    auto third = b.answer("q1", "2+13i+8j+13k");
    REQUIRE(third);
    CHECK(third->status == 403);
    CHECK(json_of(third).at("error").is_string());

    const json ex = json_of(b.get("/api/exercises"));
    const json& q1 = ex.at("exercises").at(0);
    CHECK(q1.at("id") == "q1");
    CHECK(q1.at("attempts_left") == 0);
    CHECK(q1.at("score") == 0.75);  // right at the second attempt: a quarter off
    CHECK(q1.at("parts").at(0).at("id") == "q1");
    const json& q2 = ex.at("exercises").at(1);
    std::set<std::string> parts;
    for (const auto& p : q2.at("parts")) parts.insert(p.at("id").get<std::string>());
    CHECK(parts == std::set<std::string>{"q2.A", "q2.B", "q2.C", "q2.area"});
    CHECK(q2.at("statement_latex").get<std::string>().find("\\(") != std::string::npos);

    const json attempts = json_of(b.get("/api/attempts")).at("attempts");
    REQUIRE(attempts.size() == 2);
    CHECK(attempts[0].at("student") == "s1");
    CHECK(attempts[0].at("question") == "q1");
    CHECK(attempts[0].at("answer") == "2+11i+16j-5k");
    CHECK(attempts[1].at("score") == 0.75);
    CHECK(attempts[1].at("time").get<std::string>().size() == 20);
}

TEST_CASE("serve: unknown questions are 404; a student can't reach another student's variant, attempts or solution") {
    ServedCourse c("cross");
    Browser a(c.port), b(c.port);
    a.login(c.student_path(0));
    b.login(c.student_path(1));
    CHECK(a.answer("q9", "1")->status == 404);
    CHECK(a.answer("q2", "1")->status == 404);  // q2 has parts: q2.A …
    CHECK(a.post("/api/preview", R"({"question": "nope", "answer": "1"})")->status == 404);
    CHECK(a.get("/api/solution/nope")->status == 404);
    REQUIRE(a.answer("q1", "2+13i+8j+13k")->status == 200);
    REQUIRE(a.get("/api/solution/q1")->status == 200);  // s1 may see it; s2 may not, through any door
    for (const std::string path : {"/api/exercises?student=s1", "/api/attempts?student=s1", "/api/solution/q1?student=s1",
                                   "/api/gradebook.csv", "/api/solution/q1"}) {
        CAPTURE(path);
        auto r = b.get(path);
        REQUIRE(r);
        CHECK(r->status == 403);
    }
    CHECK(a.get("/api/exercises?student=s2")->status == 403);
    CHECK(json_of(b.get("/api/attempts")).at("attempts").empty());  // s1's attempt is not s2's
    // the drawn exercise differs between students; each sees their own
    const json ea = json_of(a.get("/api/exercises")), eb = json_of(b.get("/api/exercises"));
    CHECK(ea.at("exercises").at(2).at("statement_latex") != eb.at("exercises").at(2).at("statement_latex"));
    CHECK(b.get("/teacher/attempts?student=s1")->status == 403);
    // the teacher answers nothing
    Browser t(c.port);
    t.login(c.teacher_path());
    CHECK(t.answer("q1", "1")->status == 403);
    CHECK(t.get("/api/attempts?student=zz")->status == 404);
    CHECK(json_of(t.get("/api/attempts?student=s1")).at("attempts").size() == 1);
    CHECK(json_of(t.get("/api/attempts")).at("attempts").size() == 1);
}

TEST_CASE("serve: /api/solution follows the after-attempt rule; the teacher sees any") {
    ServedCourse c("solution");
    Browser b(c.port);
    b.login(c.student_path(0));
    auto before = b.get("/api/solution/q1");
    REQUIRE(before);
    CHECK(before->status == 403);
    REQUIRE(b.answer("q1", "1")->status == 200);
    CHECK(b.get("/api/solution/q1")->status == 403);  // one attempt left, not right yet
    REQUIRE(b.answer("q1", "2+13i+8j+13k")->status == 200);
    const json sol = json_of(b.get("/api/solution/q1"));
    CHECK_FALSE(sol.at("steps").empty());
    CHECK(sol.at("steps").at(0).at("title").is_string());
    CHECK(sol.at("steps").at(0).at("latex").is_string());
    CHECK(sol.at("answer_latex").get<std::string>().find("13") != std::string::npos);
    Browser t(c.port);
    t.login(c.teacher_path());
    CHECK(t.get("/api/solution/q2?student=s2")->status == 200);
    CHECK(t.get("/api/solution/q2")->status == 400);
}

TEST_CASE("serve: solutions: never is 403 even after the last attempt") {
    std::string spec = hamilton::test::kServeSpec;
    spec.replace(spec.find("after-attempt"), 13, "never");
    ServedCourse c("never", {}, spec);
    Browser b(c.port);
    b.login(c.student_path(0));
    REQUIRE(b.answer("q1", "2+13i+8j+13k")->status == 200);
    CHECK(b.get("/api/solution/q1")->status == 403);
}

TEST_CASE("serve: the gradebook is the teacher's: student,name,total,max,<question ids…> in roster order") {
    ServedCourse c("gradebook");
    const auto r = gradebook_after_one_answer(c, 1);
    CHECK(r->get_header_value("Content-Type").rfind("text/csv", 0) == 0);
    CHECK(r->body ==
          "student,name,total,max,q1,q2.A,q2.B,q2.C,q2.area,q3\r\n"
          "s1,Ada Lovelace,0,3,0,0,0,0,0,0\r\n"
          "s2,Bob <b>Bold</b>,1,3,1,0,0,0,0,0\r\n"
          "s3,Cy,0,3,0,0,0,0,0,0\r\n");
}

TEST_CASE("serve: a roster with emails gives the gradebook its email column, as grade's (issue 24)") {
    ServedCourse c("gradebook-email", {}, hamilton::test::kServeSpec, "student,name,email\r\ns1,Ada Lovelace,ada@uni.example\r\ns2,Bo,\r\n");
    const auto r = gradebook_after_one_answer(c, 0);
    CHECK(r->body ==
          "student,name,email,total,max,q1,q2.A,q2.B,q2.C,q2.area,q3\r\n"
          "s1,Ada Lovelace,ada@uni.example,1,3,1,0,0,0,0,0\r\n"
          "s2,Bo,,0,3,0,0,0,0,0,0\r\n");
}

TEST_CASE("serve: malformed bodies and fields are 400; a 17 KiB body is 413") {
    ServedCourse c("bodies");
    Browser b(c.port);
    b.login(c.student_path(0));
    for (const std::string body : {"", "{", "[1,2]", R"({"question": 1, "answer": "1"})", R"({"question": "q1"})",
                                   "{\"question\": \"q1\", \"answer\": \"\xff\"}"}) {
        CAPTURE(body);
        auto r = b.post("/api/answer", body);
        REQUIRE(r);
        CHECK(r->status == 400);
        CHECK(json_of(r).at("error").is_string());
    }
    const std::string big = R"({"question": "q1", "answer": ")" + std::string(17 * 1024, '1') + "\"}";
    auto r = b.post("/api/answer", big);
    REQUIRE(r);
    CHECK(r->status == 413);
    CHECK(json_of(r).at("error").is_string());
    CHECK(json_of(b.get("/api/attempts")).at("attempts").empty());
    // the server keeps answering
    CHECK(b.get("/api/me")->status == 200);
}

TEST_CASE("serve: a session over its rate limit gets 429, and others are not slowed") {
    hamilton::server::ServerOptions o;
    o.session_rate = 1;
    o.session_burst = 10;
    ServedCourse c("rate", o);
    Browser a(c.port), other(c.port);
    a.login(c.student_path(0));  // /api/me: one request
    other.login(c.student_path(1));
    int ok = 0, limited = 0;
    for (int i = 0; i < 30; ++i) {
        auto r = a.get("/api/exercises");
        REQUIRE(r);
        if (r->status == 200) ++ok;
        else if (r->status == 429) ++limited;
    }
    CHECK(ok >= 9);
    CHECK(ok <= 11);  // 10 at once, less the one /api/me took, plus at most a refill or two
    CHECK(limited == 30 - ok);
    CHECK(a.get("/api/me")->status == 429);
    CHECK(json_of(a.get("/api/me")).at("error").is_string());
    // when to come back: one token a second here, so 1
    const auto refused = a.get("/api/me");
    REQUIRE(refused->status == 429);
    CHECK(refused->get_header_value("Retry-After") == "1");
    CHECK(other.get("/api/me")->status == 200);
    CHECK_FALSE(other.get("/api/me")->has_header("Retry-After"));
}

TEST_CASE("serve: /api/preview reads as check reads, says nothing about right or wrong, stores nothing") {
    ServedCourse c("preview");
    Browser b(c.port);
    b.login(c.student_path(0));
    const json p = json_of(b.post("/api/preview", R"({"question": "q1", "answer": "2+11i+16j-5k"})"));
    CHECK(p.at("readable") == true);
    const json check = json_of(b.answer("q1", "2+11i+16j-5k"));
    CHECK(p.at("parsed") == check.at("parsed"));
    CHECK(p.at("parsed_latex") == check.at("parsed_latex"));
    CHECK(p.at("message") == "");
    CHECK_FALSE(p.contains("correct"));
    const json bad = json_of(b.post("/api/preview", R"({"question": "q1", "answer": "2+*3"})"));
    CHECK(bad.at("readable") == false);
    CHECK(bad.at("message").get<std::string>().find("column") != std::string::npos);
    CHECK(json_of(b.get("/api/attempts")).at("attempts").size() == 1);
}

TEST_CASE("serve: answers like <script> and </textarea> come back escaped on the student's and the teacher's pages") {
    ServedCourse c("xss");
    Browser b(c.port), t(c.port);
    b.login(c.student_path(1));  // s2's name has markup too
    const std::string evil = "<script>alert(1)</script></textarea>\"'&";
    REQUIRE(b.answer("q1", evil)->status == 200);
    REQUIRE(b.answer("q3", "</textarea><img src=x onerror=alert(1)>")->status == 200);
    const std::string page = b.get("/")->body;
    CHECK(page.find("<script>alert") == std::string::npos);
    CHECK(page.find("</textarea>") == std::string::npos);
    CHECK(page.find("<img") == std::string::npos);
    CHECK(page.find("&lt;script&gt;alert(1)&lt;/script&gt;&lt;/textarea&gt;&quot;&#39;&amp;") != std::string::npos);
    CHECK(page.find("Bob &lt;b&gt;Bold&lt;/b&gt;") != std::string::npos);
    t.login(c.teacher_path());
    for (const std::string path : {"/", "/teacher/attempts?student=s2"}) {
        CAPTURE(path);
        const std::string tp = t.get(path)->body;
        CHECK(tp.find("<script>alert") == std::string::npos);
        CHECK(tp.find("<img") == std::string::npos);
        CHECK(tp.find("<b>Bold") == std::string::npos);
    }
    CHECK(t.get("/teacher/attempts?student=s2")->body.find("&lt;script&gt;") != std::string::npos);
    // the JSON carries the answer as typed; the script puts it in with textContent
    CHECK(json_of(b.get("/api/attempts")).at("attempts").at(0).at("answer") == evil);
}

TEST_CASE("serve: the teacher's attempts page says what the student was told and shows the reading typeset") {
    ServedCourse c("attempts-page");
    Browser b(c.port), t(c.port);
    b.login(c.student_path(0));
    const json wrong = json_of(b.answer("q1", "2+11i+16j-5k"));
    t.login(c.teacher_path());
    const std::string page = t.get("/teacher/attempts?student=s1")->body;
    // the message itself, its code beside it in brackets, not the code alone
    CHECK(page.find(hamilton::server::html_escape(wrong.at("message").get<std::string>())) != std::string::npos);
    CHECK(page.find("(" + wrong.at("feedback").at(0).get<std::string>() + ")") != std::string::npos);
    // the reading as the student saw it: LaTeX for the page's KaTeX to typeset
    CHECK(page.find("<span class=\"tex-math\">" + hamilton::server::html_escape(wrong.at("parsed_latex").get<std::string>()) +
                    "</span>") != std::string::npos);
}

TEST_CASE("serve: html_escape escapes markup and quotes and replaces invalid UTF-8") {
    using hamilton::server::html_escape;
    CHECK(html_escape("<a href=\"x\">'&'</a>") == "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;");
    CHECK(html_escape("π ≠ 3") == "π ≠ 3");
    CHECK(html_escape("a\xff" "b") == "a\xEF\xBF\xBD" "b");
    CHECK(html_escape(std::string("a\0b\x1b", 4)) == "ab");
}

TEST_CASE("serve: static files are KaTeX's and ours only") {
    ServedCourse c("static");
    Browser b(c.port);
    auto js = b.get("/static/app.js");
    REQUIRE(js);
    CHECK(js->status == 200);
    CHECK(b.get("/static/katex/katex.min.js")->status == 200);
    CHECK(b.get("/static/katex/fonts/KaTeX_Main-Regular.woff2")->status == 200);
    CHECK(b.get("/static/../CMakeLists.txt")->status == 404);
    CHECK(b.get("/static/%2e%2e/routes.cpp")->status == 404);
    CHECK(b.get("/static/katex/../../../../etc/passwd")->status == 404);
}
