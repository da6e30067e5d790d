// The SQLite storage on its own: answers written concurrently (group commit) are all stored,
// numbered without gaps or repeats, within the attempt limit, and still there after reopening.
#include "../binary_runner.h"

#include "server/storage.h"

#include <doctest/doctest.h>

#include <atomic>
#include <map>
#include <set>
#include <thread>
#include <vector>

using hamilton::server::AttemptRecord;
using hamilton::server::StudentRecord;

namespace {

/// A fresh database with students s0…s(n-1).
std::unique_ptr<hamilton::server::Storage> fresh_db(const std::filesystem::path& file, int students) {
    auto db = hamilton::server::open_sqlite_storage(file.string());
    std::vector<StudentRecord> roster;
    for (int i = 0; i < students; ++i)
        roster.push_back({"s" + std::to_string(i), "Student " + std::to_string(i), 0, std::string(32, static_cast<char>(i))});
    db->create_course({"T", "{}", std::string(32, '\xff'), 0}, roster);
    return db;
}

AttemptRecord attempt(const std::string& student, const std::string& question, const std::string& typed) {
    AttemptRecord a;
    a.student = student;
    a.question = question;
    a.answer = typed;
    a.score = 1;
    return a;
}

}  // namespace

TEST_CASE("storage: many answers posted at once are all stored, each numbered once, and survive reopening") {
    const auto dir = hamilton::test::scratch("server", "storage-concurrent");
    const auto file = dir / "course.db";
    constexpr int kThreads = 24, kEach = 40;
    {
        auto db = fresh_db(file, kThreads);
        std::vector<std::thread> threads;
        std::atomic<int> wrong{0};
        for (int t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] {
                const std::string who = "s" + std::to_string(t);
                for (int i = 0; i < kEach; ++i) {
                    // two questions per student, so a batch mixes students and questions
                    const std::string q = i % 2 ? "q2" : "q1";
                    auto r = db->add_attempt(attempt(who, q, who + ":" + std::to_string(i)), std::nullopt,
                                             [](int n) { return 10.0 * n; });
                    if (!r || r->number != i / 2 + 1 || r->awarded != 10.0 * r->number || r->id <= 0) ++wrong;
                }
            });
        for (auto& th : threads) th.join();
        CHECK(wrong == 0);
    }
    // reopened: every answer is on disk, in each student's order, numbered 1, 2, … per question
    auto db = hamilton::server::open_sqlite_storage(file.string());
    const auto all = db->attempts("");
    REQUIRE(all.size() == static_cast<std::size_t>(kThreads * kEach));
    std::set<std::int64_t> ids;
    std::map<std::string, int> next_answer;
    std::map<std::pair<std::string, std::string>, int> next_number;
    for (const AttemptRecord& a : all) {
        ids.insert(a.id);
        CHECK(a.answer == a.student + ":" + std::to_string(next_answer[a.student]++));
        CHECK(a.number == ++next_number[{a.student, a.question}]);
    }
    CHECK(ids.size() == all.size());
    for (int t = 0; t < kThreads; ++t) CHECK(db->attempts("s" + std::to_string(t)).size() == static_cast<std::size_t>(kEach));
}

TEST_CASE("storage: concurrent answers to one question take exactly the attempts allowed, no more") {
    const auto dir = hamilton::test::scratch("server", "storage-limit");
    auto db = fresh_db(dir / "course.db", 1);
    constexpr int kThreads = 16, kEach = 10, kAllowed = 37;
    std::atomic<int> stored{0}, refused{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < kEach; ++i) {
                auto r = db->add_attempt(attempt("s0", "q1", std::to_string(t) + "/" + std::to_string(i)), kAllowed,
                                         [](int) { return 1.0; });
                if (r) ++stored;
                else ++refused;
            }
        });
    for (auto& th : threads) th.join();
    CHECK(stored == kAllowed);
    CHECK(refused == kThreads * kEach - kAllowed);
    const auto all = db->attempts("s0");
    REQUIRE(all.size() == static_cast<std::size_t>(kAllowed));
    for (std::size_t i = 0; i < all.size(); ++i) CHECK(all[i].number == static_cast<int>(i + 1));
}

