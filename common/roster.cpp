// Reading the roster CSV through libcsv, every problem a one-line error with its line.
#include "common/roster.h"

#include "common/csv_table.h"
#include "common/text.h"

#include <fstream>
#include <sstream>
#include <unordered_map>

namespace hamilton {

namespace {

constexpr std::size_t kMaxIdLength = 64;

}  // namespace

std::vector<Student> parse_roster(const std::string& input, const std::string& file) {
    auto fail = [&](std::size_t line, const std::string& why) -> RosterError {
        return RosterError(file + ":" + std::to_string(line) + ": " + why);
    };
    CsvTable rows;
    try {
        rows = parse_csv_table(input, file);
    } catch (const CsvFileError& e) {
        throw RosterError(e.what());
    }
    if (rows.rows.empty()) throw fail(1, "the roster is empty: expected a header student,name");
    const std::vector<std::string>& header = rows.rows.front();
    int id_col = -1, name_col = -1, email_col = -1;
    for (std::size_t c = 0; c < header.size(); ++c) {
        const std::string h = trim(header[c]);
        int* slot = h == "student" ? &id_col : h == "name" ? &name_col : h == "email" ? &email_col : nullptr;
        if (!slot) throw fail(rows.lines.front(), "unknown column \"" + h + "\" in the header; expected student,name[,email]");
        if (*slot >= 0) throw fail(rows.lines.front(), "the column \"" + h + "\" appears twice in the header");
        *slot = static_cast<int>(c);
    }
    if (id_col < 0 || name_col < 0)
        throw fail(rows.lines.front(), "the header must have the columns student and name (and optionally email)");

    std::vector<Student> out;
    std::unordered_map<std::string, std::size_t> first_line;
    for (std::size_t r = 1; r < rows.rows.size(); ++r) {
        const auto& row = rows.rows[r];
        const std::size_t line = rows.lines[r];
        if (row.size() == 1 && trim(row[0]).empty()) continue;  // a blank line
        if (row.size() != header.size())
            throw fail(line, "expected " + std::to_string(header.size()) + " cells, found " + std::to_string(row.size()));
        for (const auto& cell : row)
            if (!valid_utf8(cell)) throw fail(line, "the row is not valid UTF-8");
        Student s;
        s.id = trim(row[static_cast<std::size_t>(id_col)]);
        s.name = trim(row[static_cast<std::size_t>(name_col)]);
        if (email_col >= 0) s.email = trim(row[static_cast<std::size_t>(email_col)]);
        if (s.id.empty()) throw fail(line, "the student id is empty");
        if (s.id.size() > kMaxIdLength) throw fail(line, "the student id is longer than " + std::to_string(kMaxIdLength) + " characters");
        for (unsigned char c : s.id)
            if (c < 0x20 || c == 0x7f) throw fail(line, "the student id has a control character");
        for (unsigned char c : s.name)
            if (c < 0x20 || c == 0x7f) throw fail(line, "the name has a control character");
        auto [it, fresh] = first_line.emplace(s.id, line);
        if (!fresh) throw fail(line, "duplicate student id \"" + s.id + "\" (first on line " + std::to_string(it->second) + ")");
        if (out.size() == kMaxStudents)
            throw fail(line, "more than " + std::to_string(kMaxStudents) + " students; split the class into several rosters");
        out.push_back(std::move(s));
    }
    if (out.empty()) throw fail(rows.lines.back(), "the roster lists no students");
    return out;
}

std::vector<Student> read_roster(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RosterError(path + ": cannot open the roster");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_roster(ss.str(), path);
}

}  // namespace hamilton
