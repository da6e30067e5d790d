// key.json written and read: the key's one writer and one reader, field by field.
#include "key/sheet_key.h"

#include "algebra/angle.h"
#include "algebra/format.h"
#include "algebra/reader.h"
#include "common/text.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace hamilton {

using nlohmann::ordered_json;

namespace {

constexpr const char* kFormat = "hamilton-key/1";

ordered_json number_json(double x) {
    if (std::floor(x) == x && std::fabs(x) < 1e15) return static_cast<long long>(x);
    return x;
}

/// The grading options that differ from the defaults, as the key writes them.
ordered_json grading_json(const GradingOptions& g) {
    ordered_json grading;
    grading["mode"] = grading_mode_name(g.mode);
    if (g.tolerance) grading["tolerance"] = *g.tolerance;
    if (g.partial_components) grading["partial"] = "components";
    if (g.form != AnswerForm::evaluated) grading["form"] = answer_form_name(g.form);
    if (g.follow_through) {
        grading["follow-through"] = true;
        grading["follow-through-credit"] = number_json(g.follow_through_credit);
        if (g.follow_through_normalise) grading["follow-through-normalise"] = true;
    }
    return grading;
}

/// value_json, with an angle asked in degrees written in degrees and marked "unit": "deg"
/// (its components stay the machine form, in radians).
ordered_json answer_json(const PartAnswer& a) {
    ordered_json j = value_json(a.value);
    if (a.degrees) {
        const Formula f = show_answer(a);
        j["text"] = f.text;
        j["latex"] = f.latex;
        j["unit"] = "deg";
    }
    return j;
}

ordered_json question_json(const SheetKey::Question& q) {
    ordered_json j;
    j["id"] = q.id;
    if (q.family) {
        j["family"] = std::string(q.family->name());
        // a teacher's expression: the key carries its definition, from which a grader makes it again
        if (const std::string d = q.family->definition(); !d.empty()) j["definition"] = ordered_json::parse(d);
        ordered_json params = ordered_json::object();
        for (const auto& [n, val] : q.params) params[n] = val;
        j["params"] = params;
    }
    j["points"] = number_json(q.options.points);
    j["grading"] = grading_json(q.options);
    if (q.steps) j["ask"] = "steps";
    std::vector<PartAnswer> answers;
    for (const SheetKey::Part& p : q.parts) answers.push_back(p.answer);
    add_answers_json(answers, q.single, q.steps, j);
    return j;
}

// --- the reader ------------------------------------------------------------------------

/// The reading of one key: its file, for the messages.
class KeyReader {
public:
    explicit KeyReader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw InputError::in_key(file_, field, what);
    }

    SheetKey read(const ordered_json& key) const {
        if (!key.is_object()) fail("(top level)", std::string("expected a JSON object, found ") + key.type_name());
        if (!key.contains("format") || !key["format"].is_string() || key["format"].get<std::string>() != kFormat)
            fail("format", key.contains("format") ? std::string("expected \"") + kFormat + "\", found " + key["format"].dump()
                                                  : std::string("missing; expected \"") + kFormat + "\"");
        SheetKey out;
        if (key.contains("title") && key["title"].is_string()) out.title = key["title"].get<std::string>();
        if (key.contains("seed") && key["seed"].is_number_unsigned()) out.seed = key["seed"].get<std::uint64_t>();
        if (!key.contains("variants") || !key["variants"].is_array()) fail("variants", "expected an array");
        std::set<long> numbers;
        for (std::size_t vi = 0; vi < key["variants"].size(); ++vi) {
            SheetKey::Variant v = variant(key["variants"][vi], fmt::format("variants[{}]", vi));
            if (!numbers.insert(v.number).second)
                fail(fmt::format("variants[{}].variant", vi), fmt::format("variant {} appears twice", v.number));
            out.variants.push_back(std::move(v));
        }
        if (key.contains("students")) out.students = students(key["students"], numbers);
        return out;
    }

private:
    std::string file_;

    SheetKey::Variant variant(const ordered_json& v, const std::string& path) const {
        if (!v.is_object()) fail(path, "expected an object");
        if (!v.contains("variant") || !v["variant"].is_number_integer()) fail(path + ".variant", "expected a variant number");
        SheetKey::Variant out;
        out.number = v["variant"].get<long>();
        if (!v.contains("questions") || !v["questions"].is_array()) fail(path + ".questions", "expected an array");
        std::set<std::string> ids;
        for (std::size_t qi = 0; qi < v["questions"].size(); ++qi) {
            SheetKey::Question q = question(v["questions"][qi], fmt::format("{}.questions[{}]", path, qi));
            for (const SheetKey::Part& p : q.parts) {
                const std::string id = p.answer.part.empty() ? q.id : q.id + "." + p.answer.part;
                if (!ids.insert(id).second) fail(q.where + ".id", "question " + quote_text(id) + " appears twice");
            }
            out.questions.push_back(std::move(q));
        }
        return out;
    }

