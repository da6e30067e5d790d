// The answer key: key.json read, checked field by field, and its questions prepared once.
#include "grader/grade.h"

#include "grader/cells.h"

#include "algebra/reader.h"
#include "families/family.h"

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

[[noreturn]] void key_fail(const std::string& file, const std::string& field, const std::string& what) {
    throw InputError(file + ": " + field + ": " + what);
}

std::string json_type(const ordered_json& j) { return j.type_name(); }

}  // namespace

std::string json_text(const ordered_json& v) {
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

namespace {

/// A question's points and `grading` object, each option read by the one reader of options
/// (families/grading_options.h); a null option is left at its default.
GradingOptions read_grading(const ordered_json& q, const std::string& file, const std::string& path) {
    GradingOptions o;
    const auto set = [&](const std::string& name, const ordered_json& v, const std::string& field) {
        if (v.is_null()) return;
        if (auto why = set_grading_option(o, name, json_text(v))) key_fail(file, field, *why);
    };
    if (q.contains("points")) set("points", q["points"], path + ".points");
    if (!q.contains("grading")) return o;
    const auto& g = q["grading"];
    if (!g.is_object()) key_fail(file, path + ".grading", "expected an object, found " + json_type(g));
    for (const char* name : {"mode", "tolerance", "partial", "follow-through", "follow-through-normalise",
                             "follow-through-credit", "form"})
        if (g.contains(name)) set(name, g[name], path + ".grading." + name);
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
            const Reading r = read_answer(json_text(c));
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

const KeyStudent* AnswerKey::student(const std::string& id) const {
    auto it = student_index.find(id);
    return it == student_index.end() ? nullptr : &students[it->second];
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
                        params.emplace_back(it.key(), json_text(it.value()));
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
                kq.exercise = id;
                kq.part = part;
                kq.options = options;
                if (has_parts) {
                    kq.options.points = options.points / static_cast<double>(parts.size());
                    if (answer->is_object() && answer->contains("points"))
                        if (auto why = set_grading_option(kq.options, "points", json_text((*answer)["points"])))
                            key_fail(file, qpath + ".parts." + part + ".points", *why);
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
                    } catch (const LookupError&) {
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
    if (key.contains("students")) {
        // the roster of generate --roster: who has which variant
        if (!key["students"].is_array()) key_fail(file, "students", "expected an array");
        std::size_t si = 0;
        for (const auto& st : key["students"]) {
            const std::string spath = fmt::format("students[{}]", si++);
            if (!st.is_object() || !st.contains("student") || !st["student"].is_string() || st["student"].get<std::string>().empty())
                key_fail(file, spath + ".student", "expected the student's id");
            KeyStudent ks;
            ks.id = st["student"].get<std::string>();
            if (st.contains("name") && st["name"].is_string()) ks.name = st["name"].get<std::string>();
            if (!st.contains("variant") || !st["variant"].is_number_integer())
                key_fail(file, spath + ".variant", "expected a variant number");
            ks.variant = st["variant"].get<long>();
            if (!out.index.count(ks.variant))
                key_fail(file, spath + ".variant", fmt::format("variant {} is not in the key", ks.variant));
            if (out.student_index.count(ks.id)) key_fail(file, spath + ".student", "student " + quote_text(ks.id) + " appears twice");
            out.student_index.emplace(ks.id, out.students.size());
            out.students.push_back(std::move(ks));
        }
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

}  // namespace hamilton
