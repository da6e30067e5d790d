// A small CSV file (a roster, overrides) read whole through libcsv, each row with its line.
#pragma once

#include "common/error.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hamilton {

/// A CSV file that cannot be read at all: "R.csv:4: …" (exit status 2).
class CsvFileError : public Error {
public:
    explicit CsvFileError(const std::string& message) : Error(message, Status::usage) {}
    bool names_its_place() const override { return true; }
};

struct CsvTable {
    std::vector<std::vector<std::string>> rows;  ///< the header first
    std::vector<std::size_t> lines;              ///< the line each row begins on
};

/// The rows of `text` (RFC 4180, a UTF-8 BOM dropped, LF or CRLF). Throws CsvFileError
/// naming `file` and the line for a file over 8 MiB, a cell over 64 KiB or a malformed row.
CsvTable parse_csv_table(std::string text, const std::string& file);
/// The same for a file on disk ("cannot open" is a CsvFileError too).
CsvTable read_csv_table(const std::string& path);

}  // namespace hamilton
