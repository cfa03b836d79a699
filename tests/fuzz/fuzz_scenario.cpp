// Scenario files (onboard/sim/environment): shapes, take-off pose, radiation sources, bounds. A
// bad file must give "file:line: reason", never a crash or an exception; an accepted one must
// build a World. Mesh paths resolve against a folder that does not exist, so the fuzzer does not
// wander the file system through mesh directives (absolute paths still reach the mesh loader).
#include <string>

#include "fuzz_target.h"
#include "kestrel/sim/scenario.h"
#include "kestrel/sim/world.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::string error;
    const auto scenario =
        kestrel::sim::parseScenario(text, "fuzz.scn", "/nonexistent-kestrel-fuzz", &error);
    if (!scenario) {
        fuzzCheck(error.rfind("fuzz.scn", 0) == 0, "scenario error does not name the file");
        return 0;
    }
    const auto world = kestrel::sim::buildWorld(*scenario);
    fuzzCheck(world != nullptr, "an accepted scenario built no World");
    return 0;
}
