// libFuzzer harness: any bytes as a teacher's expression through hamilton::fuzz::expression_one
// (tests/fuzz/harness.h). An exception escaping it, or a sanitizer report, is a crash.
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)hamilton::fuzz::expression_one(data, size);
    return 0;
}
