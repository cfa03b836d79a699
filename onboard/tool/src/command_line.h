// The command line of one kestrel-tool command over CLI11 (kestrel/cli/parse_arguments.h): the
// app every converted command declares its options on, and the one call that parses it and
// prints what the user must see. A command's --help is its app's generated help.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kestrel::tool {

// "kestrel-tool NAME" with the conventions of every command: a repeated option's last value
// wins, help in a 24-column layout (the hand-written usages' layout), -h/--help.
std::unique_ptr<CLI::App> commandApp(const std::string& name, const std::string& description);

// Check functions over arguments.h's number grammar (parseDouble, parseUnsigned), for an
// option's ->check(): "--voxel: 'x' is not a number", or `why` when `ok` refuses the value
// ("--voxel: must be >= 0"). CLI11 then converts the accepted text into the bound variable.
CLI::Validator number(std::function<bool(double)> ok = {}, std::string why = {});
CLI::Validator wholeNumber();

// Parses `args` (after the command's name) into `app`'s bindings. nullopt: parsed, run the
// command. Otherwise the exit status, after printing: the help on `out` (0), or
// "kestrel-tool NAME: ERROR" and the help on `err` (2, bad usage).
std::optional<int> parseCommandLine(CLI::App& app, const std::vector<std::string>& args,
                                    std::ostream& out, std::ostream& err);

}  // namespace kestrel::tool
