// Replays every checked-in fuzz input (tests/fuzz/corpus/*, and the minimal reproducers of
// every crash ever found in tests/fuzz/regressions/*) through the very functions the
// libFuzzer harnesses call (tests/fuzz/harness.h), in a fixed order. Each may end only in
// an allowed outcome; anything else fails here, in the ordinary (and the sanitizer) suite.
#include "../binary_runner.h"
#include "../fuzz/harness.h"
#include "../sanitized_build.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs(const std::string& harness,
                             std::initializer_list<const char*> rooms = {"corpus", "regressions"}) {
    std::vector<fs::path> out;
    for (const char* room : rooms) {
        const fs::path dir = fs::path(HAMILTON_SOURCE_DIR) / "tests/fuzz" / room / harness;
        REQUIRE_MESSAGE(fs::is_directory(dir), "no folder " << dir.string());
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

using Harness = hamilton::fuzz::Outcome (*)(const std::uint8_t*, std::size_t);

/// Every stored input of one harness: `stored` is how many the repository holds (corpus and
/// regressions), so a replay that silently finds fewer fails; both outcomes must occur.
void replay(const std::string& name, Harness h, std::size_t stored) {
    const auto files = inputs(name);
    CHECK(files.size() >= stored);
    std::size_t accepted = 0;
    double slowest = 0;
    std::string slowest_name;
    for (const fs::path& f : files) {
        const std::string data = hamilton::test::slurp(f);
        INFO("input: " << f.string());
        const auto start = std::chrono::steady_clock::now();
        hamilton::fuzz::Outcome outcome{};
        CHECK_NOTHROW(outcome = h(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()));
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        // libFuzzer ran with -timeout=1; a replay this slow is a hang in waiting
        CHECK(ms < 1000.0);
        if (ms > slowest) {
            slowest = ms;
            slowest_name = f.filename().string();
        }
        if (outcome == hamilton::fuzz::Outcome::accepted) ++accepted;
    }
    CHECK(accepted > 0);
    CHECK(accepted < files.size());
    MESSAGE(name << ": replayed " << files.size() << " inputs, " << accepted << " accepted; slowest "
                 << slowest << " ms (" << slowest_name << ")");
}

}  // namespace

TEST_CASE("fuzz corpus: reader + equivalence inputs end in a value or ReadError, and a sane verdict") {
    replay("reader", hamilton::fuzz::reader_one, 594);
}

TEST_CASE("fuzz corpus: spec inputs end in a sheet or SpecError") {
    replay("spec", hamilton::fuzz::spec_one, 490);
}

TEST_CASE("fuzz corpus: submissions CSV inputs end in a report or InputError, with no formula cells") {
    replay("csv", hamilton::fuzz::csv_one, 456);
}

TEST_CASE("fuzz corpus: a teacher's expressions end in a family or an error at a column of the text") {
    replay("expression", hamilton::fuzz::expression_one, 260);
}

// libFuzzer's timeout is wall-clock time under ASan, a coarse detector. The budget of
// docs/HOSTILE-INPUT.md (100 ms of the release build for any answer and question) is measured
// by bench/, side by side; here a tenfold bound catches a regression to seconds (a hang, a
// 9 s exponent) without failing on a busy machine.
TEST_CASE("fuzz regressions: every slow answer ever found is graded within a second against each of the eight questions") {
    const auto& fixture = hamilton::fuzz::ReaderFixture::get();
    double worst = 0;
    std::string worst_name;
    const auto slow_answers = inputs("reader", {"regressions"});
    CHECK(slow_answers.size() >= 21);  // as many as the repository holds
    for (const fs::path& f : slow_answers) {
        const std::string answer = hamilton::test::slurp(f);
        for (const auto& q : fixture.questions) {
            INFO("input: " << f.string());
            const auto start = std::chrono::steady_clock::now();
            const hamilton::Verdict v = hamilton::check_answer(*q.prepared, q.options, answer);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            CHECK(!v.feedback.empty());
            // under the sanitizers some of these take a second or two: bounded by the replay above
            if (!hamilton::test::kSanitized) CHECK(ms < 1000.0);
            if (ms > worst) worst = ms, worst_name = f.filename().string();
        }
    }
    CHECK(!worst_name.empty());
    MESSAGE("reader regressions: slowest check " << worst << " ms (" << worst_name << ")");
}
