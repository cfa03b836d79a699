// kestrel-tool: offline commands. `kestrel-tool COMMAND [ARGS]`; add a command by adding a row to
// kCommands (and its file). Each command parses its own arguments with CLI11 (command_line.h),
// and its --help is generated from its options.
#include <algorithm>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "bench_slam.h"
#include "cloud_accuracy_command.h"
#include "command.h"
#include "decode_command.h"
#include "diff_command.h"
#include "dose_sources.h"
#include "emulate_command.h"
#include "export.h"
#include "kestrel/cli/nearest_option.h"
#include "postprocess.h"
#include "slam_eval.h"

namespace {

using kestrel::tool::Command;

const Command kCommands[] = {
    {"cloud-accuracy", "distance of a cloud's points to a scenario's true surfaces",
     kestrel::tool::cloudAccuracyUsage, kestrel::tool::runCloudAccuracy},
    {"decode", "decode a raw device capture or a log's raw bytes (xbus, scip2, srf02)",
     kestrel::tool::decodeUsage, kestrel::tool::runDecode},
    {"diff", "compare two inspection clouds: aligned changes, clustered", kestrel::tool::diffUsage,
     kestrel::tool::runDiff},
    {"dose-sources", "locate radiation sources from a log's dose readings (position, activity)",
     kestrel::tool::doseSourcesUsage, kestrel::tool::runDoseSources},
    {"bench-slam", "benchmark thesis, kestrel and PCL ICP SLAM on one simulated flight",
     kestrel::tool::benchSlamUsage, kestrel::tool::runBenchSlam},
    {"emulate", "the simulator in real time behind emulated devices (pty, TCP)",
     kestrel::tool::emulateUsage, kestrel::tool::runEmulate},
    {"export", "write a black-box log as one CSV file per stream", kestrel::tool::exportUsage,
     kestrel::tool::runExport},
    {"log-info", "print a black-box log's header, streams and damage", kestrel::tool::logInfoUsage,
     kestrel::tool::runLogInfo},
    {"postprocess", "dense inspection cloud (PLY/PCD) from a black-box log",
     kestrel::tool::postprocessUsage, kestrel::tool::runPostprocess},
    {"scan", "print one simulated LiDAR scan of a scenario from a given pose",
     kestrel::tool::scanUsage, kestrel::tool::runScan},
    {"scenarios", "list the built-in scenarios", kestrel::tool::scenariosUsage,
     kestrel::tool::runScenarios},
    {"slam-eval", "score a SLAM mode on a CARMEN log against a relations file",
     kestrel::tool::slamEvalUsage, kestrel::tool::runSlamEval},
};

void printHelp(std::ostream& out) {
    out << "usage: kestrel-tool COMMAND [ARGS...]\n"
           "       kestrel-tool COMMAND --help\n\ncommands:\n";
    // The summaries in one column, past the longest name.
    std::size_t width = 0;
    for (const auto& c : kCommands)
        width = std::max(width, std::strlen(c.name) + 2);
    for (const auto& c : kCommands)
        out << "  " << c.name << std::string(width - std::strlen(c.name), ' ') << c.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        printHelp(std::cerr);
        return 2;
    }
    if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        printHelp(std::cout);
        return 0;
    }
    for (const auto& c : kCommands) {
        if (args[0] != c.name) continue;
        const std::vector<std::string> rest(args.begin() + 1, args.end());
        for (const auto& a : rest) {
            if (a == "--help" || a == "-h") {
                std::cout << c.usage();
                return 0;
            }
        }
        return c.run(rest, std::cout, std::cerr);
    }
    // As an unknown option (kestrel/cli/nearest_option.h): name the command meant, if one is near.
    std::vector<std::string> names;
    for (const auto& c : kCommands)
        names.emplace_back(c.name);
    std::cerr << "kestrel-tool: unknown command '" << args[0] << "'";
    if (const auto near = kestrel::cli::nearestName(args[0], names))
        std::cerr << ": did you mean " << *near << "?";
    std::cerr << "\n";
    printHelp(std::cerr);
    return 2;
}
