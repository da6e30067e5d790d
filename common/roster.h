// The class list: who the students are, read from a roster CSV (student,name[,email]).
#pragma once

#include "common/error.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hamilton {

struct Student {
    std::string id;     ///< the `student` column: unique, non-empty, as the submissions spell it
    std::string name;   ///< printed on the student's sheet
    std::string email;  ///< optional
};

/// A roster that cannot be used: "R.csv:4: duplicate student id \"s1\" (first on line 2)".
class RosterError : public Error {
public:
    explicit RosterError(const std::string& message) : Error(message, Status::usage) {}
    bool names_its_place() const override { return true; }
};

/// The most students one roster may list: each gets a solved sheet (and a PDF).
inline constexpr std::size_t kMaxStudents = 2000;

/// Reads a roster (RFC 4180, UTF-8, optional BOM, LF or CRLF): a header with `student` and
/// `name` (and optionally `email`) in any order, then one row per student, in class order.
/// Blank lines are skipped. Throws RosterError naming the file and line for a missing
/// column, an empty or duplicate id, an id longer than 64 characters or with control
/// characters, a row with the wrong number of cells, invalid UTF-8, more than kMaxStudents.
std::vector<Student> read_roster(const std::string& path);
/// The same from text already read; `file` names it in messages.
std::vector<Student> parse_roster(const std::string& text, const std::string& file);

}  // namespace hamilton
