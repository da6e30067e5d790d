// A peer's own fixtures: the constant rows of STACK's answer tests, each decided right or refused.
#include <doctest/doctest.h>

#include "grader/compare.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using nlohmann::json;

namespace {

struct Row {
    std::string id, teacher, student, truth;
};

std::vector<Row> stack_rows() {
    std::ifstream in(std::string(HAMILTON_SOURCE_DIR) + "/tests/grader/stack_constants.tsv");
    REQUIRE(in.good());
    std::vector<Row> rows;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) {
            header = false;
            continue;
        }
        std::vector<std::string> f;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, '\t');) f.push_back(cell);
        REQUIRE(f.size() >= 6);
        rows.push_back({f[0], f[2], f[3], f[5]});
    }
    return rows;
}

}  // namespace

TEST_CASE("STACK's constant fixtures: no row decided wrongly; the ones not decided are the known refusals") {
    // Refused: notations outside this subject (cot, sinh, log, !), a fractional power of a
    // negative number (principal value non-real), a 30th root, 0^0.
    const std::set<std::string> not_decided = {"s022", "s023", "s027", "s028", "s029", "s033", "s067"};
    const std::vector<Row> rows = stack_rows();
    CHECK(rows.size() == 239);
    int right = 0, wrong = 0;
    std::set<std::string> open;
    for (const Row& r : rows) {
        json line = {{"id", r.id}, {"kind", "complex"}, {"expected", r.teacher}, {"answer", r.student}};
        const json out = json::parse(hamilton::compare_line(line.dump()));
        CAPTURE(r.id);
        CAPTURE(r.student);
        if (out.contains("error") || out["equal"].is_null()) {
            open.insert(r.id);
            continue;
        }
        const bool said_equal = out["equal"].get<bool>();
        if (said_equal == (r.truth == "equal")) {
            ++right;
        } else {
            ++wrong;
            FAIL_CHECK("decided wrongly: " << r.id << " " << r.teacher << " vs " << r.student << " (truth " << r.truth << ")");
        }
    }
    MESSAGE(rows.size() << " STACK rows: " << right << " decided right, " << wrong << " wrongly, " << open.size()
                        << " refused or undecided");
    CHECK(wrong == 0);
    CHECK(open == not_decided);
    CHECK(right == 232);
}
