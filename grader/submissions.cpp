// The submissions CSV streamed through libcsv, each answer graded as its row arrives.
#include "common/error.h"
#include "grader/grade.h"

#include "grader/cells.h"
#include "grader/follow_through.h"

#include "algebra/reader.h"
#include "families/family.h"

#include <csv.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace hamilton {

using nlohmann::ordered_json;

namespace {

constexpr std::size_t kChunk = 64 * 1024;
constexpr std::size_t kMaxCell = 64 * 1024;          // a longer cell makes its row a problem
constexpr std::size_t kMaxPendingField = 1 << 20;    // a quoted cell this long: a quote is missing
constexpr int kFieldBegun = 2;                        // libcsv's FIELD_BEGUN parser state

/// Where graded answers go as they are decided: collected into a GradeReport, or
/// written straight to a report CSV so memory does not grow with the rows.
class AnswerSink {
public:
    virtual ~AnswerSink() = default;
    virtual void student(std::size_t index, const std::string& name, const KeyVariant& kv) = 0;
    virtual void answer(std::size_t student, std::size_t question, GradedAnswer a) = 0;
    virtual void total(std::size_t student, double total, double max, std::size_t correct) = 0;
};

class Grading {
public:
    Grading(const AnswerKey& key, std::string file, AnswerSink& sink) : key_(key), file_(std::move(file)), sink_(sink) {
        memo_.resize(key.variants.size());
        for (std::size_t v = 0; v < key.variants.size(); ++v) memo_[v].resize(key.variants[v].questions.size());
        // a roster key lists every student, in class order, whether they answered or not
        for (const KeyStudent& ks : key.students) {
            const std::size_t vi = key.index.at(ks.variant);
            const KeyVariant& kv = key.variants[vi];
            student_index_.emplace(ks.id, students_.size());
            students_.push_back({ks.id, vi, std::vector<std::uint32_t>(kv.questions.size(), 0),
                                 std::vector<bool>(kv.questions.size(), false), 0, 0, {}});
            sink_.student(students_.size() - 1, ks.id, kv);
        }
    }

    // libcsv callbacks
    // (no exception may cross libcsv's C frames: the first one is kept and rethrown by rethrow())
    static void on_field(void* s, std::size_t len, void* self) {
        auto* g = static_cast<Grading*>(self);
        if (!g->error_) g->field(static_cast<const char*>(s), len);
    }
    static void on_row(int, void* self) {
        auto* g = static_cast<Grading*>(self);
        if (g->error_) return;
        try {
            g->row();
        } catch (...) {
            g->error_ = std::current_exception();
        }
    }
    void rethrow() const {
        if (error_) std::rethrow_exception(error_);
    }

    void field(const char* s, std::size_t len) {
        if (count_ < fields_.size()) {
            if (len > kMaxCell) {
                too_long_ = true;
                fields_[count_].clear();
            } else {
                fields_[count_].assign(s ? s : "", s ? len : 0);
            }
        }
        for (const char* p = s; p && (p = static_cast<const char*>(std::memchr(p, '\n', len - static_cast<std::size_t>(p - s)))); ++p)
            ++newlines_;
        ++count_;
    }

    void row() {
        const std::size_t start = line_ >= newlines_ ? line_ - newlines_ : 1;
        handle(start);
        count_ = 0;
        newlines_ = 0;
        too_long_ = false;
    }

    void set_line(std::size_t line) { line_ = line; }
    /// Drops a half-read row (after an unclosed quote), to read on from a later line.
    void drop_row() {
        count_ = 0;
        newlines_ = 0;
        too_long_ = false;
    }
    void report(std::size_t line, std::string reason) { problem(line, std::move(reason)); }
    bool header_seen() const { return header_seen_; }

