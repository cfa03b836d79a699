#include "kestrel/mission/mission_script.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "kestrel/protocol/verbs.h"

namespace kestrel::mission {
namespace {

const std::set<std::string>& missionVerbs() {
    static const std::set<std::string> verbs{"TAKEOFF", "LAND",   "HOLD", "GOTO", "MOVE",
                                             "YAW",     "ROTATE", "WAIT", "FAULT"};
    return verbs;
}

bool fail(std::string* error, const std::string& source, int line, const std::string& why) {
    if (error) *error = source + ":" + std::to_string(line) + ": " + why;
    return false;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

}  // namespace

std::optional<double> waitSeconds(const rllc::Message& wait) {
    if (wait.args.empty() || wait.args[0] == "reached") return std::nullopt;
    return rllc::parseNumber(wait.args[0]);
}

std::optional<MissionScript> parseMission(const std::string& text, const std::string& source_name,
                                          std::string* error) {
    MissionScript script;
    script.name = std::filesystem::path(source_name).stem().string();
    std::istringstream in(text);
    std::string raw;
    int line_no = 0;
    while (std::getline(in, raw)) {
        ++line_no;
        const auto hash = raw.find('#');
        const std::string line = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
        if (line.empty()) continue;
        const rllc::ParseResult parsed = rllc::parseLine(line);
        if (!parsed.ok()) {
            fail(error, source_name, line_no, parsed.error.text);
            return std::nullopt;
        }
        const rllc::Message& m = *parsed.message;
        if (m.verb == "VEL") {
            fail(error, source_name, line_no,
                 "VEL is not allowed in missions: it must be refreshed at >= 5 Hz by a live "
                 "pilot (use GOTO or MOVE)");
            return std::nullopt;
        }
        if (missionVerbs().count(m.verb) == 0) {
            fail(error, source_name, line_no,
                 m.verb +
                     " is not a mission command (TAKEOFF LAND HOLD GOTO MOVE YAW ROTATE "
                     "WAIT FAULT)");
            return std::nullopt;
        }
        if (m.verb == "WAIT" && m.args[0] != "reached") {
            const auto s = rllc::parseNumber(m.args[0]);
            if (!s || *s < 0 || *s > 3600) {
                fail(
                    error, source_name, line_no,
                    "WAIT takes `reached` or a duration from 0 to 3600 s, got '" + m.args[0] + "'");
                return std::nullopt;
            }
        }
        script.steps.push_back(MissionStep{line_no, m});
    }
    if (script.steps.empty()) {
        fail(error, source_name, line_no, "the mission has no commands");
        return std::nullopt;
    }
    return script;
}

std::optional<MissionScript> loadMission(const std::string& path, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (error) *error = path + ": cannot open mission file";
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseMission(text.str(), path, error);
}

}  // namespace kestrel::mission
