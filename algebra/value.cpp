// Value: kinds and constructors.
#include "algebra/value.h"

#include "common/error.h"

#include <stdexcept>

namespace hamilton {

namespace {
struct KindInfo {
    Kind kind;
    std::string_view name;
    std::size_t components;
};
constexpr KindInfo kKinds[] = {
    {Kind::scalar, "scalar", 1},         {Kind::complex, "complex", 2},
    {Kind::polar, "polar", 2},           {Kind::quaternion, "quaternion", 4},
    {Kind::point, "point", 3},           {Kind::matrix, "matrix", 9},
};
}  // namespace

std::string_view kind_name(Kind kind) {
    for (const auto& k : kKinds)
        if (k.kind == kind) return k.name;
    return "?";
}

Kind kind_from_name(std::string_view name) {
    for (const auto& k : kKinds)
        if (k.name == name) return k.kind;
    throw LookupError("kind_from_name(): unknown kind \"" + std::string(name) + "\"");
}

std::size_t component_count(Kind kind) {
    for (const auto& k : kKinds)
        if (k.kind == kind) return k.components;
    return 0;
}

Value Value::scalar(const GiNaC::ex& v) { return {Kind::scalar, {v}}; }
Value Value::complex(const GiNaC::ex& re, const GiNaC::ex& im) { return {Kind::complex, {re, im}}; }
Value Value::polar(const GiNaC::ex& r, const GiNaC::ex& theta) { return {Kind::polar, {r, theta}}; }
Value Value::point(const GiNaC::ex& x, const GiNaC::ex& y, const GiNaC::ex& z) {
    return {Kind::point, {x, y, z}};
}
Value Value::matrix(std::vector<GiNaC::ex> row_major) {
    if (row_major.size() != 9) throw InternalError("Value::matrix(): need 9 entries");
    return {Kind::matrix, std::move(row_major)};
}

}  // namespace hamilton