    /// The unsubmitted questions of every student as `missing`, then the totals.
    std::vector<Problem> finish() {
        static const auto missing = std::make_shared<const Verdict>([] {
            Verdict v;
            v.feedback = {feedback::missing};
            v.message = "No answer was given.";
            return v;
        }());
        for (std::size_t si = 0; si < students_.size(); ++si) {
            Student& s = students_[si];
            const KeyVariant& kv = key_.variants[s.variant_index];
            follow_through_answers(kv, s.held);
            for (auto& [q, a] : s.held) {
                s.total += a.score;
                s.correct += a.verdict->correct ? 1 : 0;
                sink_.answer(si, q, std::move(a));
            }
            for (std::size_t q = 0; q < kv.questions.size(); ++q) {
                if (s.lines[q]) continue;
                GradedAnswer a;
                a.question = kv.questions[q].id;
                a.max = kv.questions[q].options.points;
                a.verdict = missing;
                sink_.answer(si, q, std::move(a));
            }
            double max = 0;
            for (const KeyQuestion& kq : kv.questions) max += kq.options.points;
            sink_.total(si, s.total, max, s.correct);
        }
        std::stable_sort(problems_.begin(), problems_.end(),
                         [](const Problem& a, const Problem& b) { return a.line < b.line; });
        return std::move(problems_);
    }

private:
    // Per student only what the totals and the missing answers need: O(questions), not O(rows).
    struct Student {
        std::string name;
        std::size_t variant_index = 0;
        std::vector<std::uint32_t> lines;  ///< per question: the line of the counted answer, 0 if none
        std::vector<bool> blank;           ///< per question: the counted answer was blank (a later one replaces it)
        double total = 0;
        std::size_t correct = 0;
        std::vector<std::pair<std::size_t, GradedAnswer>> held;  ///< follow-through answers, graded last
    };
    static constexpr std::size_t kMemoPerQuestion = 4096;  ///< distinct answers remembered per question

    void problem(std::size_t line, std::string reason) {
        Problem p;
        p.line = line;
        p.reason = std::move(reason);
        // what the row said, so the report can list it with its student
        if (col_student_ >= 0 && static_cast<std::size_t>(col_student_) < count_) p.student = trim(fields_[col_student_]);
        if (col_question_ >= 0 && static_cast<std::size_t>(col_question_) < count_) p.question = trim(fields_[col_question_]);
        if (col_answer_ >= 0 && static_cast<std::size_t>(col_answer_) < count_) p.answer = fields_[col_answer_];
        problems_.push_back(std::move(p));
    }

    /// One row of the file: the header, a blank line, or an answer to grade.
    void handle(std::size_t line) {
        if (!header_seen_) {
            header_seen_ = true;
            read_header(line);
            return;
        }
        if (count_ == 1 && trim(fields_[0]).empty()) return;  // a blank line
        if (std::optional<std::string> why = shape_problem()) {
            problem(line, std::move(*why));
            return;
        }
        const std::string student = trim(fields_[col_student_]);
        if (student.empty()) {
            problem(line, "no student named");
            return;
        }
        const KeyStudent* on_roster = key_.students.empty() ? nullptr : key_.student(student);
        if (!key_.students.empty() && !on_roster) {
            problem(line, "student " + quote_text(student) + " is not on the key's roster");
            return;
        }
        const std::optional<long> variant = variant_of(line, student, on_roster);
        if (!variant) return;
        const auto vit = key_.index.find(*variant);
        if (vit == key_.index.end()) {
            problem(line, fmt::format("variant {} is not in the key", *variant));
            return;
        }
        const std::size_t vi = vit->second;
        const std::optional<std::size_t> qi = question_of(key_.variants[vi], trim(fields_[col_question_]));
        if (!qi) {
            problem(line, fmt::format("question {} is not in variant {} of the key", quote_text(trim(fields_[col_question_])), *variant));
            return;
        }
        grade(line, student, on_roster, *variant, vi, *qi);
    }

    /// What is wrong with the row's shape, before any cell is read: its cell count, a cell's
    /// length, its encoding.
    std::optional<std::string> shape_problem() const {
        if (count_ != columns_) return fmt::format("expected {} cells ({}), found {}", columns_, header_text(), count_);
        if (too_long_) return std::string("a cell is longer than 64 KB");
        for (std::size_t i = 0; i < columns_; ++i)
            if (!valid_utf8(fields_[i])) return std::string("the row is not valid UTF-8 (save the file as UTF-8)");
        return std::nullopt;
    }

