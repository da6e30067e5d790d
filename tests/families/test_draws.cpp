// Balanced draws: every drawn variant of an exercise is of the same kind of difficulty.
#include "algebra/reader.h"
#include "families/family.h"
#include "families/random.h"

#include "tests/test_support.h"

using namespace hamilton;
using hamilton::test::same;

namespace {

constexpr int kSeeds = 300;

}  // namespace

TEST_CASE("draws: every drawn complex parameter lies off the axes (regression: 4, -3, 4i among 30 polar variants)") {
    const unsigned long seed = hamilton::test::test_seed();
    int checked = 0;
    for (const Family* f : all_families()) {
        // the roots of 8 or of −16i are as much work as those of 2 + 2√3 i: complex.roots
        // draws z on an axis on purpose
        if (f->name() == "complex.roots") continue;
        for (int n = 0; n < kSeeds; ++n) {
            Rng rng(derive_seed(seed, n, f->name()));
            const Params p = f->draw(rng);
            for (const ParamInfo& info : f->params()) {
                if (info.type != ParamType::complex) continue;
                for (const auto& [name, text] : p) {
                    if (name != info.name) continue;
                    CAPTURE(f->name());
                    CAPTURE(text);
                    const Value z = read_answer(text).value;
                    REQUIRE(z.kind == Kind::complex);
                    CHECK_FALSE(same(z.components[0], 0));
                    CHECK_FALSE(same(z.components[1], 0));
                    ++checked;
                }
            }
        }
    }
    CHECK(checked >= 10 * kSeeds);  // add, sub, mul, div (z and w), reciprocal, …, polar, rotate, power
}

TEST_CASE("draws: a drawn quaternion.inverse divides by |q|^2 from 10 to 60 (regression: denominators 4 and 504)") {
    const unsigned long seed = hamilton::test::test_seed();
    const Family* f = find_family("quaternion.inverse");
    REQUIRE(f);
    for (int n = 0; n < kSeeds; ++n) {
        Rng rng(derive_seed(seed, n, f->name()));
        const Params p = f->draw(rng);
        CAPTURE(p[0].second);
        const Value q = read_answer(p[0].second).value;
        GiNaC::ex n2 = 0;
        for (const GiNaC::ex& c : q.components) n2 += c * c;
        const double norm2 = approx(n2);
        CHECK(norm2 >= 10);
        CHECK(norm2 <= 60);
    }
}

TEST_CASE("draws: a drawn rotation.point never lies on its axis (regression: 1 in 200 did, and r' = r)") {
    const unsigned long seed = hamilton::test::test_seed();
    const Family* f = find_family("rotation.point");
    REQUIRE(f);
    for (int n = 0; n < kSeeds; ++n) {
        Rng rng(derive_seed(seed, n, f->name()));
        const Params p = f->draw(rng);
        CAPTURE(p[0].second);
        CAPTURE(p[1].second);
        const Value r = read_answer(p[0].second).value, a = read_answer(p[1].second).value;
        // r × a by components: zero only when the point is on the axis
        const GiNaC::ex cx = r.components[1] * a.components[2] - r.components[2] * a.components[1];
        const GiNaC::ex cy = r.components[2] * a.components[0] - r.components[0] * a.components[2];
        const GiNaC::ex cz = r.components[0] * a.components[1] - r.components[1] * a.components[0];
        CHECK_FALSE((same(cx, 0) && same(cy, 0) && same(cz, 0)));
    }
}
