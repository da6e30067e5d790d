// Shared test helpers: exact values from plain text, exact comparison, printable values.
#pragma once

#include "algebra/exact.h"
#include "algebra/exact_zero.h"
#include "algebra/format.h"
#include "algebra/quaternion.h"
#include "algebra/value.h"

#include <doctest/doctest.h>
#include <ginac/ginac.h>

#include <cstdlib>
#include <string>

namespace hamilton::test {

/// An exact expression from GiNaC's plain syntax ("sqrt(6)/4 + 1/2", "2*Pi/3").
inline GiNaC::ex ex_of(const std::string& s) {
    static GiNaC::parser reader;
    return canonical(reader(s));
}

/// Exact equality by the sound zero test (never "unknown").
inline bool same(const GiNaC::ex& a, const GiNaC::ex& b) { return equal_exactly(a, b) == Truth::yes; }

inline bool same(const Quaternion& a, const std::string& w, const std::string& x, const std::string& y,
                 const std::string& z) {
    return same(a.w(), ex_of(w)) && same(a.x(), ex_of(x)) && same(a.y(), ex_of(y)) && same(a.z(), ex_of(z));
}

/// The seed of a random property test: HAMILTON_TEST_SEED or a fixed default, printed.
inline unsigned long test_seed() {
    const char* env = std::getenv("HAMILTON_TEST_SEED");
    const unsigned long seed = env ? std::strtoul(env, nullptr, 10) : 20261213UL;
    MESSAGE("random property test seed: " << seed << " (set HAMILTON_TEST_SEED to replay)");
    return seed;
}

}  // namespace hamilton::test

namespace doctest {
template <>
struct StringMaker<hamilton::Quaternion> {
    static String convert(const hamilton::Quaternion& q) { return hamilton::show(q).text.c_str(); }
};
template <>
struct StringMaker<GiNaC::ex> {
    static String convert(const GiNaC::ex& e) { return hamilton::text(e).c_str(); }
};
}  // namespace doctest
