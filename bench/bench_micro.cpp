// Micro-benchmarks: reading an answer, deciding equivalence, solving one exercise of each
// family with its steps, and printing it. Run: build-bench/bench/bench_micro
#include "algebra/exact_zero.h"
#include "algebra/reader.h"
#include "families/expression/exercise.h"
#include "families/family.h"
#include "generator/printers.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>
#include <ginac/ginac.h>

namespace {

using namespace hamilton;

void BM_read_quaternion(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(read_answer("1/30 (2 + 3i - j - 4k)"));
}
BENCHMARK(BM_read_quaternion);

void BM_read_polar(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(read_answer("3√2(cos(π/4) + i sin(π/4))"));
}
BENCHMARK(BM_read_polar);

void BM_read_latex(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(read_answer("\\frac{\\sqrt{2}}{2}\\left(1+k\\right)"));
}
BENCHMARK(BM_read_latex);

void BM_equal_radicals(benchmark::State& state) {
    const GiNaC::ex a = GiNaC::sqrt(GiNaC::ex(6)) / 4 + GiNaC::sqrt(GiNaC::ex(2)) / 4;
    const GiNaC::ex b = GiNaC::sqrt(GiNaC::ex(2)) * (1 + GiNaC::sqrt(GiNaC::ex(3))) / 4;
    for (auto _ : state) benchmark::DoNotOptimize(equal_exactly(a, b));
}
BENCHMARK(BM_equal_radicals);

void BM_equal_nested(benchmark::State& state) {
    const GiNaC::ex a = GiNaC::sqrt(2 + GiNaC::sqrt(GiNaC::ex(3)));
    const GiNaC::ex b = (GiNaC::sqrt(GiNaC::ex(6)) + GiNaC::sqrt(GiNaC::ex(2))) / 2;
    for (auto _ : state) benchmark::DoNotOptimize(equal_exactly(a, b));
}
BENCHMARK(BM_equal_nested);

void BM_solve(benchmark::State& state, const std::string& family, const Params& params) {
    const Family* f = find_family(family);
    for (auto _ : state) benchmark::DoNotOptimize(f->solve(params));
}
BENCHMARK_CAPTURE(BM_solve, rotation_point, std::string("rotation.point"),
                  Params{{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
BENCHMARK_CAPTURE(BM_solve, rotation_point_30deg, std::string("rotation.point"),
                  Params{{"point", "(1,2,3)"}, {"axis", "(1,2,2)"}, {"angle", "30deg"}});
BENCHMARK_CAPTURE(BM_solve, rotation_triangle, std::string("rotation.triangle"),
                  Params{{"a", "(1,-1,0)"}, {"b", "(2,1,-1)"}, {"c", "(-1,1,2)"}, {"axis", "(0,0,1)"}, {"angle", "60deg"}});
BENCHMARK_CAPTURE(BM_solve, quaternion_product, std::string("quaternion.product"), Params{{"p", "2+3i+k"}, {"q", "4+2i+3j"}});
BENCHMARK_CAPTURE(BM_solve, quaternion_inverse, std::string("quaternion.inverse"), Params{{"q", "2-3i+j+4k"}});
BENCHMARK_CAPTURE(BM_solve, complex_polar, std::string("complex.polar"), Params{{"z", "-sqrt(6)-sqrt(2)i"}});
BENCHMARK_CAPTURE(BM_solve, rotation_matrix, std::string("rotation.matrix"), Params{{"axis", "(1,2,2)"}, {"angle", "60deg"}});

/// A teacher's expression solved with every step, beside the family that computes the same
/// (the BM_solve lines above, same values): the ratio is what writing it yourself costs.
void BM_solve_expression(benchmark::State& state, const std::string& ask, const Params& given) {
    const Family& f = expression::expression_family(expression::single_ask(ask, given));
    for (auto _ : state) benchmark::DoNotOptimize(f.solve({}));
}
BENCHMARK_CAPTURE(BM_solve_expression, rotation_point, std::string("rotate(r, u, t)"),
                  Params{{"r", "(1,2,3)"}, {"u", "(1,1,1)"}, {"t", "120deg"}});
BENCHMARK_CAPTURE(BM_solve_expression, rotation_point_30deg, std::string("rotate(r, u, t)"),
                  Params{{"r", "(1,2,3)"}, {"u", "(1,2,2)"}, {"t", "30deg"}});
BENCHMARK_CAPTURE(BM_solve_expression, quaternion_product, std::string("p q"), Params{{"p", "2+3i+k"}, {"q", "4+2i+3j"}});
BENCHMARK_CAPTURE(BM_solve_expression, quaternion_inverse, std::string("inv(q)"), Params{{"q", "2-3i+j+4k"}});
BENCHMARK_CAPTURE(BM_solve_expression, complex_polar, std::string("polar(z)"), Params{{"z", "-sqrt(6)-sqrt(2)i"}});
BENCHMARK_CAPTURE(BM_solve_expression, rotation_matrix, std::string("matrix(rotor(u, t))"), Params{{"u", "(1,2,2)"}, {"t", "60deg"}});
BENCHMARK_CAPTURE(BM_solve, quaternion_sandwich, std::string("quaternion.sandwich"), Params{{"p", "2+3i+k"}, {"q", "4+2i+3j"}});
BENCHMARK_CAPTURE(BM_solve_expression, quaternion_sandwich, std::string("p q conj(p)"), Params{{"p", "2+3i+k"}, {"q", "4+2i+3j"}});
BENCHMARK_CAPTURE(BM_solve_expression, composite_of_three, std::string("matrix(rotor(c, t) rotor(b, t) rotor(a, t)) rotate(r, a, t)"),
                  Params{{"a", "(1,0,0)"}, {"b", "(0,1,0)"}, {"c", "(0,0,1)"}, {"t", "30deg"}, {"r", "(1,2,3)"}});

void BM_render_json(benchmark::State& state) {
    const Solution s = find_family("rotation.point")->solve({{"point", "(1,2,3)"}, {"axis", "(1,1,1)"}, {"angle", "120deg"}});
    for (auto _ : state) benchmark::DoNotOptimize(render_json(s).dump());
}
BENCHMARK(BM_render_json);

}  // namespace

BENCHMARK_MAIN();