TEST_CASE("storage: an attempt that cannot be stored fails alone; the others in its batch are stored") {
    const auto dir = hamilton::test::scratch("server", "storage-failure");
    auto db = fresh_db(dir / "course.db", 8);
    // "nobody" is not a student: the foreign key refuses that insert and only that one
    std::vector<std::thread> threads;
    std::atomic<int> failures{0}, stored{0};
    for (int t = 0; t < 8; ++t)
        threads.emplace_back([&, t] {
            for (int i = 0; i < 20; ++i) {
                const std::string who = i % 4 == 3 ? "nobody" : "s" + std::to_string(t);
                try {
                    if (db->add_attempt(attempt(who, "q1", "x"), std::nullopt, [](int) { return 0.0; })) ++stored;
                } catch (const hamilton::server::StorageError&) {
                    ++failures;
                }
            }
        });
    for (auto& th : threads) th.join();
    CHECK(failures == 8 * 5);
    CHECK(stored == 8 * 15);
    CHECK(db->attempts("").size() == static_cast<std::size_t>(8 * 15));
}

TEST_CASE("storage: late students are added after the others with the new key, all or nothing") {
    const auto file = hamilton::test::scratch("storage", "late") / "c.db";
    {
        auto db = fresh_db(file, 2);
        db->add_students("{\"late\":1}", {{"t1", "Late One", 3, std::string(32, 'a')}, {"t2", "Late Two", 4, std::string(32, 'b')}});
        // an id the course has: refused, and nothing of it written (neither t3 nor the key)
        CHECK_THROWS_AS(db->add_students("{\"late\":2}", {{"t3", "T3", 5, std::string(32, 'c')}, {"s0", "Again", 6, std::string(32, 'd')}}),
                        hamilton::server::StorageError);
    }
    auto db = hamilton::server::open_sqlite_storage(file.string());
    const std::vector<StudentRecord> all = db->students();
    REQUIRE(all.size() == 4);
    CHECK(all[0].id == "s0");
    CHECK(all[1].id == "s1");
    CHECK(all[2].id == "t1");
    CHECK(all[2].name == "Late One");
    CHECK(all[2].variant == 3);
    CHECK(all[2].token == std::string(32, 'a'));
    CHECK(all[3].id == "t2");
    CHECK(db->course()->key_json == "{\"late\":1}");
    CHECK(db->course()->teacher_token == std::string(32, '\xff'));
}

TEST_CASE("storage: late students need a course") {
    auto db = hamilton::server::open_sqlite_storage((hamilton::test::scratch("storage", "late-none") / "c.db").string());
    CHECK_THROWS_AS(db->add_students("{}", {{"t1", "T", 1, std::string(32, 'a')}}), hamilton::server::StorageError);
    CHECK(db->students().empty());
}

TEST_CASE("storage: the course database and its WAL files are readable by their owner only") {
    namespace fs = std::filesystem;
    const fs::path dir = hamilton::test::scratch("server", "storage-private");
    const fs::path file = dir / "course.db";
    const fs::perms owner = fs::perms::owner_read | fs::perms::owner_write;
    {
        auto db = fresh_db(file, 2);
        REQUIRE(db->add_attempt(attempt("s0", "q1", "1+i"), std::nullopt, [](int) { return 1.0; }));
        for (const char* suffix : {"", "-wal", "-shm"}) {
            const fs::path f = dir / (std::string("course.db") + suffix);
            INFO(f.string());
            REQUIRE(fs::exists(f));
            CHECK((fs::status(f).permissions() & fs::perms::all) == owner);
        }
    }
    // a database an older version left world-readable is taken back to 0600 when opened
    fs::permissions(file, owner | fs::perms::group_read | fs::perms::others_read);
    { auto reopened = hamilton::server::open_sqlite_storage(file.string()); }
    CHECK((fs::status(file).permissions() & fs::perms::all) == owner);
}
