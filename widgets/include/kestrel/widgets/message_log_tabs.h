// The message log's quick-filter tabs (the seed's Fig. 5.19: General, Warnings, Errors, Fatals,
// Safety, Server, Broadcaster, Devices, Target, RLLC). A tab selects rows by level (type tabs) or
// by source name (source tabs); the mapping is a fixed table here, documented in
// widgets/README-message-log.md, so the station and its tests agree on what each tab shows.
//
// Type tabs (exactly that level, any source):
//   General = every row · Warnings = warning · Errors = error · Fatals = fatal
// Source tabs (any level; the source compared case-insensitively, exactly):
//   Safety      Safety, Checklist, Watchdog, Failsafe, Geofence, Battery
//   Server      Server, Daemon, Session, Messenger
//   Broadcaster Broadcaster, Telemetry, Stream
//   Devices     Devices, Lidar, Imu, Sonar, Baro, Dosimeter, Sensors, Motors, Sim, Gamepad
//   Target      Target, Control, Planner, Mission, Navigation, Estimator, Slam, PieEye
//   RLLC        RLLC, Link, Station
// A source not in any list appears under General (and its level's type tab) only.
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

#include "kestrel/widgets/message_log_model.h"

namespace kestrel::widgets {

struct MessageTab {
    QString id;           // stable key (settings, tests): "general", "warnings", ..., "rllc"
    const char* title;    // English, translated in MessageLogView's context
    unsigned levels;      // bit i = MessageLevel i accepted
    QStringList sources;  // empty = any source; else one of these (case-insensitive)
};

inline constexpr unsigned kAllLevels = (1u << kMessageLevelCount) - 1u;

const std::vector<MessageTab>& messageTabs();
int messageTabIndex(const QString& id);  // -1 when unknown
bool tabAccepts(const MessageTab& tab, MessageLevel level, const QString& source);
// The type tab of a level: General for Info, else Warnings/Errors/Fatals.
int messageTabForLevel(MessageLevel level);

}  // namespace kestrel::widgets
