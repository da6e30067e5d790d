// Seeded draws, identical on every platform.
#include "families/random.h"

namespace hamilton {

long Rng::uniform(long lo, long hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    // rejection sampling: drop the top partial block so every value is equally likely
    const std::uint64_t limit = span == 0 ? 0 : (~std::uint64_t{0} / span) * span;
    std::uint64_t r = engine_();
    while (limit != 0 && r >= limit) r = engine_();
    return lo + static_cast<long>(span == 0 ? r : r % span);
}

long Rng::nonzero(long m) {
    const long v = uniform(1, m);
    return coin() ? v : -v;
}

namespace {
// splitmix64: a fixed, well-mixed hash step
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}
}  // namespace

std::uint64_t derive_seed(std::uint64_t sheet_seed, int variant, std::string_view exercise_id, int attempt) {
    std::uint64_t h = mix(sheet_seed);
    for (unsigned char c : exercise_id) h = mix(h ^ c);
    h = mix(h ^ static_cast<std::uint64_t>(variant));
    return mix(h ^ static_cast<std::uint64_t>(attempt));
}

std::uint64_t student_seed(std::uint64_t sheet_seed, std::string_view student) {
    std::uint64_t h = mix(sheet_seed ^ 0x53545544454e54ULL);  // "STUDENT": apart from the variant seeds
    for (unsigned char c : student) h = mix(h ^ c);
    return mix(h ^ student.size());
}

}  // namespace hamilton
