// libFuzzer harness: any bytes through hamilton::fuzz::reader_one (tests/fuzz/harness.h).
// An exception escaping it (anything but the allowed error type, or a HarnessFailure)
// or a sanitizer report is a crash.
#include "harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)hamilton::fuzz::reader_one(data, size);
    return 0;
}
