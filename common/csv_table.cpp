// Reading a whole small CSV file line by line through libcsv, so every row knows its line.
#include "common/csv_table.h"

#include <csv.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace hamilton {

namespace {

constexpr std::size_t kMaxFileBytes = 8u << 20;
constexpr std::size_t kMaxCell = 64u << 10;

struct Collector {
    CsvTable table;
    std::vector<std::string> current;
    std::size_t row_line = 1;
    bool too_long = false;

    static void on_field(void* s, std::size_t len, void* self) {
        auto* c = static_cast<Collector*>(self);
        if (len > kMaxCell) c->too_long = true;
        c->current.emplace_back(static_cast<const char*>(s), std::min(len, kMaxCell));
    }
    static void on_row(int, void* self) {
        auto* c = static_cast<Collector*>(self);
        c->table.rows.push_back(std::move(c->current));
        c->table.lines.push_back(c->row_line);
        c->current.clear();
    }
};

}  // namespace

CsvTable parse_csv_table(std::string text, const std::string& file) {
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // a spreadsheet's BOM
    if (text.size() > kMaxFileBytes) throw CsvFileError(file + ":1: the file is larger than 8 MiB");
    csv_parser p;
    if (csv_init(&p, CSV_APPEND_NULL) != 0) throw CsvFileError(file + ": out of memory");
    Collector c;
    std::size_t line = 1, start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        end = end == std::string::npos ? text.size() : end + 1;
        if (c.current.empty() && p.pstate == 0) c.row_line = line;  // this line starts a row
        if (csv_parse(&p, text.data() + start, end - start, Collector::on_field, Collector::on_row, &c) != end - start) {
            const std::string why = csv_strerror(csv_error(&p));
            csv_free(&p);
            throw CsvFileError(file + ":" + std::to_string(line) + ": " + why);
        }
        ++line;
        start = end;
    }
    csv_fini(&p, Collector::on_field, Collector::on_row, &c);
    csv_free(&p);
    if (c.too_long) throw CsvFileError(file + ": a cell is longer than 64 KiB");
    return std::move(c.table);
}

CsvTable read_csv_table(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CsvFileError(path + ": cannot open (" + std::strerror(errno) + ")");
    std::ostringstream ss;
    ss << in.rdbuf();
    return parse_csv_table(ss.str(), path);
}

}  // namespace hamilton
