// Per-check timing of the equivalence engine on the baseline corpus (../shared/bench/corpus.jsonl),
// the same lines `hamilton compare` reads: median, mean, p90, total and accuracy against the
// corpus's exact truth. Usage: bench_corpus CORPUS.jsonl [REPEATS] [--json]
#include "grader/compare.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: bench_corpus CORPUS.jsonl [REPEATS] [--json]\n";
        return 2;
    }
    const int repeats = argc > 2 && std::string(argv[2]) != "--json" ? std::stoi(argv[2]) : 3;
    const bool json_out = std::string(argv[argc - 1]) == "--json";
    std::ifstream in(argv[1]);
    std::vector<std::string> lines;
    std::vector<bool> truth;
    for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        const auto j = nlohmann::json::parse(line);
        // only the fields `compare` reads: the truth stays out of its input
        nlohmann::json q = {{"id", j["id"]}, {"kind", j["kind"]}, {"expected", j["expected"]}, {"answer", j["answer"]}};
        lines.push_back(q.dump());
        truth.push_back(j["equal"].get<bool>());
    }
    std::vector<double> us;
    std::size_t right = 0, errors = 0, false_pos = 0, false_neg = 0;
    for (int r = 0; r < repeats; ++r) {
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            const std::string out = hamilton::compare_line(lines[i]);
            const auto t1 = std::chrono::steady_clock::now();
            us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
            if (r > 0) continue;  // verdicts from the first pass; later passes only time
            const auto j = nlohmann::json::parse(out);
            if (!j.contains("equal")) {
                ++errors;
                continue;
            }
            const bool eq = j["equal"].get<bool>();
            if (eq == truth[i]) ++right;
            else if (eq) ++false_pos;
            else ++false_neg;
        }
    }
    std::vector<double> sorted = us;
    std::sort(sorted.begin(), sorted.end());
    const double total = std::accumulate(us.begin(), us.end(), 0.0);
    const double median = sorted[sorted.size() / 2], p90 = sorted[sorted.size() * 9 / 10];
    const double mean = total / static_cast<double>(us.size());
    const double accuracy = static_cast<double>(right) / static_cast<double>(lines.size());
    if (json_out) {
        std::cout << nlohmann::json{{"tool", "hamilton"}, {"n", lines.size()}, {"repeats", repeats},
                                    {"median_us", median}, {"mean_us", mean}, {"p90_us", p90},
                                    {"max_us", sorted.back()}, {"total_s", total / 1e6}, {"accuracy", accuracy},
                                    {"false_positives", false_pos}, {"false_negatives", false_neg}, {"errors", errors}}
                         .dump()
                  << "\n";
    } else {
        std::cout << "hamilton compare: " << lines.size() << " cases x " << repeats << ": median " << median
                  << " us, mean " << mean << " us, p90 " << p90 << " us, max " << sorted.back() << " us; accuracy "
                  << accuracy * 100 << "% (" << false_pos << " wrong accepted, " << false_neg << " right rejected, "
                  << errors << " errors)\n";
    }
    return 0;
}
