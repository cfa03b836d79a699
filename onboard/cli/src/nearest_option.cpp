#include "kestrel/cli/nearest_option.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <vector>

namespace kestrel::cli {

std::size_t editDistance(std::string_view a, std::string_view b) {
    // d[i][j]: the distance between a's first i and b's first j characters.
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i)
        d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j)
        d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + substitution});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);  // two letters swapped
        }
    }
    return d[a.size()][b.size()];
}

std::optional<std::string> nearestName(std::string_view typed,
                                       const std::vector<std::string>& names) {
    if (typed.empty()) return std::nullopt;
    auto sharedStart = [&](const std::string& name) {
        std::size_t n = 0;
        while (n < typed.size() && n < name.size() && typed[n] == name[n])
            ++n;
        return n;
    };
    std::optional<std::string> best;
    std::size_t best_distance = 0;
    for (const std::string& name : names) {
        const std::size_t d = editDistance(typed, name);
        if (!best || d < best_distance ||
            (d == best_distance && sharedStart(name) > sharedStart(*best))) {
            best = name;
            best_distance = d;
        }
    }
    if (best && best_distance <= std::max<std::size_t>(1, typed.size() / 3)) return best;
    // An abbreviation: CLI11 2.1 matches no prefixes, but the intent is plain when only one
    // name starts so.
    std::optional<std::string> only;
    for (const std::string& name : names) {
        if (name.rfind(typed, 0) != 0) continue;
        if (only) return std::nullopt;
        only = name;
    }
    return only;
}

std::optional<std::string> nearestOption(const CLI::App& app, std::string_view typed) {
    const auto eq = typed.find('=');
    if (eq != std::string_view::npos) typed = typed.substr(0, eq);
    while (!typed.empty() && typed.front() == '-')
        typed.remove_prefix(1);
    std::vector<std::string> names;
    for (const CLI::Option* option : app.get_options()) {
        for (const std::string& name : option->get_lnames())
            names.push_back(name);
    }
    const auto near = nearestName(typed, names);
    if (!near) return std::nullopt;
    return "--" + *near;
}

}  // namespace kestrel::cli