    SheetKey::Question question(const ordered_json& q, const std::string& path) const {
        if (!q.is_object()) fail(path, "expected an object");
        if (!q.contains("id") || !q["id"].is_string() || q["id"].get<std::string>().empty())
            fail(path + ".id", "expected the question id");
        SheetKey::Question out;
        out.id = q["id"].get<std::string>();
        out.where = path;
        out.options = grading(q, path);
        out.steps = q.contains("ask") && q["ask"].is_string() && q["ask"].get<std::string>() == "steps";
        out.single = !q.contains("parts");
        if (!out.single && (!q["parts"].is_object() || q["parts"].empty())) fail(path + ".parts", "expected an object of parts");
        if (out.single && !q.contains("answer")) fail(path, "expected \"answer\" or \"parts\"");
        if (q.contains("family")) family(q, path, out);
        if (out.single) {
            out.parts.push_back(part("", q["answer"], path + ".answer", out));
        } else {
            for (auto it = q["parts"].begin(); it != q["parts"].end(); ++it)
                out.parts.push_back(part(it.key(), it.value(), path + ".parts." + it.key(), out));
        }
        return out;
    }

    /// A question's points and `grading` object; a null option is left at its default.
    GradingOptions grading(const ordered_json& q, const std::string& path) const {
        GradingOptions o;
        const auto set = [&](const std::string& name, const ordered_json& v, const std::string& field) {
            if (v.is_null()) return;
            if (auto why = set_grading_option(o, name, json_text(v))) fail(field, *why);
        };
        if (q.contains("points")) set("points", q["points"], path + ".points");
        if (!q.contains("grading")) return o;
        const auto& g = q["grading"];
        if (!g.is_object()) fail(path + ".grading", std::string("expected an object, found ") + g.type_name());
        for (const char* name : {"mode", "tolerance", "partial", "follow-through", "follow-through-normalise",
                                 "follow-through-credit", "form"})
            if (g.contains(name)) set(name, g[name], path + ".grading." + name);
        return o;
    }

    /// The family, and its parameters: known names, readable values (read cheaply here, since
    /// a key with answers is not solved again), none missing.
    void family(const ordered_json& q, const std::string& path, SheetKey::Question& out) const {
        if (!q["family"].is_string()) fail(path + ".family", "expected a family name");
        if (q.contains("definition")) {
            try {
                out.family = find_family(q["family"].get<std::string>(), q["definition"].dump());
            } catch (const Error& e) {
                fail(path + ".definition", e.what());
            }
        } else {
            out.family = find_family(q["family"].get<std::string>());
        }
        if (!out.family) fail(path + ".family", "unknown family " + quote_text(q["family"].get<std::string>()));
        if (q.contains("params")) {
            if (!q["params"].is_object()) fail(path + ".params", "expected an object");
            for (auto it = q["params"].begin(); it != q["params"].end(); ++it) out.params.emplace_back(it.key(), json_text(it.value()));
        }
        const auto infos = out.family->params();
        for (const auto& [name, value] : out.params) {
            const auto info = std::find_if(infos.begin(), infos.end(), [&n = name](const ParamInfo& i) { return i.name == n; });
            if (info == infos.end())
                fail(path + ".params." + name, fmt::format("{} has no parameter {}", out.family->name(), quote_text(name)));
            try {
                if (info->type == ParamType::arg_range) arg_range_from_text(value);
                else read_answer(value);
            } catch (const ReadError& e) {
                fail(path + ".params." + name, unreadable_message(e.column(), e.what()));
            } catch (const Error& e) {
                fail(path + ".params." + name, e.what());
            }
        }
        for (const auto& info : infos)
            if (info.default_text.empty() &&
                std::none_of(out.params.begin(), out.params.end(), [&](const auto& p) { return p.first == info.name; }))
                fail(path + ".params." + info.name, "missing");
    }

    /// One part: its own points, and its value. A family's question uses the key's value when
    /// it is readable and of the part's kind, and is solved again otherwise; a question
    /// without a family must give one.
    SheetKey::Part part(const std::string& name, const ordered_json& a, const std::string& path, const SheetKey::Question& q) const {
        SheetKey::Part p;
        p.answer.part = name;
        if (!q.single && a.is_object() && a.contains("points")) {
            GradingOptions own;
            if (auto why = set_grading_option(own, "points", json_text(a["points"]))) fail(path + ".points", *why);
            p.points = own.points;
        }
        if (!q.family) {
            p.answer.value = value(a, path);
            return p;
        }
        try {
            p.answer.value = value(a, path);
            p.known = p.answer.value.kind == q.family->part_kind(name);
        } catch (const Error&) {
            p.known = false;  // an unknown part is the grader's to report, with the family's parts
        }
        return p;
    }

