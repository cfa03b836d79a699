#include "command_line.h"

#include <ostream>

#include "arguments.h"
#include "kestrel/cli/parse_arguments.h"

namespace kestrel::tool {

std::unique_ptr<CLI::App> commandApp(const std::string& name, const std::string& description) {
    auto app = std::make_unique<CLI::App>(description, "kestrel-tool " + name);
    app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app->get_formatter()->column_width(24);
    app->set_help_flag("-h,--help", "print this help and exit");
    return app;
}

CLI::Validator number(std::function<bool(double)> ok, std::string why) {
    return CLI::Validator(
        [ok, why](std::string& text) -> std::string {
            double value = 0;
            try {
                value = parseDouble(text, "");
            } catch (const UsageError&) {
                return "'" + text + "' is not a number";
            }
            return ok && !ok(value) ? why : std::string();
        },
        "", "number");
}

CLI::Validator wholeNumber() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            try {
                parseUnsigned(text, "");
            } catch (const UsageError&) {
                return "'" + text + "' is not a whole number";
            }
            return {};
        },
        "", "whole number");
}

std::optional<int> parseCommandLine(CLI::App& app, const std::vector<std::string>& args,
                                    std::ostream& out, std::ostream& err) {
    const auto outcome = cli::parseArguments(app, args);
    switch (outcome.kind) {
        case cli::ParseOutcome::Kind::Parsed:
            return std::nullopt;
        case cli::ParseOutcome::Kind::Help:
            out << app.help();
            return 0;
        case cli::ParseOutcome::Kind::Error:
            break;
    }
    err << app.get_name() << ": " << outcome.error << "\n" << app.help();
    return 2;
}

}  // namespace kestrel::tool
