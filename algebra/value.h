// Value: an exact mathematical answer of one of the contract's kinds, as plain components.
#pragma once

#include <ginac/ex.h>

#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

/// The answer kinds of CONTRACT.md. The component layout is fixed per kind:
/// scalar (v), complex (re, im), polar (r, theta), quaternion (w, x, y, z),
/// point (x, y, z), matrix (9 entries, row by row).
enum class Kind { scalar, complex, polar, quaternion, point, matrix };

/// The contract's name of a kind ("quaternion"); the inverse throws std::invalid_argument.
std::string_view kind_name(Kind kind);
Kind kind_from_name(std::string_view name);

/// How many components a value of this kind has.
std::size_t component_count(Kind kind);

struct Value {
    Kind kind = Kind::scalar;
    std::vector<GiNaC::ex> components;

    static Value scalar(const GiNaC::ex& v);
    static Value complex(const GiNaC::ex& re, const GiNaC::ex& im);
    static Value polar(const GiNaC::ex& r, const GiNaC::ex& theta);
    static Value point(const GiNaC::ex& x, const GiNaC::ex& y, const GiNaC::ex& z);
    static Value matrix(std::vector<GiNaC::ex> row_major);
};

}  // namespace hamilton
