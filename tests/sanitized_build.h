// Whether this test binary was built with AddressSanitizer (-DHAMILTON_SANITIZE=ON): its time
// bounds are scaled, and its memory is not checked (ASan's shadow memory would dominate).
#pragma once

namespace hamilton::test {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

/// How much slower than the release build a time bound may be here.
constexpr double kSlowdown = kSanitized ? 10 : 1;

}  // namespace hamilton::test
