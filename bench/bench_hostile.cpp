// How long the grader takes on hostile answers: every file given (a fuzz corpus, the
// regressions, a list of your own) is checked against each of the eight questions the
// reader harness uses (tests/fuzz/harness.h), and the slowest check per input is kept.
//   bench_hostile DIR_OR_FILE... [--top N]
// Times are CPU time of this thread (CLOCK_THREAD_CPUTIME_ID), so two fuzzers running beside
// it do not count; start-up of the binary is not included (about 12 ms, docs/HOSTILE-INPUT.md).
#include "../tests/fuzz/harness.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

double cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

struct Timing {
    std::string name;
    double ms = 0;            // the slowest of the eight checks
    std::size_t question = 0;  // which one
    std::string feedback;      // its first feedback code
};

void collect(const fs::path& p, std::vector<fs::path>& out) {
    if (fs::is_directory(p)) {
        for (const auto& e : fs::directory_iterator(p))
            if (e.is_regular_file()) out.push_back(e.path());
    } else {
        out.push_back(p);
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<fs::path> files;
    std::size_t top = 10;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--top" && i + 1 < argc) top = std::stoul(argv[++i]);
        else collect(a, files);
    }
    if (files.empty()) {
        std::cerr << "usage: bench_hostile DIR_OR_FILE... [--top N]\n";
        return 2;
    }
    std::sort(files.begin(), files.end());
    const auto& fixture = hamilton::fuzz::ReaderFixture::get();
    std::vector<Timing> timings;
    for (const fs::path& f : files) {
        std::ifstream in(f, std::ios::binary);
        std::stringstream buf;
        buf << in.rdbuf();
        const std::string answer = buf.str();
        Timing t;
        t.name = f.filename().string();
        for (std::size_t q = 0; q < fixture.questions.size(); ++q) {
            const double start = cpu_ms();
            const hamilton::Verdict v = hamilton::check_answer(*fixture.questions[q].prepared,
                                                               fixture.questions[q].options, answer);
            const double ms = cpu_ms() - start;
            if (ms > t.ms) t = {t.name, ms, q, v.feedback.empty() ? "" : v.feedback[0]};
        }
        timings.push_back(t);
    }
    std::sort(timings.begin(), timings.end(), [](const Timing& a, const Timing& b) { return a.ms > b.ms; });
    const auto at = [&](double fraction) { return timings[std::size_t(fraction * double(timings.size() - 1))].ms; };
    std::printf("%zu inputs x %zu questions; slowest check per input: median %.3f ms, 99th percentile %.2f ms, "
                "max %.2f ms\n",
                timings.size(), fixture.questions.size(), at(0.5), at(0.01), timings.front().ms);
    for (std::size_t i = 0; i < std::min(top, timings.size()); ++i)
        std::printf("%8.2f ms  question %zu  %-22s %s\n", timings[i].ms, timings[i].question,
                    timings[i].feedback.c_str(), timings[i].name.c_str());
}
