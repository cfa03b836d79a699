#include "kestrel/cli/parse_arguments.h"

#include <CLI/CLI.hpp>
#include <optional>

#include "kestrel/cli/nearest_option.h"

namespace kestrel::cli {
namespace {

ParseOutcome refused(std::string error) {
    return {ParseOutcome::Kind::Error, std::move(error)};
}

// "--name=VALUE" where the option's kind forbids it (the header's first two rules).
std::optional<std::string> badInlineValue(const CLI::App& app,
                                          const std::vector<std::string>& args) {
    for (const std::string& arg : args) {
        if (arg == "--") break;  // the rest are not options
        if (arg.rfind("--", 0) != 0) continue;
        const auto eq = arg.find('=');
        if (eq == std::string::npos) continue;
        const std::string name = arg.substr(0, eq);
        const CLI::Option* option = app.get_option_no_throw(name);
        if (!option) continue;  // unknown: CLI11 refuses it, with our suggestion
        if (option->get_items_expected_max() == 0) return name + " takes no value";
        if (eq + 1 == arg.size()) {
            return name + "= has no value (give it after '=' or as the next argument)";
        }
    }
    return std::nullopt;
}

}  // namespace

std::string unknownArgumentError(const CLI::App& app, const std::string& argument) {
    if (argument.empty() || argument.front() != '-') {
        // An app with arguments of its own (kestrel-tool postprocess LOG) was given one too many.
        const bool positionals =
            !app.get_options([](const CLI::Option* o) { return o->get_positional(); }).empty();
        if (positionals) return "unexpected argument '" + argument + "' (see --help)";
        return "unexpected argument '" + argument + "' (options start with --; see --help)";
    }
    if (const auto near = nearestOption(app, argument)) {
        return "unknown option '" + argument + "': did you mean " + *near + "? (see --help)";
    }
    return "unknown option '" + argument + "' (see --help)";
}

ParseOutcome parseArguments(CLI::App& app, const std::vector<std::string>& args) {
    if (auto why = badInlineValue(app, args)) return refused(*why);
    // CLI11 takes the arguments last first.
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    try {
        app.parse(reversed);
    } catch (const CLI::CallForHelp&) {
        // Help is decided before the unknown arguments are looked at; a typo still wins.
        if (app.remaining_size() > 0) return refused(unknownArgumentError(app, app.remaining()[0]));
        return {ParseOutcome::Kind::Help, {}};
    } catch (const CLI::CallForAllHelp&) {
        if (app.remaining_size() > 0) return refused(unknownArgumentError(app, app.remaining()[0]));
        return {ParseOutcome::Kind::Help, {}};
    } catch (const CLI::RequiredError& e) {
        // CLI11 checks what is required before what is unknown, but a misspelt required option
        // (--cvs for --csv) is the one mistake: say that.
        if (app.remaining_size() > 0) return refused(unknownArgumentError(app, app.remaining()[0]));
        return refused(e.what());
    } catch (const CLI::ExtrasError&) {
        const auto rest = app.remaining();
        return refused(unknownArgumentError(app, rest.empty() ? std::string() : rest[0]));
    } catch (const CLI::ParseError& e) {
        return refused(e.what());
    }
    return {};
}

}  // namespace kestrel::cli
