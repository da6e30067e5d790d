// Reading the roster CSV through libcsv, every problem a one-line error with its line.
#include "common/roster.h"

#include <csv.h>

#include <fstream>
#include <sstream>
#include <unordered_map>

namespace hamilton {

namespace {

constexpr std::size_t kMaxIdLength = 64;
constexpr std::size_t kMaxCell = 1024;
constexpr std::size_t kMaxFileBytes = 8u << 20;

bool valid_utf8(const std::string& s) {
    std::size_t i = 0;
    while (i < s.size()) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        const int len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
        if (len == 0 || i + static_cast<std::size_t>(len) > s.size()) return false;
        unsigned cp = len == 1 ? c : len == 2 ? (c & 0x1fu) : len == 3 ? (c & 0x0fu) : (c & 0x07u);
        for (int k = 1; k < len; ++k) {
            const unsigned char cc = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
            if ((cc >> 6) != 0x2) return false;
            cp = (cp << 6) | (cc & 0x3fu);
        }
        // no overlong forms, no surrogates, nothing above U+10FFFF
        if ((len == 2 && cp < 0x80) || (len == 3 && cp < 0x800) || (len == 4 && cp < 0x10000) ||
            (cp >= 0xd800 && cp <= 0xdfff) || cp > 0x10ffff)
            return false;
        i += static_cast<std::size_t>(len);
    }
    return true;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

/// Collects libcsv's fields into rows, remembering each row's first line.
struct Rows {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::size_t> lines;
    std::vector<std::string> current;
    std::size_t line = 1, row_line = 1;
    bool too_long = false;

    static void on_field(void* s, std::size_t len, void* self) {
        auto* r = static_cast<Rows*>(self);
        if (len > kMaxCell) r->too_long = true;
        r->current.emplace_back(static_cast<const char*>(s), std::min(len, kMaxCell));
    }
    static void on_row(int, void* self) {
        auto* r = static_cast<Rows*>(self);
        r->rows.push_back(std::move(r->current));
        r->lines.push_back(r->row_line);
        r->current.clear();
    }
};

}  // namespace

std::vector<Student> parse_roster(const std::string& input, const std::string& file) {
    auto fail = [&](std::size_t line, const std::string& why) -> RosterError {
        return RosterError(file + ":" + std::to_string(line) + ": " + why);
    };
    std::string text = input;
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // a spreadsheet's BOM
    if (text.size() > kMaxFileBytes) throw fail(1, "the roster is larger than 8 MiB");

    csv_parser p;
    if (csv_init(&p, CSV_APPEND_NULL) != 0) throw RosterError(file + ": out of memory");
    Rows rows;
    // one line at a time, so that every row knows the line it started on
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        end = end == std::string::npos ? text.size() : end + 1;
        if (rows.current.empty() && p.pstate == 0) rows.row_line = rows.line;
        if (csv_parse(&p, text.data() + start, end - start, Rows::on_field, Rows::on_row, &rows) != end - start) {
            const std::string why = csv_strerror(csv_error(&p));
            csv_free(&p);
            throw fail(rows.line, why);
        }
        ++rows.line;
        start = end;
    }
    csv_fini(&p, Rows::on_field, Rows::on_row, &rows);
    csv_free(&p);
    if (rows.too_long) throw RosterError(file + ": a cell is longer than " + std::to_string(kMaxCell) + " characters");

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
