// One call that parses a command line into a CLI::App's bindings and turns CLI11's exceptions
// into what a Kestrel program does next: run, print the help, or refuse with one precise line.
//
// Beyond CLI11 2.1's own parsing (a value as the next argument or after '='):
//   - "--flag=VALUE" is refused: "--tls takes no value" (CLI11 would read --tls=false as off).
//   - "--option=" is refused: "--key-file= has no value" (CLI11 2.1 would take the next argument
//     as the value, so `--key-file= --tls` would name a key file "--tls").
//   - an unknown option: "unknown option '--sped': did you mean --speed? (see --help)"
//     (nearest_option.h), or "unknown option '--bogus' (see --help)" when nothing is near.
//   - a stray word: "unexpected argument 'stray' (options start with --; see --help)", or
//     "unexpected argument 'stray' (see --help)" where the app takes arguments (positionals).
//   - --help with an unknown argument is that argument's error, not the help; so is a missing
//     required option beside an unknown one (--cvs for --csv: the typo is the mistake).
//   - any other refusal is CLI11's line, which names the option: "--seed: 1 required N missing",
//     or a check function's reason ("--speed: expected a factor ...").
// Nothing is printed; the caller prints the help (app.help()) or the error.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace kestrel::cli {

struct ParseOutcome {
    enum class Kind { Parsed, Help, Error };
    Kind kind = Kind::Parsed;
    std::string error;  // for Error: one line, naming the option or argument
};

// `args` without argv[0], in command-line order.
ParseOutcome parseArguments(CLI::App& app, const std::vector<std::string>& args);

// The line for an argument the app does not know (the rules above).
std::string unknownArgumentError(const CLI::App& app, const std::string& argument);

}  // namespace kestrel::cli
