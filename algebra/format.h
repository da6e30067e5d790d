// Printing exact values in the house style, as plain text and as LaTeX.
#pragma once

#include "algebra/value.h"

#include <ginac/ex.h>

#include <string>

namespace hamilton {

class Quaternion;

/// A piece of display mathematics in both notations: plain text for the terminal
/// (and for other CAS), LaTeX for sheets. Built by the functions below and concatenated.
struct Formula {
    std::string text;
    std::string latex;

    Formula() = default;
    Formula(std::string t, std::string l) : text(std::move(t)), latex(std::move(l)) {}
    /// The same characters in both notations (digits, operators, letters).
    static Formula same(const std::string& s) { return {s, s}; }

    Formula& operator+=(const Formula& o);
    friend Formula operator+(Formula a, const Formula& b) { return a += b; }
};

/// House style for an exact real (docs/HOUSE-STYLE.md): radicals reduced and combined
/// (√2·√3 → √6), no radical in a denominator, a sum over one common denominator
/// ((√6+√2)/4), π and atan written out. text() gives plain CAS syntax
/// ("sqrt(2)/2", "2*pi/3", "pi - atan(2)"); latex() gives "\frac{\sqrt{2}}{2}".
std::string text(const GiNaC::ex& e);
std::string latex(const GiNaC::ex& e);
Formula show(const GiNaC::ex& e);

/// 2 + 13i + 8j + 13k: zero terms dropped, no "+ -", no "1i"; coefficients that are
/// not single numbers go in brackets in text ("(sqrt(2)/2)k") and as fractions in LaTeX.
Formula show(const Quaternion& q);
/// The same, always writing all four terms ("1 + 0i + 0j + 0k"), as the notes do in checks.
Formula show_full(const Quaternion& q);
/// q written with the common denominator in front: \frac{1}{30}(2 + 3i - j - 4k).
Formula show_factored(const Quaternion& q);
/// Σ cₖ uₖ for units uₖ (Formula::same("i"), {"i^2","i^2"}, empty for the scalar term),
/// in the house style: zero terms dropped unless `full`, no "1i", no "+ -".
Formula show_linear(const std::vector<std::pair<GiNaC::ex, Formula>>& terms, bool full = false);
/// A value of any kind: x + yi, r(cos θ + i sin θ), (x, y, z), a pmatrix.
Formula show(const Value& v);

/// A value's components in plain CAS syntax (the contract's `components`).
std::vector<std::string> component_texts(const Value& v);

/// Text that came from outside (a title, a name, an answer) made safe inside LaTeX:
/// every special character escaped, so it cannot run TeX.
std::string latex_escape(const std::string& s);

}  // namespace hamilton
