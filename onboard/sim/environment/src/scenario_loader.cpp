// Finding and reading scenario files: built-in names and paths (scenario.h).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kestrel/sim/scenario.h"

namespace kestrel::sim {

namespace fs = std::filesystem;

std::string builtinScenarioDirectory() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const fs::path installed = exe.parent_path() / ".." / "share" / "kestrel" / "scenarios";
        if (fs::is_directory(installed, ec)) return fs::weakly_canonical(installed, ec).string();
    }
#ifdef KESTREL_SCENARIO_DIR
    if (fs::is_directory(KESTREL_SCENARIO_DIR, ec)) return KESTREL_SCENARIO_DIR;
#endif
    return {};
}

std::vector<std::string> builtinScenarioNames() {
    std::vector<std::string> names;
    const std::string dir = builtinScenarioDirectory();
    if (dir.empty()) return names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.is_regular_file() && entry.path().extension() == ".scn")
            names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::optional<Scenario> loadScenario(const std::string& name_or_path, std::string* error) {
    auto fail = [&](const std::string& reason) -> std::optional<Scenario> {
        if (error) *error = reason;
        return std::nullopt;
    };
    std::error_code ec;
    fs::path path = name_or_path;
    const bool looks_like_name = !name_or_path.empty() &&
                                 name_or_path.find('/') == std::string::npos &&
                                 path.extension() != ".scn";
    if (looks_like_name) {
        const std::string dir = builtinScenarioDirectory();
        const fs::path builtin = fs::path(dir) / (name_or_path + ".scn");
        if (!dir.empty() && fs::is_regular_file(builtin, ec)) {
            path = builtin;
        } else if (!fs::is_regular_file(path, ec)) {
            std::string known;
            for (const auto& n : builtinScenarioNames())
                known += (known.empty() ? "" : ", ") + n;
            return fail("unknown scenario '" + name_or_path + "' (built-in: " +
                        (known.empty() ? "none found" : known) + "; or give a .scn file path)");
        }
    }
    if (!fs::is_regular_file(path, ec)) return fail(path.string() + ": file not found");
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(path.string() + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    return parseScenario(text.str(), path.string(), path.parent_path().string(), error);
}

}  // namespace kestrel::sim