    /// The value of an answer from its kind and components, each an exact number as text.
    Value value(const ordered_json& a, const std::string& path) const {
        if (!a.is_object() || !a.contains("kind") || !a["kind"].is_string()) fail(path + ".kind", "expected the answer's kind");
        Value v;
        try {
            v.kind = kind_from_name(a["kind"].get<std::string>());
        } catch (const LookupError&) {
            fail(path + ".kind", "unknown kind " + quote_text(a["kind"].get<std::string>()));
        }
        if (!a.contains("components") || !a["components"].is_array() || a["components"].size() != component_count(v.kind))
            fail(path + ".components", fmt::format("expected {} components for a {}", component_count(v.kind), kind_name(v.kind)));
        std::size_t i = 0;
        for (const auto& c : a["components"]) {
            const std::string field = fmt::format("{}.components[{}]", path, i++);
            if (!c.is_string() && !c.is_number()) fail(field, "expected an exact number as text");
            try {
                const Reading r = read_answer(json_text(c));
                if (r.value.kind != Kind::scalar) fail(field, "expected a real number");
                v.components.push_back(r.value.components.at(0));
            } catch (const ReadError& e) {
                fail(field, e.what());
            }
        }
        return v;
    }

    /// The roster of generate --roster: who has which variant.
    std::vector<KeyStudent> students(const ordered_json& list, const std::set<long>& variants) const {
        if (!list.is_array()) fail("students", "expected an array");
        std::vector<KeyStudent> out;
        std::set<std::string> ids;
        for (std::size_t si = 0; si < list.size(); ++si) {
            const ordered_json& st = list[si];
            const std::string path = fmt::format("students[{}]", si);
            if (!st.is_object() || !st.contains("student") || !st["student"].is_string() || st["student"].get<std::string>().empty())
                fail(path + ".student", "expected the student's id");
            KeyStudent ks;
            ks.id = st["student"].get<std::string>();
            if (st.contains("name") && st["name"].is_string()) ks.name = st["name"].get<std::string>();
            if (st.contains("email") && st["email"].is_string()) ks.email = st["email"].get<std::string>();
            if (!st.contains("variant") || !st["variant"].is_number_integer()) fail(path + ".variant", "expected a variant number");
            ks.variant = st["variant"].get<long>();
            if (!variants.count(ks.variant)) fail(path + ".variant", fmt::format("variant {} is not in the key", ks.variant));
            if (!ids.insert(ks.id).second) fail(path + ".student", "student " + quote_text(ks.id) + " appears twice");
            out.push_back(std::move(ks));
        }
        return out;
    }
};

}  // namespace

std::string json_text(const ordered_json& v) {
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

ordered_json value_json(const Value& v) {
    ordered_json j;
    j["kind"] = std::string(kind_name(v.kind));
    j["components"] = component_texts(v);
    const Formula f = show(v);
    j["text"] = f.text;
    j["latex"] = f.latex;
    return j;
}

void add_answers_json(const std::vector<PartAnswer>& answers, bool single, bool in_steps, ordered_json& into) {
    if (single) {
        into["answer"] = answer_json(answers.at(0));
        return;
    }
    ordered_json parts = ordered_json::object();
    for (const auto& a : answers) {
        parts[a.part] = answer_json(a);
        if (in_steps) parts[a.part]["depends"] = a.depends;
    }
    into["parts"] = parts;
}

void add_answers_json(const Solution& s, ordered_json& into) { add_answers_json(s.answers, !s.has_parts(), s.in_steps, into); }

ordered_json key_json(const SheetKey& key) {
    ordered_json j;
    j["format"] = kFormat;
    j["title"] = key.title;
    if (key.seed) j["seed"] = *key.seed;
    ordered_json variants = ordered_json::array();
    for (const SheetKey::Variant& v : key.variants) {
        ordered_json jv;
        jv["variant"] = v.number;
        ordered_json questions = ordered_json::array();
        for (const SheetKey::Question& q : v.questions) questions.push_back(question_json(q));
        jv["questions"] = std::move(questions);
        variants.push_back(std::move(jv));
    }
    j["variants"] = std::move(variants);
    if (!key.students.empty()) {
        ordered_json students = ordered_json::array();
        for (const KeyStudent& s : key.students) {
            ordered_json st = {{"student", s.id}, {"name", s.name}};
            if (!s.email.empty()) st["email"] = s.email;
            st["variant"] = s.variant;
            students.push_back(std::move(st));
        }
        j["students"] = std::move(students);
    }
    return j;
}

SheetKey read_key(const ordered_json& json, const std::string& file) { return KeyReader(file).read(json); }

}  // namespace hamilton
