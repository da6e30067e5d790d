// A teacher's definition checked and made into a family: draws, solve, misconceptions, the
// chain of parts, the diagram, and the definition's own JSON for the key.
#include "families/expression/exercise.h"

#include "algebra/exact.h"
#include "algebra/reader.h"
#include "common/text.h"
#include "families/expression/evaluate.h"
#include "families/expression/syntax.h"
#include "families/family_kit.h"
#include "families/param_set.h"
#include "families/steps.h"

#include <ginac/ginac.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <map>
#include <memory>
#include <mutex>

namespace hamilton::expression {

namespace {

using nlohmann::ordered_json;

const char* draw_name(Given::Draw d) {
    switch (d) {
        case Given::Draw::fixed: return "fixed";
        case Given::Draw::quaternion: return "quaternion";
        case Given::Draw::complex: return "complex";
        case Given::Draw::integer: return "integer";
        case Given::Draw::angle: return "angle";
        case Given::Draw::axis: return "axis";
        case Given::Draw::point: return "point";
    }
    return "fixed";
}

std::optional<Given::Draw> draw_from_name(const std::string& s) {
    for (Given::Draw d : {Given::Draw::fixed, Given::Draw::quaternion, Given::Draw::complex, Given::Draw::integer,
                          Given::Draw::angle, Given::Draw::axis, Given::Draw::point})
        if (s == draw_name(d)) return d;
    return std::nullopt;
}

}  // namespace

Definition single_ask(const std::string& expression, const Params& values) {
    Definition d;
    for (const auto& [name, value] : values) {
        Given g;
        g.name = name;
        g.value = value;
        d.given.push_back(std::move(g));
    }
    d.parts.push_back({"", expression});
    return d;
}

std::string Definition::to_json() const {
    ordered_json j;
    j["given"] = ordered_json::array();
    for (const Given& g : given) {
        ordered_json e{{"name", g.name}, {"draw", draw_name(g.draw)}};
        if (g.draw == Given::Draw::fixed) e["value"] = g.value;
        if (g.draw == Given::Draw::quaternion || g.draw == Given::Draw::complex || g.draw == Given::Draw::point ||
            g.draw == Given::Draw::integer)
            e["range"] = {g.from, g.to};
        if (g.on_axis) e["on_axis"] = *g.on_axis;
        if (!g.angles.empty()) e["angles"] = g.angles;
        j["given"].push_back(e);
    }
    j["parts"] = ordered_json::array();
    for (const PartSpec& p : parts) j["parts"].push_back({p.id, p.expression});
    if (!statement.empty()) j["statement"] = statement;
    return j.dump();
}

Definition Definition::from_json(const std::string& text) {
    const auto fail = [](const std::string& why) -> Definition { throw DefinitionError("definition", 0, why); };
    const ordered_json j = ordered_json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("given") || !j["given"].is_array() || !j.contains("parts") ||
        !j["parts"].is_array())
        return fail("expected an object with given and parts");
    Definition d;
    try {
        for (const auto& e : j["given"]) {
            Given g;
            g.name = e.at("name").get<std::string>();
            const auto draw = draw_from_name(e.at("draw").get<std::string>());
            if (!draw) return fail("unknown draw \"" + e.at("draw").get<std::string>() + "\"");
            g.draw = *draw;
            if (e.contains("value")) g.value = e["value"].get<std::string>();
            if (e.contains("range")) g.from = e["range"].at(0).get<long>(), g.to = e["range"].at(1).get<long>();
            if (e.contains("on_axis")) g.on_axis = e["on_axis"].get<bool>();
            if (e.contains("angles")) g.angles = e["angles"].get<std::vector<std::string>>();
            d.given.push_back(std::move(g));
        }
        for (const auto& p : j["parts"]) d.parts.push_back({p.at(0).get<std::string>(), p.at(1).get<std::string>()});
        if (j.contains("statement")) d.statement = j["statement"].get<std::string>();
    } catch (const nlohmann::json::exception& e) {
        return fail(std::string("not a definition: ") + e.what());
    }
    return d;
}

