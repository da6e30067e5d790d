// Notations added for issue 22: a bare function argument ends at its degree sign, vulgar
// fractions, r∠θ; and a bound on work met by a well-formed answer is a resource bound.
#include <doctest/doctest.h>

#include "algebra/exact.h"
#include "algebra/reader.h"

#include <ginac/ginac.h>

using namespace hamilton;
using namespace GiNaC;

namespace {
ex component(const std::string& typed, std::size_t i) { return read_answer(typed).value.components.at(i); }
}

TEST_CASE("reader: a bare function argument ends at its degree sign") {
    const Reading r = read_answer("cos36° + sin36° (i+j)/√2");
    CHECK(r.value.kind == Kind::quaternion);
    CHECK(r.plain == "cos(36deg) + (sin(36deg)*(i + j))/sqrt(2)");
    CHECK(canonical(r.value.components[1] - sin(Pi / 5) / sqrt(ex(2))).is_zero());
    CHECK(canonical(r.value.components[2] - r.value.components[1]).is_zero());
    CHECK(canonical(component("sin 30°*2", 0) - 1).is_zero());  // sin(30°)·2
    CHECK(canonical(component("sin 30°/2", 0) - numeric(1, 4)).is_zero());
    CHECK(canonical(component("cos 22°30′", 0) - cos(Pi / 8)).is_zero());
    CHECK(canonical(component("sin 2 pi/3", 0) - sin(2 * Pi / 3)).is_zero());  // no degree sign: as before
}

TEST_CASE("reader: vulgar fractions") {
    CHECK(component("½", 0) == numeric(1, 2));
    CHECK(component("¼ + ¾", 0) == 1);
    CHECK(component("⅔", 0) == numeric(2, 3));
    CHECK(component("⅞", 0) == numeric(7, 8));
    const Reading r = read_answer("½ + ⅓i");
    CHECK(r.value.kind == Kind::complex);
    CHECK(r.value.components[1] == numeric(1, 3));
    CHECK(r.plain == "1/2 + (1/3)*i");
    CHECK(component("4^½", 0) == 2);
    CHECK_THROWS_AS(read_answer("3½"), ReadError);  // a mixed number is ambiguous: 3 + 1/2 or 3·1/2
}

TEST_CASE("reader: r∠θ is the polar form r cis θ") {
    const Reading r = read_answer("2∠45°");
    CHECK(r.value.kind == Kind::polar);
    CHECK(r.value.components[0] == 2);
    CHECK(canonical(r.value.components[1] - Pi / 4).is_zero());
    const Reading n = read_answer("6∠-30°");
    CHECK(n.value.kind == Kind::polar);
    CHECK(canonical(n.value.components[1] + Pi / 6).is_zero());
    CHECK(read_answer("∠(π/3)").value.kind == Kind::polar);
    CHECK(read_answer("2∠(π/4) + 1").value.kind == Kind::complex);  // a sum is no polar form
}

TEST_CASE("reader: work bounds are resource bounds, syntax errors are not") {
    std::string big = "(1+sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11))";
    std::string text = big;
    for (int k = 0; k < 6; ++k) text += "*" + big;
    try {
        read_answer(text);
        FAIL("expected a bound");
    } catch (const ReadError& e) {
        CHECK(e.resource_bound());
    }
    try {
        read_answer("2 + + ");
        FAIL("expected a syntax error");
    } catch (const ReadError& e) {
        CHECK_FALSE(e.resource_bound());
    }
}