    /// The row's variant: its cell, or the roster's when the cell is empty; a problem (and
    /// nullopt) when it is no number or not the student's.
    std::optional<long> variant_of(std::size_t line, const std::string& student, const KeyStudent* on_roster) {
        const std::string variant_text = col_variant_ >= 0 ? trim(fields_[col_variant_]) : std::string();
        if (variant_text.empty() && on_roster) return on_roster->variant;
        const bool digits = !variant_text.empty() && variant_text.size() <= 9 &&
                            std::all_of(variant_text.begin(), variant_text.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits) {
            problem(line, variant_text.empty() ? "no variant given" : "variant " + quote_text(variant_text) + " is not a variant number");
            return std::nullopt;
        }
        const long variant = std::strtol(variant_text.c_str(), nullptr, 10);
        if (on_roster && variant != on_roster->variant) {
            problem(line, fmt::format("variant {} is not {}'s: their sheet is variant {}", variant, quote_text(student),
                                      on_roster->variant));
            return std::nullopt;
        }
        return variant;
    }

    /// The question's index in the variant, its id matched exactly, else without case.
    static std::optional<std::size_t> question_of(const KeyVariant& kv, const std::string& question) {
        if (auto qit = kv.index.find(question); qit != kv.index.end()) return qit->second;
        const std::string lq = lower(question);
        for (std::size_t i = 0; i < kv.questions.size(); ++i)
            if (lower(kv.questions[i].id) == lq) return i;
        return std::nullopt;
    }

    /// The student the row is about, met for the first time or again. A roster names each
    /// student once; otherwise a student is a (student, variant) pair.
    std::size_t student_index(const std::string& student, const KeyStudent* on_roster, long variant, std::size_t vi) {
        const KeyVariant& kv = key_.variants[vi];
        std::string id = student;
        if (!on_roster) {
            id += '\x1f';
            id += std::to_string(variant);
        }
        auto [sit, fresh] = student_index_.try_emplace(std::move(id), students_.size());
        if (fresh) {
            students_.push_back({student, vi, std::vector<std::uint32_t>(kv.questions.size(), 0),
                                 std::vector<bool>(kv.questions.size(), false), 0, 0, {}});
            sink_.student(sit->second, student, kv);
        }
        return sit->second;
    }

    /// The verdict on one answer to question qi of variant vi, remembered for the next
    /// student who types the same.
    std::shared_ptr<const Verdict> verdict_of(std::size_t vi, std::size_t qi, const std::string& answer) {
        const KeyQuestion& kq = key_.variants[vi].questions[qi];
        auto& memo = memo_[vi][qi];
        if (auto mit = memo.find(answer); mit != memo.end()) return mit->second;
        auto verdict = std::make_shared<const Verdict>(check_answer(*kq.prepared, kq.options, answer));
        if (memo.size() < kMemoPerQuestion) memo.emplace(answer, verdict);
        return verdict;
    }

    /// The row's answer graded and given to the sink, or held for follow-through; a second
    /// answer to one question is a problem (a blank row never blocks a real answer: the first
    /// answer that says something counts).
    void grade(std::size_t line, const std::string& student, const KeyStudent* on_roster, long variant, std::size_t vi,
               std::size_t qi) {
        const std::size_t si = student_index(student, on_roster, variant, vi);
        Student& st = students_[si];
        const KeyQuestion& kq = key_.variants[vi].questions[qi];
        const std::string& answer = fields_[col_answer_];
        const bool blank_answer = trim(answer).empty();
        if (st.lines[qi]) {
            if (blank_answer) return;
            if (!st.blank[qi]) {
                problem(line, fmt::format("{} already answered {} (variant {}) on line {}: the first answer counts",
                                          quote_text(student), kq.id, variant, st.lines[qi]));
                return;
            }
        }
        st.blank[qi] = blank_answer;
        st.lines[qi] = static_cast<std::uint32_t>(std::min<std::size_t>(line, UINT32_MAX));
        GradedAnswer a;
        a.question = kq.id;
        a.answer = answer;
        a.max = kq.options.points;
        a.verdict = verdict_of(vi, qi, answer);
        a.score = a.verdict->score * a.max;
        a.line = line;
        if (kq.options.follow_through) {  // graded at the end, with the student's other parts
            st.held.emplace_back(qi, std::move(a));
            return;
        }
        st.total += a.score;
        st.correct += a.verdict->correct ? 1 : 0;
        sink_.answer(si, qi, std::move(a));
    }

