// A pseudo-random source whose sequence is fixed by the seed on every platform.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

namespace hamilton {

/// std::mt19937_64 is specified bit for bit by the standard; the standard
/// distributions are not, so the mapping to ranges is our own (rejection sampling).
class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    /// Uniform in [lo, hi], lo ≤ hi.
    long uniform(long lo, long hi);
    /// Uniform nonzero integer in [-m, m].
    long nonzero(long m);
    bool coin() { return uniform(0, 1) == 1; }
    template <class T>
    const T& pick(const std::vector<T>& items) {
        return items[static_cast<std::size_t>(uniform(0, static_cast<long>(items.size()) - 1))];
    }

private:
    std::mt19937_64 engine_;
};

/// The seed of one exercise of one variant, derived from the sheet's seed so that
/// adding an exercise does not change the draws of the others.
std::uint64_t derive_seed(std::uint64_t sheet_seed, int variant, std::string_view exercise_id,
                          int attempt = 0);

/// The sheet seed of one student's personal variant: from the sheet's seed and the student's
/// id only, so adding a student (anywhere in the roster) changes no one else's sheet.
std::uint64_t student_seed(std::uint64_t sheet_seed, std::string_view student);

}  // namespace hamilton
