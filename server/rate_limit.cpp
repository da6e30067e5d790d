// Token buckets behind one mutex: a request costs one token; tokens come back at per_second.
#include "server/rate_limit.h"

#include <algorithm>
#include <cmath>

namespace hamilton::server {

RateLimiter::RateLimiter(double per_second, double burst, std::size_t max_keys)
    : per_second_(per_second), burst_(burst), max_keys_(max_keys) {}

bool RateLimiter::allow(const std::string& key) {
    const Clock::time_point now = Clock::now();
    std::lock_guard<std::mutex> lock(mu_);
    auto it = buckets_.find(key);
    if (it == buckets_.end()) {
        if (buckets_.size() >= max_keys_) forget_full(now);
        it = buckets_.emplace(key, Bucket{burst_, now}).first;
    }
    Bucket& b = it->second;
    const double elapsed = std::chrono::duration<double>(now - b.last).count();
    b.tokens = std::min(burst_, b.tokens + elapsed * per_second_);
    b.last = now;
    if (b.tokens < 1) return false;
    b.tokens -= 1;
    return true;
}

int RateLimiter::retry_after_seconds() const {
    // a refused bucket holds under one token, and one comes back every 1/per_second seconds
    return std::max(1, static_cast<int>(std::ceil(1 / per_second_)));
}

void RateLimiter::forget_full(Clock::time_point now) {
    for (auto it = buckets_.begin(); it != buckets_.end();) {
        const double elapsed = std::chrono::duration<double>(now - it->second.last).count();
        if (it->second.tokens + elapsed * per_second_ >= burst_) it = buckets_.erase(it);
        else ++it;
    }
}

}  // namespace hamilton::server
