// The radiation sources of a flight as `kestrel-tool dose-sources LOG --json` estimates them
// (onboard/dose/README.md: the model, its assumptions, the criterion), for the mission report.
// The station never links onboard/ (ARCHITECTURE.md): the tool runs as a child process and its
// one JSON line is parsed here.
// Units: m (world frame), µSv/h at 1 m for activities, µSv/h for the background.
// runDoseSources blocks (the fit takes seconds to tens of seconds): for the --report command,
// not the GUI thread. parseDoseSourcesJson is pure.
#pragma once

#include <QByteArray>
#include <QString>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace kestrel::station {

struct DoseSourceEstimate {
    std::array<double, 3> position{0, 0, 0};        // m
    std::array<double, 3> position_sigma{0, 0, 0};  // m, 1σ per axis
    std::array<double, 3> semi_axes_95{0, 0, 0};    // m, the 95 % ellipsoid's semi-axes
    std::array<std::array<double, 3>, 3> axes{};    // unit axis j = axes[j] (world)
    double activity = 0;                            // µSv/h at 1 m, unshielded
    double activity_sigma = NAN;
    double activity_95_low = NAN, activity_95_high = NAN;
};

struct DoseSourcesResult {
    bool estimated = false;
    QString reason;     // why not, when !estimated
    QString criterion;  // the model choice ("QBIC")
    double background = NAN;
    double transmission = NAN;  // per mapped surface
    std::vector<DoseSourceEstimate> sources;
};

// nullopt + *error for anything but the tool's documented object.
std::optional<DoseSourcesResult> parseDoseSourcesJson(const QByteArray& json, QString* error);

// Runs `tool dose-sources LOG --json`; a tool that is missing, fails or times out gives
// estimated == false with the reason.
DoseSourcesResult runDoseSources(const QString& tool, const QString& log, int timeout_ms = 300000);

}  // namespace kestrel::station
