// Shared helpers for the grader tests: reading the bank, building options, a key from solved families.
#pragma once

#include "families/family.h"
#include "families/grading_options.h"
#include "grader/check.h"

#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace hamilton::test {

/// "p=2+3i+k;q=4+2i+3j" → Params, in order.
inline Params params_of(const std::string& text) {
    Params out;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(';', start);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(start, end - start);
        const std::size_t eq = item.find('=');
        if (eq != std::string::npos) out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
        start = end + 1;
    }
    return out;
}

/// "auto", "exact", "numeric", "numeric:0.01", each optionally followed by ",partial".
inline GradingOptions options_of(std::string text) {
    GradingOptions o;
    if (auto comma = text.find(','); comma != std::string::npos) {
        o.partial_components = text.substr(comma + 1) == "partial";
        text = text.substr(0, comma);
    }
    if (auto colon = text.find(':'); colon != std::string::npos) {
        o.tolerance = std::stod(text.substr(colon + 1));
        text = text.substr(0, colon);
    }
    o.mode = grading_mode_from_name(text);
    return o;
}

/// Grades with a family found by name (fails the test when there is none).
inline Verdict grade(const std::string& family, const std::string& params, const std::string& typed,
                     const std::string& mode = "auto", const std::string& part = "") {
    const Family* f = find_family(family);
    REQUIRE_MESSAGE(f != nullptr, "no family " << family);
    return check_answer(*f, params_of(params), part, options_of(mode), typed);
}

inline std::string first_code(const Verdict& v) { return v.feedback.empty() ? std::string("(none)") : v.feedback[0]; }

inline std::string source_path(const std::string& relative) { return std::string(HAMILTON_SOURCE_DIR) + "/" + relative; }

/// One case of the grading bank, with its line in bank.tsv.
struct BankRow {
    std::size_t line;
    std::string family, params, part, mode, answer, code;
};

/// The data lines of a tab-separated file under tests/ (blank lines and '#' comments skipped),
/// each with its 1-based line number; fails the test unless every line has `columns` cells.
inline std::vector<std::pair<std::size_t, std::vector<std::string>>> read_tsv(const std::string& relative,
                                                                            std::size_t columns) {
    std::ifstream in(source_path(relative));
    REQUIRE_MESSAGE(in.good(), "cannot open " << relative);
    std::vector<std::pair<std::size_t, std::vector<std::string>>> rows;
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::size_t start = 0;
        for (;;) {
            const std::size_t tab = line.find('\t', start);
            cells.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
            if (tab == std::string::npos) break;
            start = tab + 1;
        }
        REQUIRE_MESSAGE(cells.size() == columns, relative << " line " << n << ": expected " << columns << " cells");
        rows.emplace_back(n, std::move(cells));
    }
    return rows;
}

/// The rows of tests/grader/bank.tsv: family, params, part, mode, typed answer, expected code.
inline std::vector<BankRow> read_bank() {
    std::vector<BankRow> rows;
    for (const auto& [n, c] : read_tsv("tests/grader/bank.tsv", 6)) rows.push_back({n, c[0], c[1], c[2], c[3], c[4], c[5]});
    return rows;
}

}  // namespace hamilton::test
