// Per-exercise timing of solving rotation.point with every worked step, on the same exercises
// SymPy's baseline solved (../shared/bench/bench_gen_sympy.py writes them, with its own
// timings, to results/gen_sympy_TAG.json), so the two can be compared exercise by exercise.
//   bench_solve results/gen_sympy_TAG.json [REPEATS] [--json]
//   bench_solve --draw N [REPEATS] [--json]   (N exercises from the baseline's sets, seed 7)
// Each exercise is solved REPEATS times (default 3) and its median kept; the first solve of
// the run is a warm-up, as in the baseline.
#include "families/family.h"
#include "families/solution.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace {

struct Exercise {
    std::array<int, 3> point, axis;
    int deg;
};

std::string triple(const std::array<int, 3>& v) {
    return "(" + std::to_string(v[0]) + "," + std::to_string(v[1]) + "," + std::to_string(v[2]) + ")";
}

std::vector<Exercise> from_baseline(const std::string& path) {
    std::ifstream in(path);
    const auto j = nlohmann::json::parse(in);
    std::vector<Exercise> out;
    for (const auto& e : j.at("exercises"))
        out.push_back({e.at("point").get<std::array<int, 3>>(), e.at("axis").get<std::array<int, 3>>(), e.at("deg").get<int>()});
    return out;
}

/// The baseline's distribution: points in [-3, 3]³ \ {0}, its six axes and six angles.
std::vector<Exercise> drawn(int n) {
    const std::vector<std::array<int, 3>> axes = {{1, 1, 1}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}, {0, 1, 1}, {1, 2, 2}};
    const std::vector<int> angles = {30, 45, 60, 90, 120, 180};
    std::mt19937_64 rng(7);
    auto pick = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
    std::vector<Exercise> out;
    while (static_cast<int>(out.size()) < n) {
        Exercise e{{pick(-3, 3), pick(-3, 3), pick(-3, 3)}, axes[pick(0, 5)], angles[pick(0, 5)]};
        if (e.point != std::array<int, 3>{0, 0, 0}) out.push_back(e);
    }
    return out;
}

double median_of(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || (std::string(argv[1]) == "--draw" && argc < 3)) {
        std::cerr << "usage: bench_solve BASELINE.json [REPEATS] [--json] | bench_solve --draw N [REPEATS] [--json]\n";
        return 2;
    }
    const bool draw = std::string(argv[1]) == "--draw";
    const std::vector<Exercise> exercises = draw ? drawn(std::stoi(argv[2])) : from_baseline(argv[1]);
    const int at = draw ? 3 : 2;
    const int repeats = argc > at && std::string(argv[at]) != "--json" ? std::max(1, std::stoi(argv[at])) : 3;
    const bool json_out = std::string(argv[argc - 1]) == "--json";

    const hamilton::Family* family = hamilton::find_family("rotation.point");
    (void)family->solve({{"point", "(1,0,0)"}, {"axis", "(0,0,1)"}, {"angle", "90deg"}});  // warm-up, as the baseline
    std::vector<double> us;
    std::map<int, std::vector<double>> by_angle;
    std::size_t steps = 0;
    for (const Exercise& e : exercises) {
        const hamilton::Params params{{"point", triple(e.point)}, {"axis", triple(e.axis)}, {"angle", std::to_string(e.deg) + "deg"}};
        std::vector<double> runs;
        for (int r = 0; r < repeats; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            const hamilton::Solution s = family->solve(params);
            const auto t1 = std::chrono::steady_clock::now();
            runs.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
            steps = std::max(steps, s.steps.size());
        }
        us.push_back(median_of(runs));
        by_angle[e.deg].push_back(us.back());
    }
    const double total = std::accumulate(us.begin(), us.end(), 0.0);
    const double median = median_of(us), mean = total / static_cast<double>(us.size());
    nlohmann::json angles;
    for (const auto& [deg, v] : by_angle) angles[std::to_string(deg)] = median_of(v);
    if (json_out) {
        std::cout << nlohmann::json{{"tool", "hamilton"}, {"n", us.size()}, {"repeats", repeats}, {"median_us", median},
                                    {"mean_us", mean}, {"max_us", *std::max_element(us.begin(), us.end())},
                                    {"total_s", total / 1e6}, {"median_us_by_angle", angles}}
                         .dump()
                  << "\n";
    } else {
        std::cout << "hamilton solve rotation.point: " << us.size() << " exercises (up to " << steps
                  << " steps each): median " << median << " us, mean " << mean << " us; median by angle "
                  << angles.dump() << "\n";
    }
    return 0;
}
