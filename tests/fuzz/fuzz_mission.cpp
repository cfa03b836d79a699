// Mission scripts (onboard/mission): RLLC commands plus WAIT and # comments, as a user writes
// them. A bad script must give an error naming the line, never a crash or an exception.
#include <string>

#include "fuzz_target.h"
#include "kestrel/mission/mission_script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::string error;
    const auto script = kestrel::mission::parseMission(text, "fuzz.rllc", &error);
    if (!script) {
        fuzzCheck(!error.empty(), "mission refused without a reason");
        return 0;
    }
    for (const auto& step : script->steps) {
        fuzzCheck(step.line >= 1, "mission step without a line number");
        if (step.command.verb == "WAIT") {
            const auto s = kestrel::mission::waitSeconds(step.command);
            fuzzCheck(!s || *s >= 0, "WAIT with a negative duration accepted");
        }
    }
    return 0;
}