namespace {

using namespace GiNaC;

bool reserved(const std::string& name) {
    static const std::vector<std::string> words{"i", "j", "k", "pi", "deg", "e"};
    const auto& f = function_names();
    return std::find(words.begin(), words.end(), name) != words.end() || std::find(f.begin(), f.end(), name) != f.end();
}

bool valid_name(const std::string& s) {
    if (s.empty() || s.size() > 20 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

/// A given's value as the parameter reader takes it, and the kind it has.
struct GivenInfo {
    ParamType type = ParamType::scalar;
    Kind kind = Kind::scalar;
};

bool mentions_angle(const std::string& text) {
    return text.find("deg") != std::string::npos || text.find("°") != std::string::npos || text.find("pi") != std::string::npos ||
           text.find("π") != std::string::npos;
}

GivenInfo info_of(const Given& g) {
    switch (g.draw) {
        case Given::Draw::quaternion: return {ParamType::quaternion, Kind::quaternion};
        case Given::Draw::complex: return {ParamType::complex, Kind::complex};
        case Given::Draw::integer: return {ParamType::scalar, Kind::scalar};
        case Given::Draw::angle: return {ParamType::angle, Kind::scalar};
        case Given::Draw::axis: return {ParamType::axis, Kind::point};
        case Given::Draw::point: return {ParamType::point, Kind::point};
        case Given::Draw::fixed: break;
    }
    Reading r;
    try {
        r = read_answer(g.value);
    } catch (const ReadError& e) {
        throw DefinitionError("given." + g.name, 0, "cannot read \"" + g.value + "\": " + e.what());
    }
    switch (r.value.kind) {
        case Kind::complex: return {ParamType::complex, Kind::complex};
        case Kind::quaternion: return {ParamType::quaternion, Kind::quaternion};
        case Kind::point: return {ParamType::point, Kind::point};
        case Kind::matrix: return {ParamType::matrix, Kind::matrix};
        case Kind::scalar: return {mentions_angle(g.value) ? ParamType::angle : ParamType::scalar, Kind::scalar};
        case Kind::polar: break;
    }
    throw DefinitionError("given." + g.name, 0, "\"" + g.value + "\" is in polar form; give it as x + yi");
}

/// One part, read and checked.
struct Part {
    PartSpec spec;
    Tree tree;
    Kind kind = Kind::scalar;
    std::vector<std::string> depends;  ///< the earlier parts it names
    std::vector<Mutation> mutations;
    bool rotor = false;                ///< its value is a rotation quaternion (±q the same rotation)
};

/// The definition made ready: what every hook of the family reads.
struct Compiled {
    Definition def;
    std::vector<GivenInfo> given;
    std::vector<Part> parts;
    bool single = true;
    DrawRules rules;  ///< a drawn exponent shared by every variant (rules_of)
};

Value given_value(const ParamSet& ps, const std::string& name, ParamType type) {
    switch (type) {
        case ParamType::complex: {
            const auto [re, im] = ps.complex(name);
            return Value::complex(re, im);
        }
        case ParamType::quaternion: return ps.quaternion(name).to_value();
        case ParamType::point: return point_value(ps.point(name));
        case ParamType::axis: return point_value(ps.axis(name));
        case ParamType::angle: return Value::scalar(ps.angle(name));
        case ParamType::matrix: {
            const auto m = ps.matrix(name);
            return Value::matrix(std::vector<ex>(m.begin(), m.end()));
        }
        default: return Value::scalar(ps.scalar(name));
    }
}

Values given_values(const Compiled& c, const ParamSet& ps) {
    Values v;
    for (std::size_t k = 0; k < c.def.given.size(); ++k) v[c.def.given[k].name] = given_value(ps, c.def.given[k].name, c.given[k].type);
    return v;
}

/// The values of every part, in order (each from the ones before it).
Values all_values(const Compiled& c, const ParamSet& ps, std::vector<Step>* steps = nullptr) {
    Values v = given_values(c, ps);
    for (const Part& p : c.parts) v[p.spec.id] = evaluate(p.tree, v, steps);
    return v;
}

const Part& part_named(const Compiled& c, const std::string& id) {
    for (const Part& p : c.parts)
        if (p.spec.id == id) return p;
    throw LookupError("this exercise has no part \"" + id + "\"");
}

/// A given value as the statement shows it: "120°" for an angle given in degrees.
Formula shown_given(const Compiled& c, const ParamSet& ps, std::size_t k) {
    const std::string& name = c.def.given[k].name;
    if (c.given[k].type == ParamType::angle) return ps.angle_as_given(name);
    const Value v = given_value(ps, name, c.given[k].type);
    return show(v);
}

std::string name_latex(const std::string& name) {
    Tree t;
    t.nodes.push_back(Node{Op::name, name, {}, 0, false, 1});
    t.root = 0;
    return write(t, 0).latex;
}

/// What a part asks, as the sheet writes it: "q⁻¹" as `qinv = q^{-1}`; a part that is only a
/// name, as the name.
Formula asked(const Part& p) {
    const Written w = write(p.tree, p.tree.root);
    if (p.tree[p.tree.root].op == Op::name) return {p.spec.id, name_latex(p.spec.id)};
    return {p.spec.id + " = " + w.notes, name_latex(p.spec.id) + " = " + w.latex};
}

/// "p = 2 + 3i + k and q = 1 - j": the given names an expression uses, with their values.
Formula where_clause(const Compiled& c, const ParamSet& ps, const std::vector<std::string>& used) {
    std::vector<Formula> items;
    for (std::size_t k = 0; k < c.def.given.size(); ++k) {
        const std::string& name = c.def.given[k].name;
        if (std::find(used.begin(), used.end(), name) == used.end()) continue;
        items.push_back(inline_math(sym(name, name_latex(name)) + sym(" = ") + shown_given(c, ps, k)));
    }
    Formula out;
    for (std::size_t k = 0; k < items.size(); ++k) {
        if (k) out += prose(k + 1 == items.size() ? " and " : ", ");
        out += items[k];
    }
    return out;
}

/// The teacher's statement with {{name}} replaced by the value (or the part's label).
Formula teacher_statement(const Compiled& c, const ParamSet& ps) {
    std::string latex = c.def.statement, text = c.def.statement;
    const auto replace_all = [](std::string& s, const std::string& from, const std::string& to) {
        for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    };
    for (std::size_t k = 0; k < c.def.given.size(); ++k) {
        const Formula v = shown_given(c, ps, k);
        replace_all(latex, "{{" + c.def.given[k].name + "}}", "\\ensuremath{" + v.latex + "}");  // in $…$ or out
        replace_all(text, "{{" + c.def.given[k].name + "}}", v.text);
    }
    for (const Part& p : c.parts) {
        replace_all(latex, "{{" + p.spec.id + "}}", "\\ensuremath{" + name_latex(p.spec.id) + "}");
        replace_all(text, "{{" + p.spec.id + "}}", p.spec.id);
    }
    std::string plain;
    for (char ch : text)
        if (ch != '$') plain += ch;
    return {plain, latex};
}

Formula written_statement(const Compiled& c, const ParamSet& ps) {
    std::vector<std::string> used;
    for (const Part& p : c.parts)
        for (const std::string& n : names_used(p.tree))
            if (std::find(used.begin(), used.end(), n) == used.end()) used.push_back(n);
    const Formula where = where_clause(c, ps, used);
    if (c.single) {
        const Part& p = c.parts.front();
        const Written w = write(p.tree, p.tree.root);
        const Node& top = p.tree[p.tree.root];
        const auto arg = [&](std::size_t k) {
            const Written a = write(p.tree, top.args[k]);
            return inline_math(Formula{a.text, a.latex});
        };
        const Formula tail = where.text.empty() ? prose(".") : prose(", where ") + where + prose(".");
        // a rotation said in words, as the rotation families say it
        if (top.op == Op::call && top.text == "rotate" && top.args.size() == 3)
            return prose("Using a quaternion, rotate the point ") + arg(0) + prose(" about the axis ") + arg(1) +
                   prose(" through the angle ") + arg(2) + prose(" (anticlockwise)") + tail;
        if (top.op == Op::call && top.text == "rotor")
            return prose("Find the unit quaternion of the rotation about the axis ") + arg(0) + prose(" through the angle ") + arg(1) + tail;
        if (top.op == Op::call && top.text == "matrix") {
            const Written q = write(p.tree, top.args[0]);
            const bool named = p.tree[top.args[0]].op == Op::name;
            const Formula qf = named ? Formula{q.text, q.latex} : Formula{"q", "q"};
            return prose("Find the matrix of the rotation ") +
                   inline_math(Formula{"r -> " + qf.text + " r " + qf.text + "^-1", "r \\mapsto " + qf.latex + "\\,r\\," + qf.latex + "^{-1}"}) +
                   (named ? Formula{} : prose(" for ") + inline_math(Formula{"q = " + q.text, "q = " + q.latex})) + tail;
        }
        Formula s = prose("Find ") + inline_math(Formula{w.text, w.latex});
        if (p.kind == Kind::polar) s += prose(" in polar form");
        if (!where.text.empty()) s += prose(", where ") + where;
        return s + prose(".");
    }
    return where.text.empty() ? Formula{} : prose("Let ") + where + prose(".");
}

// --- draws -------------------------------------------------------------------------------

std::string drawn_text(const Given& g, Rng& rng) {
    const auto component = [&] { return rng.uniform(g.from, g.to); };
    switch (g.draw) {
        case Given::Draw::quaternion:
            for (;;) {
                const Quaternion q(component(), component(), component(), component());
                if (!q.is_zero()) return show(q).text;
            }
        case Given::Draw::complex:
            for (;;) {
                const long re = component(), im = component();
                if (re == 0 && im == 0) continue;
                if (g.on_axis && !*g.on_axis && (re == 0 || im == 0)) continue;
                if (g.on_axis && *g.on_axis && re != 0 && im != 0) continue;
                return show_complex(re, im).text;
            }
        case Given::Draw::integer: return std::to_string(component());
        case Given::Draw::angle: return g.angles.empty() ? draw_angle(rng) : rng.pick(g.angles);
        case Given::Draw::axis: return draw_axis(rng);
        case Given::Draw::point:
            for (;;) {
                const Vec3 v{component(), component(), component()};
                if (!(v[0].is_zero() && v[1].is_zero() && v[2].is_zero())) return show_point(v).text;
            }
        case Given::Draw::fixed: break;
    }
    return g.value;
}

/// Draws that make a divisor, an inverse or an axis zero are drawn again.
constexpr int kDrawAttempts = 200;

}  // namespace

class ExpressionFamily : public FunctionFamily {
public:
    ExpressionFamily(std::string name, std::string summary, std::vector<ParamInfo> params, std::vector<PartInfo> parts,
                     std::string definition)
        : FunctionFamily(std::move(name), std::move(summary), std::move(params), std::move(parts)),
          definition_(std::move(definition)) {}
    std::string definition() const override { return definition_; }

private:
    std::string definition_;
};

namespace {

std::vector<Misconception> part_mistakes(const Compiled& c, const ParamSet& ps, const Part& p) {
    Values v = given_values(c, ps);
    for (const Part& q : c.parts) {
        if (&q == &p) break;
        v[q.spec.id] = evaluate(q.tree, v);
    }
    const Value key = evaluate(p.tree, v);
    std::vector<Misconception> out;
    const auto known = [&](const Value& x) {
        if (same_value(x, key)) return true;
        return std::any_of(out.begin(), out.end(), [&](const Misconception& m) { return same_value(m.value, x); });
    };
    for (const Mutation& m : p.mutations) {
        Value wrong;
        try {
            wrong = evaluate(p.tree, v, nullptr, &m);
        } catch (const Error&) {
            continue;  // the change divides by zero here: no answer a student would reach
        }
        if (wrong.kind != key.kind || known(wrong)) continue;
        out.push_back({m.code, wrong, m.message});
    }
    // −q is the same wrong rotation; after every change itself, so that q̄ (−θ) is named
    // wrong-direction, not the negative of the full angle's 2θ that it also is
    if (p.rotor)
        for (std::size_t k = 0, n = out.size(); k < n; ++k) {
            Value negated = out[k].value;
            for (ex& x : negated.components) x = canonical(-x);
            if (!known(negated)) out.push_back({out[k].code, negated, out[k].message});
        }
    return out;
}

std::vector<Accepted> part_accepted(const Compiled& c, const ParamSet& ps, const Part& p) {
    if (!p.rotor) return {};
    const Value q = all_values(c, ps).at(p.spec.id);
    return negation_accepted(Quaternion::of(q));
}

StepChain chain_of(const std::shared_ptr<const Compiled>& c, const std::vector<PartInfo>& infos) {
    StepChain chain;
    for (std::size_t k = 0; k < c->parts.size(); ++k) {
        const Part& p = c->parts[k];
        ChainStep step{infos[k], p.spec.id, p.depends, nullptr};
        step.value = [c, k](const ParamSet& ps, const std::vector<Value>& in, std::vector<Step>& steps) -> std::optional<Value> {
            const Part& part = c->parts[k];
            Values v = given_values(*c, ps);
            for (std::size_t d = 0; d < part.depends.size(); ++d) v[part.depends[d]] = in[d];
            try {
                const Value out = evaluate(part.tree, v, &steps);
                if (out.kind != part.kind) return std::nullopt;
                return out;
            } catch (const Error&) {
                return std::nullopt;  // a student's earlier value this part cannot be worked from (too large, a zero axis)
            }
        };
        step.admissible = [c, k](const ParamSet&, const Value& v) -> std::optional<Inadmissible> {
            const Part& part = c->parts[k];
            if (part.rotor) return rotation_quaternion_guard(v, part.spec.id);
            if (std::all_of(v.components.begin(), v.components.end(), [](const ex& x) { return nearly_zero(x); }))
                return Inadmissible{std::nullopt, part.spec.id + " = 0 leaves nothing to follow"};
            return std::nullopt;
        };
        step.misconceptions = [c, k](const ParamSet& ps) { return part_mistakes(*c, ps, c->parts[k]); };
        step.accepted = [c, k](const ParamSet& ps) { return part_accepted(*c, ps, c->parts[k]); };
        chain.steps.push_back(std::move(step));
    }
    return chain;
}

/// The turn of a part that rotates a given point by given values: rotate(r, u, t),
/// rotate(r, rotor(u, t)), or rotate(r, q) with q an earlier part rotor(u, t). nullopt else.
struct Turn {
    std::string point, axis, angle;
};

/// The parameter type of a node that names a given value; nullopt for anything else (a part,
/// an expression).
std::optional<ParamType> given_type(const Compiled& c, const Tree& tree, int node) {
    if (tree[node].op != Op::name) return std::nullopt;
    for (std::size_t k = 0; k < c.def.given.size(); ++k)
        if (c.def.given[k].name == tree[node].text) return c.given[k].type;
    return std::nullopt;
}

std::optional<Turn> turn_of(const Compiled& c, const Part& p) {
    const Tree& t = p.tree;
    const Node& top = t[t.root];
    if (top.op != Op::call || top.text != "rotate") return std::nullopt;
    const auto axis_and_angle = [&](const Tree& tree, int axis, int angle) -> std::optional<std::pair<std::string, std::string>> {
        const auto u = given_type(c, tree, axis), a = given_type(c, tree, angle);
        if (!u || !a || (*u != ParamType::point && *u != ParamType::axis) || *a != ParamType::angle) return std::nullopt;
        return std::make_pair(tree[axis].text, tree[angle].text);
    };
    if (given_type(c, t, top.args[0]) != ParamType::point) return std::nullopt;
    std::optional<std::pair<std::string, std::string>> turn;
    if (top.args.size() == 3) {
        turn = axis_and_angle(t, top.args[1], top.args[2]);
    } else if (const Node& q = t[top.args[1]]; q.op == Op::call && q.text == "rotor") {
        turn = axis_and_angle(t, q.args[0], q.args[1]);
    } else if (q.op == Op::name) {
        for (const Part& earlier : c.parts)
            if (earlier.spec.id == q.text && earlier.rotor) {
                const Node& r = earlier.tree[earlier.tree.root];
                turn = axis_and_angle(earlier.tree, r.args[0], r.args[1]);
            }
    }
    if (!turn) return std::nullopt;
    return Turn{t[top.args[0]].text, turn->first, turn->second};
}

/// The diagram of given points turned about one axis: the one answer's, or every part that
/// turns a point, when they all turn by the same rotation (the notes' triangle).
Figure figure_of(const Compiled& c) {
    std::vector<std::string> points, labels;
    std::optional<Turn> shared;
    for (const Part& p : c.parts) {
        const std::optional<Turn> turn = turn_of(c, p);
        if (!turn) continue;
        if (shared && (shared->axis != turn->axis || shared->angle != turn->angle)) return {};
        shared = turn;
        points.push_back(turn->point);
        labels.push_back(c.single ? "P" : p.spec.id);
    }
    if (!shared) return {};
    return Figure::turned_points(points, labels, shared->axis, shared->angle);
}

Part read_part(const PartSpec& spec, std::size_t index, const Definition& def, Kinds& kinds) {
    const std::string field = spec.id.empty() ? "ask" : "parts." + spec.id;
    std::vector<std::string> names;
    for (const Given& g : def.given) names.push_back(g.name);
    for (const PartSpec& p : def.parts)
        if (!p.id.empty()) names.push_back(p.id);
    const auto is_name = [&](std::string_view s) { return std::find(names.begin(), names.end(), s) != names.end(); };
    Part p;
    p.spec = spec;
    try {
        p.tree = parse(spec.expression, is_name, names);
        for (const Node& n : p.tree.nodes) {
            if (n.op != Op::name) continue;
            for (std::size_t later = index; later < def.parts.size(); ++later)
                if (def.parts[later].id == n.text)
                    throw ExpressionError(n.column, later == index ? n.text + " names this part itself"
                                                                   : n.text + " is a later part: a part may use only the parts before it");
            const bool is_part = std::any_of(def.parts.begin(), def.parts.end(), [&](const PartSpec& q) { return q.id == n.text; });
            if (is_part && std::find(p.depends.begin(), p.depends.end(), n.text) == p.depends.end()) p.depends.push_back(n.text);
        }
        p.kind = check_kinds(p.tree, kinds);
        p.mutations = mutations(p.tree, kinds);
    } catch (const ExpressionError& e) {
        throw DefinitionError(field, e.column(), e.what());
    }
    const Node& top = p.tree[p.tree.root];
    p.rotor = top.op == Op::call && top.text == "rotor";
    if (!spec.id.empty()) kinds[spec.id] = p.kind;
    return p;
}

/// A drawn integer that is an exponent is drawn once for the exercise: z³ in one variant and
/// z⁶ in the next are not the same work (as complex.power's n).
DrawRules rules_of(const Compiled& c) {
    DrawRules rules;
    for (const Part& p : c.parts)
        for (const Node& n : p.tree.nodes) {
            if (n.op != Op::pow || n.args.size() < 2) continue;
            // every name in the exponent: z^n, z^-n, z^(n - 1), z^(2n)
            std::vector<int> open{n.args[1]};
            while (!open.empty()) {
                const Node& e = p.tree[open.back()];
                open.pop_back();
                open.insert(open.end(), e.args.begin(), e.args.end());
                if (e.op != Op::name) continue;
                const bool drawn = std::any_of(c.def.given.begin(), c.def.given.end(),
                                               [&](const Given& g) { return g.name == e.text && g.draw != Given::Draw::fixed; });
                if (drawn && !rules.shares(e.text)) rules.same_in_every_variant.push_back(e.text);
            }
        }
    return rules;
}

std::shared_ptr<const Compiled> compile(const Definition& def) {
    auto c = std::make_shared<Compiled>();
    c->def = def;
    if (def.parts.empty()) throw DefinitionError("ask", 0, "an exercise needs ask (one expression) or parts");
    c->single = def.parts.size() == 1 && def.parts[0].id.empty();
    std::vector<std::string> seen;
    const auto name_ok = [&](const std::string& name, const std::string& field) {
        if (!valid_name(name)) throw DefinitionError(field, 0, "\"" + name + "\" is not a name: use a letter, then letters, digits or _");
        if (reserved(name)) throw DefinitionError(field, 0, "\"" + name + "\" is a function or constant of the language; choose another name");
        if (std::find(seen.begin(), seen.end(), name) != seen.end()) throw DefinitionError(field, 0, "\"" + name + "\" is named twice");
        seen.push_back(name);
        if (seen.size() > Bounds::max_names)
            throw DefinitionError(field, 0, "more than " + std::to_string(Bounds::max_names) + " names (given values and parts)");
    };
    Kinds kinds;
    for (const Given& g : def.given) {
        name_ok(g.name, "given." + g.name);
        if (g.from > g.to) throw DefinitionError("given." + g.name, 0, "the range is empty: from " + std::to_string(g.from) + " to " + std::to_string(g.to));
        if (std::max(std::labs(g.from), std::labs(g.to)) > 1000) throw DefinitionError("given." + g.name, 0, "a range within [-1000, 1000], please");
        if (g.draw == Given::Draw::integer && g.from == 0 && g.to == 0) throw DefinitionError("given." + g.name, 0, "the range holds only 0");
        c->given.push_back(info_of(g));
        kinds[g.name] = c->given.back().kind;
    }
    for (std::size_t k = 0; k < def.parts.size(); ++k) {
        if (!c->single) name_ok(def.parts[k].id, "parts." + def.parts[k].id);
        c->parts.push_back(read_part(def.parts[k], k, def, kinds));
    }
    c->rules = rules_of(*c);
    for (const std::string& n : c->rules.same_in_every_variant)
        for (const Given& g : def.given)
            if (g.name == n && std::max(std::labs(g.from), std::labs(g.to)) > Bounds::max_exponent)
                throw DefinitionError("given." + n, 0, n + " is an exponent: draw it from -12 to 12 at most");
    // every {{name}} of the statement is a given value or a part
    for (std::size_t at = def.statement.find("{{"); at != std::string::npos; at = def.statement.find("{{", at + 2)) {
        const std::size_t end = def.statement.find("}}", at);
        const std::string name = end == std::string::npos ? "" : def.statement.substr(at + 2, end - at - 2);
        if (std::find(seen.begin(), seen.end(), name) == seen.end())
            throw DefinitionError("statement", 0, "{{" + name + (end == std::string::npos ? "" : "}}") +
                                                      " names no given value or part of this exercise");
    }
    return c;
}

std::vector<ParamInfo> params_of(const Compiled& c) {
    std::vector<ParamInfo> out;
    for (std::size_t k = 0; k < c.def.given.size(); ++k) {
        const Given& g = c.def.given[k];
        out.push_back({g.name, c.given[k].type, "given in the exercise", g.draw == Given::Draw::fixed ? g.value : ""});
    }
    return out;
}

std::vector<PartInfo> parts_of(const Compiled& c) {
    std::vector<PartInfo> out;
    for (const Part& p : c.parts) {
        if (c.single) out.push_back({"", p.kind});
        else out.push_back({p.spec.id, p.kind, name_latex(p.spec.id), "\\(" + asked(p).latex + "\\)" + (p.kind == Kind::polar ? " in polar form" : "")});
    }
    return out;
}

std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char ch : s) h = (h ^ ch) * 1099511628211ULL;
    return h;
}

std::string family_name(const std::string& json) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(json)));
    return std::string(kExpressionFamily) + ":" + std::string(hex, 12);
}

