// The answer key made ready for grading: each question of a SheetKey (key/sheet_key.h)
// prepared once, with its share of the points.
#include "grader/grade.h"

#include "families/family.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace hamilton {

using nlohmann::ordered_json;

namespace {

[[noreturn]] void key_fail(const std::string& file, const std::string& field, const std::string& what) {
    throw InputError::in_key(file, field, what);
}

/// One part's question, ready to grade: the family's, against the key's value when it has
/// one of the part's kind (no solve needed), else solved again; without a family, the value.
std::shared_ptr<const PreparedQuestion> prepared(const SheetKey::Question& q, const SheetKey::Part& p, const std::string& file) {
    const std::string& part = p.answer.part;
    const std::string field = q.single ? q.where + ".answer" : q.where + ".parts." + part;
    if (!q.family) return prepare_value(p.answer.value);
    try {
        return p.known ? prepare_question(*q.family, q.params, part, p.answer.value) : prepare_question(*q.family, q.params, part);
    } catch (const ParamError& e) {
        key_fail(file, q.where + ".params." + e.param(), e.what());
    } catch (const LookupError&) {
        key_fail(file, field, fmt::format("{} has no part {}", q.family->name(), quote_text(part)));
    } catch (const Error& e) {
        key_fail(file, q.where, e.what());
    }
}

KeyVariant prepared_variant(const SheetKey::Variant& v, const std::string& file) {
    KeyVariant kv;
    kv.variant = v.number;
    for (const SheetKey::Question& q : v.questions)
        for (const SheetKey::Part& p : q.parts) {
            KeyQuestion kq;
            kq.exercise = q.id;
            kq.part = p.answer.part;
            kq.id = kq.part.empty() ? q.id : q.id + "." + kq.part;
            kq.options = q.options;
            if (!q.single) kq.options.points = p.points ? *p.points : q.options.points / static_cast<double>(q.parts.size());
            kq.prepared = prepared(q, p, file);
            kv.index.emplace(kq.id, kv.questions.size());
            kv.questions.push_back(std::move(kq));
        }
    return kv;
}

}  // namespace

const KeyVariant* AnswerKey::find(long variant) const {
    auto it = index.find(variant);
    return it == index.end() ? nullptr : &variants[it->second];
}

const KeyStudent* AnswerKey::student(const std::string& id) const {
    auto it = student_index.find(id);
    return it == student_index.end() ? nullptr : &students[it->second];
}

AnswerKey prepare_key(const SheetKey& key, const std::string& file) {
    AnswerKey out;
    out.title = key.title;
    for (const SheetKey::Variant& v : key.variants) {
        out.index.emplace(v.number, out.variants.size());
        out.variants.push_back(prepared_variant(v, file));
    }
    for (const KeyStudent& s : key.students) {
        out.student_index.emplace(s.id, out.students.size());
        out.students.push_back(s);
    }
    return out;
}

AnswerKey parse_key(const ordered_json& key, const std::string& file) { return prepare_key(read_key(key, file), file); }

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

}  // namespace hamilton
