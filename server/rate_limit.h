// Rate limits: a token bucket per key (a session, or "no session"), refilled at a steady rate.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <unordered_map>

namespace hamilton::server {

/// `burst` requests at once, then `per_second` on average, per key. Thread-safe. Memory is
/// bounded: past max_keys buckets, those that have refilled completely are forgotten (a
/// full bucket is the same as no bucket).
class RateLimiter {
public:
    RateLimiter(double per_second, double burst, std::size_t max_keys = 100000);

    /// True if the key may make one more request now (and counts it); false: answer 429.
    bool allow(const std::string& key);
    /// Whole seconds after which a refused key has a token again (the 429's Retry-After).
    int retry_after_seconds() const;

private:
    using Clock = std::chrono::steady_clock;
    struct Bucket {
        double tokens;
        Clock::time_point last;
    };
    void forget_full(Clock::time_point now);

    double per_second_;
    double burst_;
    std::size_t max_keys_;
    std::mutex mu_;
    std::unordered_map<std::string, Bucket> buckets_;
};

}  // namespace hamilton::server
