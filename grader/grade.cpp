// Grading a class: key.json read and solved once, submissions streamed through libcsv, reports written.
#include "grader/grade.h"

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

std::string trim(std::string_view s) {
    std::size_t b = 0, e = s.size();
    while (b < e && (s[b] == ' ' || s[b] == '\t')) ++b;
    while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
    return std::string(s.substr(b, e - b));
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string quote_text(std::string_view s, std::size_t max = 40) {
    std::string out = "\"";
    if (s.size() > max) {
        out += std::string(s.substr(0, max));
        out += "…";
    } else {
        out += std::string(s);
    }
    return out + "\"";
}

[[noreturn]] void key_fail(const std::string& file, const std::string& field, const std::string& what) {
    throw InputError(file + ": " + field + ": " + what);
}

std::string json_type(const ordered_json& j) { return j.type_name(); }

std::string param_text(const ordered_json& v) {
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

GradingOptions read_grading(const ordered_json& q, const std::string& file, const std::string& path) {
    GradingOptions o;
    if (q.contains("points")) {
        const auto& p = q["points"];
        if (!p.is_number()) key_fail(file, path + ".points", points_problem(-1));
        if (const std::string why = points_problem(p.get<double>()); !why.empty()) key_fail(file, path + ".points", why);
        o.points = p.get<double>();
    }
    if (!q.contains("grading")) return o;
    const auto& g = q["grading"];
    if (!g.is_object()) key_fail(file, path + ".grading", "expected an object, found " + json_type(g));
    if (g.contains("mode")) {
        if (!g["mode"].is_string()) key_fail(file, path + ".grading.mode", "expected \"auto\", \"exact\" or \"numeric\"");
        try {
            o.mode = grading_mode_from_name(g["mode"].get<std::string>());
        } catch (const std::exception&) {
            key_fail(file, path + ".grading.mode",
                     "expected \"auto\", \"exact\" or \"numeric\", found " + quote_text(g["mode"].get<std::string>()));
        }
    }
    if (g.contains("tolerance") && !g["tolerance"].is_null()) {
        const auto& t = g["tolerance"];
        if (!t.is_number() || !(t.get<double>() > 0) || !std::isfinite(t.get<double>()))
            key_fail(file, path + ".grading.tolerance", "expected a positive number");
        o.tolerance = t.get<double>();
    }
    if (g.contains("partial") && !g["partial"].is_null()) {
        const auto& p = g["partial"];
        if (p.is_string() && p.get<std::string>() == "components") o.partial_components = true;
        else if (!(p.is_string() && p.get<std::string>() == "none") && !(p.is_boolean() && !p.get<bool>()))
            key_fail(file, path + ".grading.partial", "expected \"components\"");
    }
    if (g.contains("form") && !g["form"].is_null()) {
        const auto& f = g["form"];
        try {
            if (!f.is_string()) throw std::invalid_argument("form");
            o.form = answer_form_from_name(f.get<std::string>());
        } catch (const std::exception&) {
            key_fail(file, path + ".grading.form", "expected \"evaluated\", \"any\" or \"simplest\"");
        }
    }
    return o;
}

/// The expected value of a family-less question from its answer's kind and components.
Value value_from_answer(const ordered_json& a, const std::string& file, const std::string& path) {
    if (!a.is_object() || !a.contains("kind") || !a["kind"].is_string())
        key_fail(file, path + ".kind", "expected the answer's kind");
    Value v;
    try {
        v.kind = kind_from_name(a["kind"].get<std::string>());
    } catch (const std::exception&) {
        key_fail(file, path + ".kind", "unknown kind " + quote_text(a["kind"].get<std::string>()));
    }
    if (!a.contains("components") || !a["components"].is_array() ||
        a["components"].size() != component_count(v.kind))
        key_fail(file, path + ".components",
                 fmt::format("expected {} components for a {}", component_count(v.kind), kind_name(v.kind)));
    std::size_t i = 0;
    for (const auto& c : a["components"]) {
        const std::string field = fmt::format("{}.components[{}]", path, i++);
        if (!c.is_string() && !c.is_number()) key_fail(file, field, "expected an exact number as text");
        try {
            const Reading r = read_answer(param_text(c));
            if (r.value.kind != Kind::scalar) key_fail(file, field, "expected a real number");
            v.components.push_back(r.value.components.at(0));
        } catch (const ReadError& e) {
            key_fail(file, field, e.what());
        }
    }
    return v;
}

}  // namespace

const KeyVariant* AnswerKey::find(long variant) const {
    auto it = index.find(variant);
    return it == index.end() ? nullptr : &variants[it->second];
}

AnswerKey parse_key(const ordered_json& key, const std::string& file) {
    if (!key.is_object()) key_fail(file, "(top level)", "expected a JSON object, found " + json_type(key));
    if (!key.contains("format") || !key["format"].is_string() || key["format"].get<std::string>() != "hamilton-key/1")
        key_fail(file, "format",
                 key.contains("format") ? "expected \"hamilton-key/1\", found " + key["format"].dump()
                                        : "missing; expected \"hamilton-key/1\"");
    AnswerKey out;
    if (key.contains("title") && key["title"].is_string()) out.title = key["title"].get<std::string>();
    if (!key.contains("variants") || !key["variants"].is_array()) key_fail(file, "variants", "expected an array");
    std::size_t vi = 0;
    for (const auto& v : key["variants"]) {
        const std::string vpath = fmt::format("variants[{}]", vi++);
        if (!v.is_object()) key_fail(file, vpath, "expected an object");
        if (!v.contains("variant") || !v["variant"].is_number_integer())
            key_fail(file, vpath + ".variant", "expected a variant number");
        KeyVariant kv;
        kv.variant = v["variant"].get<long>();
        if (out.index.count(kv.variant)) key_fail(file, vpath + ".variant", fmt::format("variant {} appears twice", kv.variant));
        if (!v.contains("questions") || !v["questions"].is_array())
            key_fail(file, vpath + ".questions", "expected an array");
        std::size_t qi = 0;
        for (const auto& q : v["questions"]) {
            const std::string qpath = fmt::format("{}.questions[{}]", vpath, qi++);
            if (!q.is_object()) key_fail(file, qpath, "expected an object");
            if (!q.contains("id") || !q["id"].is_string() || q["id"].get<std::string>().empty())
                key_fail(file, qpath + ".id", "expected the question id");
            const std::string id = q["id"].get<std::string>();
            const GradingOptions options = read_grading(q, file, qpath);
            const bool has_parts = q.contains("parts");
            if (has_parts && (!q["parts"].is_object() || q["parts"].empty()))
                key_fail(file, qpath + ".parts", "expected an object of parts");
            if (!has_parts && !q.contains("answer"))
                key_fail(file, qpath, "expected \"answer\" or \"parts\"");

            // (part name, its answer object)
            std::vector<std::pair<std::string, const ordered_json*>> parts;
            if (has_parts)
                for (auto it = q["parts"].begin(); it != q["parts"].end(); ++it) parts.emplace_back(it.key(), &it.value());
            else
                parts.emplace_back("", &q["answer"]);

            const Family* family = nullptr;
            Params params;
            if (q.contains("family")) {
                if (!q["family"].is_string()) key_fail(file, qpath + ".family", "expected a family name");
                family = find_family(q["family"].get<std::string>());
                if (!family) key_fail(file, qpath + ".family", "unknown family " + quote_text(q["family"].get<std::string>()));
                if (q.contains("params")) {
                    if (!q["params"].is_object()) key_fail(file, qpath + ".params", "expected an object");
                    for (auto it = q["params"].begin(); it != q["params"].end(); ++it)
                        params.emplace_back(it.key(), param_text(it.value()));
                }
                const auto infos = family->params();
                for (const auto& [name, value] : params) {
                    const auto info = std::find_if(infos.begin(), infos.end(), [&n = name](const ParamInfo& i) { return i.name == n; });
                    if (info == infos.end())
                        key_fail(file, qpath + ".params." + name,
                                 fmt::format("{} has no parameter {}", family->name(), quote_text(name)));
                    // values are read here (cheaply) since a key with answers is not re-solved
                    try {
                        if (info->type == ParamType::arg_range) arg_range_from_text(value);
                        else read_answer(value);
                    } catch (const ReadError& e) {
                        key_fail(file, qpath + ".params." + name, unreadable_message(e.column(), e.what()));
                    } catch (const std::exception& e) {
                        key_fail(file, qpath + ".params." + name, e.what());
                    }
                }
                for (const auto& info : infos)
                    if (info.default_text.empty() &&
                        std::none_of(params.begin(), params.end(), [&](const auto& p) { return p.first == info.name; }))
                        key_fail(file, qpath + ".params." + info.name, "missing");
            }
            for (const auto& [part, answer] : parts) {
                KeyQuestion kq;
                kq.id = part.empty() ? id : id + "." + part;
                kq.options = options;
                if (has_parts) {
                    kq.options.points = options.points / static_cast<double>(parts.size());
                    if (answer->is_object() && answer->contains("points")) {
                        const auto& pp = (*answer)["points"];
                        const std::string why = pp.is_number() ? points_problem(pp.get<double>()) : points_problem(-1);
                        if (!why.empty()) key_fail(file, qpath + ".parts." + part + ".points", why);
                        kq.options.points = pp.get<double>();
                    }
                }
                const std::string apath = has_parts ? qpath + ".parts." + part : qpath + ".answer";
                if (family) {
                    // the key's answer is read when it can be (no solve needed); else the exercise is solved
                    std::optional<Value> given;
                    try {
                        Value v = value_from_answer(*answer, file, apath);
                        if (v.kind == family->part_kind(part)) given = std::move(v);
                    } catch (const std::exception&) {
                    }
                    try {
                        kq.prepared = given ? prepare_question(*family, params, part, *given)
                                            : prepare_question(*family, params, part);
                    } catch (const ParamError& e) {
                        key_fail(file, qpath + ".params." + e.param(), e.what());
                    } catch (const std::out_of_range&) {
                        key_fail(file, apath, fmt::format("{} has no part {}", family->name(), quote_text(part)));
                    } catch (const std::exception& e) {
                        key_fail(file, qpath, e.what());
                    }
                } else {
                    kq.prepared = prepare_value(value_from_answer(*answer, file, apath));
                }
                if (kv.index.count(kq.id)) key_fail(file, qpath + ".id", "question " + quote_text(kq.id) + " appears twice");
                kv.index.emplace(kq.id, kv.questions.size());
                kv.questions.push_back(std::move(kq));
            }
        }
        out.index.emplace(kv.variant, out.variants.size());
        out.variants.push_back(std::move(kv));
    }
    return out;
}

AnswerKey load_key(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the key (" + std::strerror(errno) + ")");
    ordered_json j;
    try {
        j = ordered_json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw InputError(fmt::format("{}: byte {}: not valid JSON", path, e.byte));
    }
    return parse_key(j, path);
}

// ---------------------------------------------------------------- UTF-8 and CSV cells

bool valid_utf8(std::string_view s) {
    const auto* p = reinterpret_cast<const unsigned char*>(s.data());
    const auto* end = p + s.size();
    while (p < end) {
        const unsigned char c = *p;
        if (c < 0x80) {
            ++p;
            continue;
        }
        int n;
        std::uint32_t cp;
        if ((c & 0xE0) == 0xC0) n = 1, cp = c & 0x1F;
        else if ((c & 0xF0) == 0xE0) n = 2, cp = c & 0x0F;
        else if ((c & 0xF8) == 0xF0) n = 3, cp = c & 0x07;
        else return false;
        if (end - p <= n) return false;
        for (int i = 1; i <= n; ++i) {
            if ((p[i] & 0xC0) != 0x80) return false;
            cp = (cp << 6) | (p[i] & 0x3F);
        }
        static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
        if (cp < kMin[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
        p += n + 1;
    }
    return true;
}

std::string csv_cell(const std::string& s) {
    std::string v = s;
    if (!v.empty() && std::strchr("=+-@\t\r", v[0])) v.insert(v.begin(), '\'');
    const bool quote = v.find_first_of(",\"\r\n") != std::string::npos || (!v.empty() && (v.front() == ' ' || v.back() == ' '));
    if (!quote) return v;
    std::string out = "\"";
    for (char c : v) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

std::string format_score(double x) {
    if (!std::isfinite(x)) return "0";
    const double r = std::round(x);
    if (std::fabs(x - r) < 1e-9) return fmt::format("{}", static_cast<long long>(r));
    std::string s = fmt::format("{:.4f}", x);
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
}

// ---------------------------------------------------------------- the submissions

namespace {

/// Grades rows as libcsv hands them over; memory holds only the graded answers.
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
        double total = 0;
        std::size_t correct = 0;
    };
    static constexpr std::size_t kMemoPerQuestion = 4096;  ///< distinct answers remembered per question

    void problem(std::size_t line, std::string reason) { problems_.push_back({line, std::move(reason)}); }

    void handle(std::size_t line) {
        if (!header_seen_) {
            header_seen_ = true;
            static const char* names[] = {"student", "variant", "question", "answer"};
            bool ok = count_ == 4;
            for (std::size_t i = 0; ok && i < 4; ++i) ok = lower(trim(fields_[i])) == names[i];
            if (!ok) {
                std::string found;
                for (std::size_t i = 0; i < std::min<std::size_t>(count_, fields_.size()); ++i)
                    found += (i ? "," : "") + fields_[i];
                throw InputError(fmt::format("{}: line {}: the header must be student,variant,question,answer, found {}",
                                             file_, line, quote_text(found, 60)));
            }
            return;
        }
        if (count_ == 1 && trim(fields_[0]).empty()) return;  // a blank line
        if (count_ != 4) {
            problem(line, fmt::format("expected 4 cells (student,variant,question,answer), found {}", count_));
            return;
        }
        if (too_long_) {
            problem(line, "a cell is longer than 64 KB");
            return;
        }
        for (std::size_t i = 0; i < 4; ++i)
            if (!valid_utf8(fields_[i])) {
                problem(line, "the row is not valid UTF-8 (save the file as UTF-8)");
                return;
            }
        const std::string student = trim(fields_[0]);
        const std::string variant_text = trim(fields_[1]);
        const std::string question = trim(fields_[2]);
        if (student.empty()) {
            problem(line, "no student named");
            return;
        }
        long variant = 0;
        {
            const bool digits = !variant_text.empty() && variant_text.size() <= 9 &&
                                std::all_of(variant_text.begin(), variant_text.end(),
                                            [](char c) { return c >= '0' && c <= '9'; });
            if (!digits) {
                problem(line, "variant " + quote_text(variant_text) + " is not a variant number");
                return;
            }
            variant = std::strtol(variant_text.c_str(), nullptr, 10);
        }
        const auto vit = key_.index.find(variant);
        if (vit == key_.index.end()) {
            problem(line, fmt::format("variant {} is not in the key", variant));
            return;
        }
        const std::size_t vi = vit->second;
        const KeyVariant& kv = key_.variants[vi];
        std::size_t qi = kv.questions.size();
        if (auto qit = kv.index.find(question); qit != kv.index.end()) {
            qi = qit->second;
        } else {
            const std::string lq = lower(question);
            for (std::size_t i = 0; i < kv.questions.size(); ++i)
                if (lower(kv.questions[i].id) == lq) {
                    qi = i;
                    break;
                }
        }
        if (qi == kv.questions.size()) {
            problem(line, fmt::format("question {} is not in variant {} of the key", quote_text(question), variant));
            return;
        }

        std::string id = student;
        id += '\x1f';
        id += std::to_string(variant);
        auto [sit, fresh] = student_index_.try_emplace(std::move(id), students_.size());
        if (fresh) {
            students_.push_back({student, vi, std::vector<std::uint32_t>(kv.questions.size(), 0), 0, 0});
            sink_.student(sit->second, student, kv);
        }
        Student& st = students_[sit->second];
        if (st.lines[qi]) {
            // streamed reports cannot take a row back, so the first answer is the one that counts
            problem(line, fmt::format("{} already answered {} (variant {}) on line {}: the first answer counts",
                                      quote_text(student), kv.questions[qi].id, variant, st.lines[qi]));
            return;
        }

        const std::string& answer = fields_[3];
        const KeyQuestion& kq = kv.questions[qi];
        auto& memo = memo_[vi][qi];
        std::shared_ptr<const Verdict> verdict;
        if (auto mit = memo.find(answer); mit != memo.end()) {
            verdict = mit->second;
        } else {
            verdict = std::make_shared<const Verdict>(check_answer(*kq.prepared, kq.options, answer));
            if (memo.size() < kMemoPerQuestion) memo.emplace(answer, verdict);
        }
        st.lines[qi] = static_cast<std::uint32_t>(std::min<std::size_t>(line, UINT32_MAX));
        GradedAnswer a;
        a.question = kq.id;
        a.answer = answer;
        a.max = kq.options.points;
        a.score = verdict->score * a.max;
        a.line = line;
        a.verdict = std::move(verdict);
        st.total += a.score;
        st.correct += a.verdict->correct ? 1 : 0;
        sink_.answer(sit->second, qi, std::move(a));
    }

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
        if (csv_init(&p, 0) != 0) throw std::runtime_error("csv_init(): out of memory");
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

std::string csv_row(const std::string& student, long variant, const GradedAnswer& a) {
    std::string codes;
    for (const auto& c : a.verdict->feedback) codes += (codes.empty() ? "" : ";") + c;
    return csv_cell(student) + ',' + std::to_string(variant) + ',' + csv_cell(a.question) + ',' + csv_cell(a.answer) +
           ',' + format_score(a.score) + ',' + format_score(a.max) + ',' + (a.verdict->correct ? "true" : "false") + ',' +
           csv_cell(codes) + ',' + csv_cell(a.verdict->message) + "\r\n";
}

std::string csv_total_row(const std::string& student, long variant, double total, double max, std::size_t correct) {
    return csv_cell(student) + ',' + std::to_string(variant) + ",TOTAL,," + format_score(total) + ',' +
           format_score(max) + ',' + std::to_string(correct) + ",,\r\n";
}

constexpr const char* kReportHeader = "student,variant,question,answer,score,max,correct,feedback,message\r\n";

/// Writes each answer's row the moment it is graded; the unsubmitted answers and the
/// totals follow at the end. Memory: the student list, not the rows.
class CsvStreamer : public AnswerSink {
public:
    explicit CsvStreamer(std::ostream& out) : out_(out) { out_ << kReportHeader; }
    std::size_t students = 0;
    void student(std::size_t index, const std::string& name, const KeyVariant& kv) override {
        if (names_.size() <= index) names_.resize(index + 1);
        names_[index] = {name, kv.variant};
        students = names_.size();
    }
    void answer(std::size_t student, std::size_t, GradedAnswer a) override {
        out_ << csv_row(names_[student].first, names_[student].second, a);
    }
    void total(std::size_t student, double total, double max, std::size_t correct) override {
        out_ << csv_total_row(names_[student].first, names_[student].second, total, max, correct);
    }

private:
    std::ostream& out_;
    std::vector<std::pair<std::string, long>> names_;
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
    return std::move(collector.report);
}

StreamSummary grade_submissions_to_csv(const AnswerKey& key, const std::string& submissions, std::ostream& out) {
    std::ifstream in(submissions, std::ios::binary);
    if (!in) throw InputError(submissions + ": cannot open the submissions (" + std::strerror(errno) + ")");
    CsvStreamer streamer(out);
    StreamSummary summary;
    summary.problems = run_grading(key, in, submissions, streamer);
    summary.students = streamer.students;
    return summary;
}

GradeReport grade_submissions_file(const AnswerKey& key, const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the submissions (" + std::strerror(errno) + ")");
    return grade_submissions(key, in, path);
}

// ---------------------------------------------------------------- the reports

void write_report_csv(const GradeReport& report, std::ostream& out) {
    out << kReportHeader;
    for (const StudentReport& s : report.students) {
        std::size_t correct = 0;
        for (const GradedAnswer& a : s.answers) {
            if (a.verdict->correct) ++correct;
            out << csv_row(s.student, s.variant, a);
        }
        out << csv_total_row(s.student, s.variant, s.total, s.max, correct);
    }
}

void write_report_file(const GradeReport& report, const std::string& path) {
    write_file_atomically(path, [&](std::ostream& out) { write_report_csv(report, out); });
}

namespace {
ordered_json number(double x) {
    const double r = std::round(x);
    if (std::fabs(x - r) < 1e-9 && std::fabs(r) < 9e15) return static_cast<long long>(r);
    return std::round(x * 1e6) / 1e6;
}
}  // namespace

ordered_json report_json(const GradeReport& report) {
    ordered_json students = ordered_json::array();
    for (const StudentReport& s : report.students) {
        ordered_json answers = ordered_json::array();
        for (const GradedAnswer& a : s.answers)
            answers.push_back({{"question", a.question},
                               {"answer", a.answer},
                               {"score", number(a.score)},
                               {"max", number(a.max)},
                               {"correct", a.verdict->correct},
                               {"feedback", a.verdict->feedback},
                               {"message", a.verdict->message},
                               {"parsed", a.verdict->parsed}});
        students.push_back({{"student", s.student},
                            {"variant", s.variant},
                            {"total", number(s.total)},
                            {"max", number(s.max)},
                            {"answers", std::move(answers)}});
    }
    ordered_json problems = ordered_json::array();
    for (const Problem& p : report.problems) problems.push_back({{"line", p.line}, {"reason", p.reason}});
    return {{"students", std::move(students)}, {"problems", std::move(problems)}};
}

}  // namespace hamilton
