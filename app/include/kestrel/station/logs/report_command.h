// `kestrel-station --report LOG -o DIR [--site TEXT] [--operator NAME]`: the mission report without
// a window (issue 8 §3). Prints each file written to stdout, errors to stderr. Needs a QApplication
// (any platform, offscreen included). Returns the process exit code: 0 written, 1 the log could not
// be read or a file not written.
#pragma once

#include <QString>

#include "kestrel/station/logs/mission_report.h"

namespace kestrel::station {

int runReportCommand(const QString& log, const QString& dir, const ReportOptions& options = {});

// True when `argv` asks for something that opens no window (--report, --help, --version) and
// there is no display to open: main() then selects Qt's offscreen platform before the
// QApplication exists, so these work on a headless machine too.
bool reportNeedsOffscreen(int argc, char** argv);

}  // namespace kestrel::station
