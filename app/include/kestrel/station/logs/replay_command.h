// `kestrel-station --replay LOG [--replay-session N]`: the station's window on a recorded flight
// instead of a live link (issue 7 §3). The window is the live one (instruments, map, messages,
// console, inspector) on a ReplayLink, with the ReplayBar timeline at the bottom; nothing can be
// sent to a vehicle. Returns the process exit code (2 when the log cannot be replayed).
// GUI thread; needs the QApplication.
#pragma once

#include <QString>

#include <optional>

namespace kestrel::station {

int runReplay(const QString& log, std::optional<qint64> session, const QString& language);

}  // namespace kestrel::station
