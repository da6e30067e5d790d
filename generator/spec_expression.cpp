// Reading an exercise a teacher writes as expressions: given names, ask or parts, statement.
#include "generator/spec_reader.h"

#include "algebra/reader.h"
#include "families/expression/exercise.h"
#include "families/expression/syntax.h"

#include <cctype>

namespace hamilton::spec_reading {

namespace {

using expression::Definition;
using expression::DefinitionError;
using expression::Given;
using expression::PartSpec;

constexpr std::size_t kMaxStatement = 4000;

/// The column of a scalar's first character in the file (1-based): after its opening quote.
std::size_t text_column(const YAML::Node& n) {
    const YAML::Mark m = n.Mark();
    const bool quoted = n.Tag() == "!";
    return m.column >= 0 ? std::size_t(m.column) + 1 + (quoted ? 1 : 0) : 0;
}

/// An expression's text: a scalar of at most 2 KiB.
std::string expression_text(const Reader& r, const YAML::Node& n, const std::string& field) {
    if (!n.IsDefined() || n.IsNull()) r.fail(n, field, "is empty; expected an expression such as \"p q conj(p)\"");
    if (!n.IsScalar()) r.fail(n, field, "expected an expression in quotes, such as \"p q conj(p)\"");
    const std::string& s = n.Scalar();
    if (s.size() > expression::Bounds::max_bytes)
        r.fail(n, field, "is " + std::to_string(s.size()) + " bytes long; an expression has at most " +
                             std::to_string(expression::Bounds::max_bytes));
    for (unsigned char c : s)
        if (c < 0x20 || c == 0x7f) r.fail(n, field, "contains a control character (a line break?)");
    return s;
}

long whole_number(const Reader& r, const YAML::Node& n, const std::string& field) {
    const std::string s = r.scalar(n, field, "a whole number");
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE || std::labs(v) > 1000)
        r.fail(n, field, "\"" + s + "\" is not a whole number from -1000 to 1000");
    return v;
}

Given::Draw draw_kind(const Reader& r, const YAML::Node& n, const std::string& field) {
    const std::string s = r.scalar(n, field, "a kind of draw");
    static const std::vector<std::pair<std::string, Given::Draw>> kinds{
        {"quaternion", Given::Draw::quaternion}, {"complex", Given::Draw::complex}, {"integer", Given::Draw::integer},
        {"angle", Given::Draw::angle}, {"axis", Given::Draw::axis}, {"point", Given::Draw::point}};
    for (const auto& [name, d] : kinds)
        if (s == name) return d;
    r.fail(n, field, "\"" + s + "\" is no draw; expected quaternion, complex, integer, angle, axis or point");
}

Given read_drawn(const Reader& r, const std::string& name, const YAML::Node& node, const std::string& field) {
    Given g;
    g.name = name;
    std::optional<YAML::Node> range, from, to, on_axis;  // nullopt: not given
    bool have_draw = false;
    for (const auto& [key, v] : r.entries(node, field, {"draw", "range", "from", "to", "on_axis"}, "field of a draw")) {
        if (key == "draw") g.draw = draw_kind(r, v, field + ".draw"), have_draw = true;
        else if (key == "range") range = v;
        else if (key == "from") from = v;
        else if (key == "to") to = v;
        else on_axis = v;
    }
    if (!have_draw) r.fail(node, field, "a drawn value needs draw: quaternion, complex, integer, angle, axis or point");
    const auto refuse = [&](const std::optional<YAML::Node>& n, const char* what, const char* which) {
        if (n) r.fail(*n, field + "." + what, std::string(what) + " is for " + which + " draws");
    };
    if (g.draw == Given::Draw::integer) {
        refuse(range, "range", "quaternion, complex and point");
        if (!from || !to) r.fail(node, field, "an integer draw needs from and to: {draw: integer, from: 3, to: 6}");
        g.from = whole_number(r, *from, field + ".from");
        g.to = whole_number(r, *to, field + ".to");
    } else if (g.draw == Given::Draw::angle) {
        refuse(range, "range", "quaternion, complex and point");
        refuse(to, "to", "integer");
        if (from) {
            const YAML::Node list = *from;
            if (!list.IsSequence() || list.size() == 0 || list.size() > 24)
                r.fail(list, field + ".from", "expected a list of 1 to 24 angles, such as [30deg, 45deg, 60deg]");
            for (std::size_t k = 0; k < list.size(); ++k) {
                const std::string a = r.scalar(list[k], field + ".from", "an angle");
                try {
                    if (read_answer(a).value.kind != Kind::scalar) r.fail(list[k], field + ".from", "\"" + a + "\" is not an angle");
                } catch (const ReadError& e) {
                    r.fail(list[k], field + ".from", "cannot read \"" + a + "\" as an angle: " + e.what());
                }
                g.angles.push_back(a);
            }
        }
    } else {
        refuse(from, "from", "integer and angle");
        refuse(to, "to", "integer");
        if (range) {
            const YAML::Node bounds = *range;
            if (g.draw == Given::Draw::axis) r.fail(bounds, field + ".range", "an axis is drawn from the axes whose length stays exact; it takes no range");
            if (!bounds.IsSequence() || bounds.size() != 2) r.fail(bounds, field + ".range", "expected [lowest, highest], such as [-4, 4]");
            g.from = whole_number(r, bounds[0], field + ".range");
            g.to = whole_number(r, bounds[1], field + ".range");
        }
    }
    if (on_axis) {
        if (g.draw != Given::Draw::complex) r.fail(*on_axis, field + ".on_axis", "on_axis is for a complex draw");
        g.on_axis = r.boolean(*on_axis, field + ".on_axis");
    }
    return g;
}

Given read_given(const Reader& r, const std::string& name, const YAML::Node& v, const std::string& field) {
    if (v.IsMap()) return read_drawn(r, name, v, field);
    Given g;
    g.name = name;
    if (v.IsSequence()) {  // [1, 2, 3] as the point (1, 2, 3)
        if (v.size() != 3 && v.size() != 4) r.fail(v, field, "a list value is a point (3 entries) or a quaternion (4)");
        g.value = "(";
        for (std::size_t k = 0; k < v.size(); ++k) g.value += (k ? ", " : "") + r.scalar(v[k], field, "a number");
        g.value += ")";
        return g;
    }
    if (!v.IsDefined() || v.IsNull()) r.fail(v, field, "is empty; give a value such as \"2+3i\" or a draw such as {draw: quaternion}");
    g.value = r.scalar(v, field, "a value");
    return g;
}

}  // namespace