    /// The header names the columns, in any order: student, question, answer, and variant
    /// (which a roster key does not need).
    void read_header(std::size_t line) {
        col_student_ = col_variant_ = col_question_ = col_answer_ = -1;
        bool ok = count_ >= 3 && count_ <= 4;
        for (std::size_t i = 0; ok && i < count_; ++i) {
            const std::string h = lower(trim(fields_[i]));
            int* slot = h == "student" ? &col_student_ : h == "variant" ? &col_variant_ : h == "question" ? &col_question_
                      : h == "answer" ? &col_answer_ : nullptr;
            if (!slot || *slot >= 0) ok = false;
            else *slot = static_cast<int>(i);
        }
        ok = ok && col_student_ >= 0 && col_question_ >= 0 && col_answer_ >= 0;
        if (ok && col_variant_ < 0 && key_.students.empty()) {
            throw InputError(fmt::format("{}: line {}: the header has no variant column, and the key has no roster to find "
                                         "each student's variant: expected student,variant,question,answer",
                                         file_, line));
        }
        if (!ok) {
            std::string found;
            for (std::size_t i = 0; i < std::min<std::size_t>(count_, fields_.size()); ++i) found += (i ? "," : "") + fields_[i];
            throw InputError(fmt::format("{}: line {}: the header must be student,variant,question,answer{}, found {}", file_,
                                         line, key_.students.empty() ? "" : " (or student,question,answer)",
                                         quote_text(found, 60)));
        }
        columns_ = count_;
    }
    std::string header_text() const { return col_variant_ >= 0 ? "student,variant,question,answer" : "student,question,answer"; }

    int col_student_ = -1, col_variant_ = -1, col_question_ = -1, col_answer_ = -1;
    std::size_t columns_ = 4;
    const AnswerKey& key_;
    std::string file_;
    std::vector<std::string> fields_ = std::vector<std::string>(5);
    std::size_t count_ = 0, newlines_ = 0, line_ = 1;
    bool too_long_ = false;
    bool header_seen_ = false;
    std::vector<Student> students_;
    std::unordered_map<std::string, std::size_t> student_index_;
    std::vector<std::vector<std::unordered_map<std::string, std::shared_ptr<const Verdict>>>> memo_;
    std::vector<Problem> problems_;
    std::exception_ptr error_;
    AnswerSink& sink_;
};

struct Parser {
    csv_parser p;
    Parser() {
        if (csv_init(&p, 0) != 0) throw SystemError("csv_init(): out of memory");
    }
    ~Parser() { csv_free(&p); }
    Parser(const Parser&) = delete;
    Parser& operator=(const Parser&) = delete;
};

}  // namespace