FunctionFamily* make_family(const std::shared_ptr<const Compiled>& c, const std::string& json) {
    const std::vector<PartInfo> parts = parts_of(*c);
    const Written summary = write(c->parts.front().tree, c->parts.front().tree.root);
    auto* f = new ExpressionFamily(family_name(json), c->single ? summary.text : "a teacher's exercise in parts", params_of(*c), parts, json);
    f->draws([c, f](Rng& rng) {
         std::string why, where;  // where: the given or part the last failure is about ("" the ask)
         for (int attempt = 0; attempt < kDrawAttempts; ++attempt) {
             Params drawn;
             for (const Given& g : c->def.given)
                 if (g.draw != Given::Draw::fixed) drawn.emplace_back(g.name, drawn_text(g, rng));
             // the drawn values only: ParamSet fills in the fixed ones as the family's defaults
             try {
                 Values v = given_values(*c, ParamSet(*f, drawn));
                 for (const Part& p : c->parts) {
                     where = p.spec.id;
                     v[p.spec.id] = evaluate(p.tree, v);
                 }
                 return drawn;
             } catch (const ParamError& e) {
                 why = e.what(), where = e.param();
             } catch (const Error& e) {
                 why = e.what();
             }
         }
         const bool drawn = std::any_of(c->def.given.begin(), c->def.given.end(), [](const Given& g) { return g.draw != Given::Draw::fixed; });
         throw ParamError(where, (drawn ? "no draw of the given values makes this exercise possible: " : "cannot be worked out: ") + why);
     })
        ->solves([c](const ParamSet& ps) {
            std::vector<Step> steps;
            Values v = given_values(*c, ps);
            Worked worked;  // what one part works out, the next uses without working it again
            Solution s;
            for (std::size_t k = 0; k < c->parts.size(); ++k) {
                const Part& p = c->parts[k];
                if (!c->single)  // each part's working under its letter, as the sheet asks it
                    steps.push_back(make_step(prose(std::string("(") + char('a' + k % 26) + ") ") + inline_math(asked(p)), {}));
                const Value value = evaluate(p.tree, v, &steps, nullptr, &worked);
                if (!p.spec.id.empty()) v[p.spec.id] = value;
                s.answers.push_back({p.spec.id, value});
            }
            s.statement = c->def.statement.empty() ? written_statement(*c, ps) : teacher_statement(*c, ps);
            s.steps = std::move(steps);
            return s;
        })
        ->misconceptions_from([c](const ParamSet& ps, const std::string& part) { return part_mistakes(*c, ps, part_named(*c, part)); })
        ->also_accepts([c](const ParamSet& ps, const std::string& part) { return part_accepted(*c, ps, part_named(*c, part)); })
        ->pictured(figure_of(*c))
        ->leaves_room(c->single ? "6cm" : "4cm")
        ->drawn_with(c->rules);
    if (!c->single) f->in_steps(chain_of(c, parts));
    return f;
}

}  // namespace