void read_expression_exercise(const Reader& r, const ExpressionFields& f, ExerciseSpec& ex) {
    Definition def;
    std::map<std::string, YAML::Node> at;  // each definition field's node, for the place of an error
    if (f.given && !f.given->IsNull()) {
        const YAML::Node& given = *f.given;
        if (!given.IsMap()) r.fail(given, ex.field("given"), "expected a mapping of names, such as {p: \"2+3i+k\", q: {draw: quaternion}}");
        for (const auto& [name, v] : r.entries(given, ex.field("given"), {}, "name")) {
            def.given.push_back(read_given(r, name, v, ex.field("given." + name)));
            at["given." + name] = Reader::line_of(v) > 0 ? v : given;
        }
    }
    const bool asks = f.ask.has_value(), in_parts = f.parts.has_value();
    if (asks == in_parts)
        r.fail(ex.line, ex.field(), asks ? "give ask (one answer) or parts, not both"
                                         : "a teacher's exercise needs ask: \"…\" (its answer) or parts");
    if (asks) {
        def.parts.push_back({"", expression_text(r, *f.ask, ex.field("ask"))});
        at["ask"] = *f.ask;
    } else {
        if (!f.parts->IsMap() || f.parts->size() == 0)
            r.fail(*f.parts, ex.field("parts"), "expected a mapping of named parts, such as {q: \"rotor(u, t)\", image: \"rotate(r, q)\"}");
        for (const auto& [id, v] : r.entries(*f.parts, ex.field("parts"), {}, "part")) {
            def.parts.push_back({id, expression_text(r, v, ex.field("parts." + id))});
            at["parts." + id] = v;
        }
    }
    if (f.statement) {
        const YAML::Node& st = *f.statement;
        if (!st.IsScalar()) r.fail(st, ex.field("statement"), "expected the statement's LaTeX text");
        def.statement = st.Scalar();
        if (def.statement.size() > kMaxStatement)
            r.fail(st, ex.field("statement"), "is longer than " + std::to_string(kMaxStatement) + " characters");
        at["statement"] = st;
    }
    try {
        ex.family = &expression::expression_family(def);
    } catch (const DefinitionError& e) {
        const auto it = at.find(e.field());
        if (it == at.end()) r.fail(ex.line, ex.field(e.field() == "definition" ? "" : e.field()), e.what());
        const YAML::Node& n = it->second;
        if (e.column() > 0 && n.IsScalar()) r.fail_at(Reader::line_of(n), text_column(n) + e.column() - 1, ex.field(e.field()), e.what());
        r.fail(n, ex.field(e.field()), e.what());
    }
    for (const std::string& name : expression::unused_given(def))  // a value given and never used is a slip
        r.fail(at["given." + name], ex.field("given." + name), name + " is given but no expression uses it");
    ex.steps = in_parts;
    ex.params_line = ex.line;
}

}  // namespace hamilton::spec_reading
