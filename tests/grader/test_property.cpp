// Random exercises of every family: the printed answer is accepted, a perturbed one never is.
#include <doctest/doctest.h>

#include "algebra/format.h"
#include "families/random.h"
#include "grader_support.h"

#include <ginac/ginac.h>

using namespace hamilton;
using namespace hamilton::test;

namespace {

unsigned long seed_for_test() {
    const char* env = std::getenv("HAMILTON_TEST_SEED");
    const unsigned long seed = env ? std::strtoul(env, nullptr, 10) : 20261213UL;
    MESSAGE("random property test seed: " << seed << " (set HAMILTON_TEST_SEED to replay)");
    return seed;
}

/// The answer as a student would type it from the printed solution.
std::string typed_form(const Value& v) { return show(v).text; }

}  // namespace

TEST_CASE("property: for drawn exercises of every family the printed answer is correct, a nudged one is not") {
    Rng rng(seed_for_test());
    std::size_t checked = 0;
    for (const Family* f : all_families()) {
        for (int round = 0; round < 6; ++round) {
            const Params params = f->draw(rng);
            const Solution s = f->solve(params);
            for (const auto& part : s.answers) {
                const std::string typed = typed_form(part.value);
                GradingOptions exact;
                exact.mode = GradingMode::exact;
                const Verdict right = check_answer(*f, params, part.part, exact, typed);
                CHECK_MESSAGE(right.correct, f->name() << " " << part.part << ": '" << typed << "' → "
                                                        << first_code(right) << ": " << right.message);
                // nudge each component by 1/1000 (θ by 1/1000 rad): never accepted, in any mode
                for (std::size_t i = 0; i < part.value.components.size(); ++i) {
                    Value nudged = part.value;
                    nudged.components[i] = nudged.components[i] + GiNaC::numeric(1, 1000);
                    const std::string wrong = typed_form(nudged);
                    for (GradingMode m : {GradingMode::exact, GradingMode::automatic}) {
                        GradingOptions o;
                        o.mode = m;
                        const Verdict v = check_answer(*f, params, part.part, o, wrong);
                        CHECK_MESSAGE(!v.correct, f->name() << " " << part.part << ": accepted '" << wrong << "'");
                    }
                    ++checked;
                }
            }
        }
    }
    MESSAGE(checked << " nudged answers rejected");
}
