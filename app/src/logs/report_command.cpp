#include "kestrel/station/logs/report_command.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "kestrel/station/logs/flight_log_analysis.h"
#include "kestrel/station/logs/mission_report.h"

namespace kestrel::station {

int runReportCommand(const QString& log, const QString& dir, const ReportOptions& options) {
    std::string error;
    const std::optional<FlightAnalysis> analysis =
        analyseFlightLog(log.toStdString(), AnalysisOptions{}, &error);
    if (!analysis) {
        std::fprintf(stderr, "kestrel-station: --report: %s\n", error.c_str());
        return 1;
    }
    QStringList written;
    QString write_error;
    const bool ok = writeMissionReport(*analysis, dir, options, &written, &write_error);
    for (const QString& f : written)
        std::printf("wrote %s\n", qPrintable(f));
    if (!ok) {
        std::fprintf(stderr, "kestrel-station: --report: %s\n", qPrintable(write_error));
        return 1;
    }
    std::fputs(qPrintable(summaryText(*analysis)), stdout);
    return 0;
}

bool reportNeedsOffscreen(int argc, char** argv) {
    bool windowless = false;
    for (int i = 1; i < argc; ++i) {
        const char* a = argv[i];
        if (std::strcmp(a, "--report") == 0 || std::strncmp(a, "--report=", 9) == 0 ||
            std::strcmp(a, "--help") == 0 || std::strcmp(a, "-h") == 0 ||
            std::strcmp(a, "--help-all") == 0 || std::strcmp(a, "--version") == 0 ||
            std::strcmp(a, "-v") == 0)
            windowless = true;
    }
    if (!windowless || std::getenv("QT_QPA_PLATFORM")) return false;
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return !(display && *display) && !(wayland && *wayland);
}

}  // namespace kestrel::station