namespace {

/// Collects every answer in memory, each student's in the key's order (for --json).
class ReportCollector : public AnswerSink {
public:
    GradeReport report;
    void student(std::size_t index, const std::string& name, const KeyVariant& kv) override {
        if (report.students.size() <= index) report.students.resize(index + 1);
        report.students[index].student = name;
        report.students[index].variant = kv.variant;
        report.students[index].answers.resize(kv.questions.size());
    }
    void answer(std::size_t student, std::size_t question, GradedAnswer a) override {
        report.students[student].answers[question] = std::move(a);
    }
    void total(std::size_t student, double total, double max, std::size_t) override {
        report.students[student].total = total;
        report.students[student].max = max;
    }
};

std::vector<Problem> run_grading(const AnswerKey& key, std::istream& in, const std::string& file, AnswerSink& sink) {
    Grading g(key, file, sink);
    auto parser = std::make_unique<Parser>();
    std::vector<char> buffer(kChunk);
    std::size_t line = 1;
    bool first = true, ended_with_newline = false;
    // where the row being read began: an unclosed quote there is reported, and reading
    // resumes on the line after it (the file is seekable), so one bad row costs one row
    std::size_t row_line = 1;
    std::streamoff row_offset = 0;
    bool row_open = false;
    auto recover = [&](const std::string& why) {
        const std::size_t bad = row_line;
        in.clear();
        in.seekg(row_offset);
        std::string skipped;
        if (!in || !std::getline(in, skipped))
            throw InputError(fmt::format("{}: line {}: {}", file, bad, why));
        g.report(bad, why + "; the row was not graded");
        g.drop_row();
        parser = std::make_unique<Parser>();
        line = bad + 1;
        row_open = false;
        ended_with_newline = true;
    };
    for (;;) {
        bool restart = false;
        while (!restart && in) {
            const std::streamoff base = in.tellg();
            in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
            const std::size_t n = static_cast<std::size_t>(in.gcount());
            if (n == 0) break;
            const char* p = buffer.data();
            const char* end = p + n;
            if (first) {
                first = false;
                if (n >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
            }
            // fed line by line so that every row knows the line it ends on
            while (p < end) {
                const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
                const std::size_t len = nl ? static_cast<std::size_t>(nl - p + 1) : static_cast<std::size_t>(end - p);
                if (!row_open && parser->p.pstate == 0) {  // ROW_NOT_BEGUN: this line starts a row
                    row_line = line;
                    row_offset = base + (p - buffer.data());
                }
                g.set_line(line);
                if (csv_parse(&parser->p, p, len, Grading::on_field, Grading::on_row, &g) != len)
                    throw InputError(fmt::format("{}: line {}: {}", file, line, csv_strerror(csv_error(&parser->p))));
                g.rethrow();
                row_open = parser->p.pstate == kFieldBegun && parser->p.quoted;
                if (parser->p.entry_pos > kMaxPendingField) {
                    recover("a quoted cell runs on for more than 1 MB: a closing quote is probably missing");
                    restart = true;
                    break;
                }
                ended_with_newline = nl != nullptr;
                if (nl) ++line;
                p += len;
            }
        }
        if (restart) continue;
        if (in.bad()) throw InputError(file + ": read error");
        if (parser->p.pstate == kFieldBegun && parser->p.quoted) {
            recover("a quoted cell opened on this line is never closed");
            continue;
        }
        break;
    }
    const std::size_t last = ended_with_newline && line > 1 ? line - 1 : line;
    g.set_line(last);
    csv_fini(&parser->p, Grading::on_field, Grading::on_row, &g);
    g.rethrow();
    if (!g.header_seen())
        throw InputError(file + ": line 1: the file is empty; expected the header student,variant,question,answer");
    return g.finish();
}

}  // namespace

GradeReport grade_submissions(const AnswerKey& key, std::istream& in, const std::string& file) {
    ReportCollector collector;
    std::vector<Problem> problems = run_grading(key, in, file, collector);
    collector.report.problems = std::move(problems);
    for (StudentReport& st : collector.report.students) {
        if (const KeyStudent* ks = key.student(st.student)) {
            st.name = ks->name;
            st.email = ks->email;
        }
        for (GradedAnswer& a : st.answers)
            if (a.verdict && std::find(a.verdict->feedback.begin(), a.verdict->feedback.end(), feedback::undecided) !=
                                 a.verdict->feedback.end())
                a.status = RowStatus::review;
    }
    return std::move(collector.report);
}

GradeReport grade_submissions_file(const AnswerKey& key, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the submissions (" + std::strerror(errno) + ")");
    return grade_submissions(key, in, path);
}

}  // namespace hamilton
