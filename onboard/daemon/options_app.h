// kestrel-onboard's options declared to CLI11: each option's name, value name, help lines (with
// its default and units) and check function, bound to an Options. Internal to options.cpp: it
// parses with it (parseCommandLine) and prints its help (usageText); options.h stays the
// interface.
//
// Checks, with the limits the daemon has always enforced: numbers follow RLLC's grammar
// (RLLC.md §2.4: no inf, nan or hex) and their range; enumerations are CLI::IsMember; --listen
// and --fault go through their domain parsers (parseListenAddress, parseFaultOption), whose
// message is the error as it stands. The rules between options (--seed needs --sim, ...) are
// parseCommandLine's, after the parse.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>

#include "options.h"

namespace kestrel::daemon {

// The app writes into `out` while it parses; `out` must outlive it.
std::unique_ptr<CLI::App> makeOptionsApp(Options& out);

}  // namespace kestrel::daemon
