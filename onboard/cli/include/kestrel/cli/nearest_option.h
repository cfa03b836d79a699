// The valid option nearest to a mistyped one, for "unknown option '--sped': did you mean
// --speed?". CLI11 2.1 refuses an unknown option (CLI::ExtrasError) but suggests nothing.
//
// Nearest = the fewest single-character edits (insert, delete, substitute, swap two neighbours:
// the optimal-string-alignment distance, as typos go) between the names without their leading
// dashes, over every long name of the app's options (--help included). A suggestion is made only
// when it is plausible: at most a third of the typed name's length in edits (at least 1: --sped for
// --speed), or, failing that, when the typed name is the start of exactly one option (--tele for
// --telemetry-hz). Of equally near options the one sharing the longer start wins (--sped: --speed,
// not --seed), then the one declared first.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace kestrel::cli {

// The edit distance above between `a` and `b`.
std::size_t editDistance(std::string_view a, std::string_view b);

// `typed` as given ("--sped", "--sped=3" or "-x"); the suggestion with its dashes ("--speed").
std::optional<std::string> nearestOption(const CLI::App& app, std::string_view typed);

// The same choice among plain names (kestrel-tool's commands: "scna" → "scan").
std::optional<std::string> nearestName(std::string_view typed,
                                       const std::vector<std::string>& names);

}  // namespace kestrel::cli
