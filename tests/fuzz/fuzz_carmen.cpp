// CARMEN logs and relation files (onboard/slam): real-world text from other tools. Malformed
// input must be reported as CarmenError (with the line), never crash or throw anything else.
#include <cmath>
#include <sstream>
#include <string>

#include "fuzz_target.h"
#include "kestrel/slam/carmen.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        std::istringstream in(text);
        const auto log = kestrel::slam::parseCarmen(in, "fuzz.clf");
        for (const auto& s : log.scans) {
            fuzzCheck(s.line >= 1, "a CARMEN scan without its line number");
            fuzzCheck(std::isfinite(s.scan.first_bearing) && std::isfinite(s.scan.bearing_step),
                      "a CARMEN scan with non-finite beam angles");
        }
    } catch (const kestrel::slam::CarmenError&) {
    }
    try {
        std::istringstream in(text);
        (void)kestrel::slam::parseRelations(in, "fuzz.relations");
    } catch (const kestrel::slam::CarmenError&) {
    }
    return 0;
}
