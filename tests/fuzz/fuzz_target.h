// The libFuzzer entry point every target in tests/fuzz defines, and the checks they share.
//
// Each target is built two ways (tests/fuzz/CMakeLists.txt):
//  - KESTREL_FUZZ=ON (clang): a libFuzzer executable, run by scripts/fuzz.sh under ASan+UBSan;
//  - otherwise (GCC, CI): the same code linked with replay_main.cpp, a ctest that feeds every
//    file of tests/fuzz/corpus/<target>/ and tests/fuzz/regressions/<target>/ once.
// A target reports a finding by crashing: a sanitizer report, an uncaught exception, or
// fuzzCheck() failing (an invariant the code under test documents).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

// abort() with a message when `ok` is false: a contract broken on this input.
inline void fuzzCheck(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "fuzz check failed: %s\n", what);
        std::abort();
    }
}