namespace {

/// Every text of the definition is UTF-8 (the key is JSON, which holds nothing else), and
/// none but the statement holds a control character (each message quotes the text in one line).
void check_text(const Definition& d) {
    const auto check = [](const std::string& text, const std::string& field, bool lines_allowed) {
        if (!valid_utf8(text)) throw DefinitionError(field, 0, "is not valid UTF-8 text");
        std::size_t column = 1;
        for (unsigned char c : text) {
            if ((c < 0x20 && !(lines_allowed && (c == '\n' || c == '\t'))) || c == 0x7f)
                throw DefinitionError(field, column, "contains a control character (a line break?)");
            if ((c & 0xC0) != 0x80) ++column;
        }
    };
    for (const Given& g : d.given) {
        check(g.name, "given", false);
        check(g.value, "given." + g.name, false);
        for (const std::string& a : g.angles) check(a, "given." + g.name, false);
    }
    for (const PartSpec& p : d.parts) {
        check(p.id, "parts", false);
        check(p.expression, p.id.empty() ? "ask" : "parts." + p.id, false);
    }
    check(d.statement, "statement", true);
}

}  // namespace

namespace {

/// A family of the registry and the definition it was made from, compiled.
struct Made {
    const Family* family = nullptr;
    std::shared_ptr<const Compiled> compiled;
};

/// The definition's entry in the registry, made (and its first draw tried) the first time.
const Made& made_of(const Definition& definition) {
    check_text(definition);
    const std::string json = definition.to_json();
    static std::mutex mutex;
    // never destroyed, as the registry's families: they live as long as the program
    static auto* families = new std::map<std::string, Made>;
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (auto it = families->find(json); it != families->end()) return it->second;
    }
    const std::shared_ptr<const Compiled> c = compile(definition);
    std::unique_ptr<const Family> made(make_family(c, json));  // kept only if it can be drawn
    (void)declared(static_cast<const FunctionFamily*>(made.get()));
    // a first draw, so that a definition no draw can satisfy fails here, with its line
    Rng rng(derive_seed(0, 0, "expression"));
    try {
        (void)made->draw(rng);
    } catch (const ParamError& e) {
        const bool given = std::any_of(definition.given.begin(), definition.given.end(), [&](const Given& g) { return g.name == e.param(); });
        throw DefinitionError(given ? "given." + e.param() : e.param().empty() ? "ask" : "parts." + e.param(), 0, e.what());
    }
    std::lock_guard<std::mutex> lock(mutex);
    const auto [it, added] = families->emplace(json, Made{made.get(), c});
    if (added) (void)made.release();  // another thread may have made the same one meanwhile
    return it->second;
}

}  // namespace

const Family& expression_family(const Definition& definition) { return *made_of(definition).family; }

std::vector<std::string> unused_given(const Definition& definition) {
    const Compiled& c = *made_of(definition).compiled;
    std::vector<std::string> out;
    for (const Given& g : definition.given) {
        const bool used = definition.statement.find("{{" + g.name + "}}") != std::string::npos ||
                          std::any_of(c.parts.begin(), c.parts.end(), [&](const Part& p) {
                              const auto names = names_used(p.tree);
                              return std::find(names.begin(), names.end(), g.name) != names.end();
                          });
        if (!used) out.push_back(g.name);
    }
    return out;
}

const Family& expression_family(const std::string& definition_json) {
    return expression_family(Definition::from_json(definition_json));
}

}  // namespace hamilton::expression
