// DeviceFeed: keeps the Devices panel (a widgets::DeviceTableModel) fed with the vehicle's sensor
// devices, from RLLC STATUS (RLLC.md §5.5).
//
// Polling: while active (MainWindow: while the Devices dock is visible) and the link is
// Connected, it sends `STATUS` every poll_interval_ms — at once when it becomes active or
// connects, then one at a time: no new poll while its last one is unanswered, so a slow link
// never queues them. Nothing is polled while inactive or disconnected. An ERR for its STATUS
// stops polling until the next connection (the refusal is logged once by the main window, and
// the panel's note says why), so an old daemon is not asked again every second.
//
// Replies: each `STAT <component> key=value ...` line is decoded (parseStat). Device components
// — lidar, imu, sonar, and any other component that carries both `driver` and `link`, so a new
// kind of sensor shows without a station update — become rows; `actuator` the actuator line;
// every other component (server, slam, safety, …) is not shown here. A line that does not parse
// is ignored. At `OK STATUS <n>` the batch replaces the rows when it answered a full `STATUS`
// (a device no longer reported disappears); an operator's `STATUS imu` only updates that row.
// Rows are ordered lidar, imu, sonar, then others by name.
//
// Staleness: Live while the last reply is at most stale_after_ms old; Stale after that (or when
// nothing came within stale_after_ms of connecting); Disconnected while the link is not
// Connected — the rows stay, greyed, until the next reply.
//
// The RLLC console: isOwnTraffic(line) tells whether a line just sent or received is this feed's
// periodic exchange (its STATUS, and the STAT and OK lines answering it), so the main window can
// keep a once-a-second exchange out of the console; an operator's typed STATUS and its reply are
// not "own" and show as usual. The same holds for CommandSender::noReply: after it names this
// feed's unanswered poll (the link dropped), isOwnTraffic(command) is true, so the main window
// does not log "STATUS: no reply" for a command the operator never sent. It describes the line this
// feed saw last, so it holds only when the feed's connections to the link are made before the
// console's (MainWindow does so); for any other line it is false.
//
// Values on the wire: '_' stands for a space and a lone '-' for empty (what the daemon writes).
// Time: an injectable monotonic clock (ms), so tests need no waiting. GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <deque>
#include <functional>
#include <map>
#include <optional>

#include "kestrel/station/link/link.h"
#include "kestrel/widgets/device_table_model.h"

namespace kestrel::station {

class CommandSender;

struct DeviceFeedConfig {
    int poll_interval_ms = 1000;
    qint64 stale_after_ms = 3000;
    std::function<qint64()> clock;  // monotonic ms; empty: a QElapsedTimer started by the feed
};

// One STAT line as the Devices panel reads it.
struct StatReport {
    enum class Kind { Device, Actuator, Other };
    Kind kind = Kind::Other;
    QString component;
    widgets::DeviceInfo device;      // Kind::Device
    widgets::ActuatorInfo actuator;  // Kind::Actuator
};

// Decodes a `STAT ...` line; nullopt when it is no STAT line or does not parse (RLLC syntax,
// key=value fields). Numbers that do not parse are left unset.
std::optional<StatReport> parseStat(const QString& line);
// A STAT value as display text: '_' → ' ', a lone '-' → "".
QString statText(const QString& value);

class DeviceFeed : public QObject {
    Q_OBJECT
  public:
    DeviceFeed(Link& link, CommandSender& sender, widgets::DeviceTableModel& model,
               DeviceFeedConfig config = {}, QObject* parent = nullptr);

    void setActive(bool active);
    bool active() const { return active_; }

    // What the timer does: refreshes the freshness and polls when due. Public for tests.
    void tick();

    bool isOwnTraffic(const QString& line) const;
    int ignoredLines() const { return ignored_; }  // STAT lines that did not parse
    // Whether it polls now: active, Connected, and STATUS not refused this session.
    bool polling() const;

  private:
    void onStatus(const LinkStatus& status);
    void onSent(const QString& line);
    void onReceived(const QString& line);
    void onRefused(const QString& command, const QString& code, const QString& reason);
    void onNoReply(const QString& command);
    void commit(bool full);
    void updateFreshness();
    void updateTimer();
    qint64 now() const;
    bool connected() const;

    // Who sent a STATUS still unanswered: replies come in order (RLLC.md §4).
    struct Pending {
        bool own = false;
        bool full = false;  // no component named: the answer lists every component
    };

    Link& link_;
    widgets::DeviceTableModel& model_;
    DeviceFeedConfig config_;
    QTimer timer_;
    bool active_ = false;
    bool sending_ = false;  // inside our own link_.send (its lineSent is ours)
    bool refused_ = false;  // the vehicle refused STATUS this session
    std::deque<Pending> pending_;
    std::map<QString, widgets::DeviceInfo> batch_devices_;
    std::optional<widgets::ActuatorInfo> batch_actuator_;
    std::map<QString, widgets::DeviceInfo> devices_;  // what the model shows, by component
    std::optional<widgets::ActuatorInfo> actuator_;
    std::optional<qint64> connected_ms_;
    std::optional<qint64> last_reply_ms_;  // this session
    QString last_own_line_;                // the last line seen, when it was our own traffic
    bool last_line_own_ = false;
    int ignored_ = 0;
    QElapsedTimer elapsed_;  // the clock when config.clock is empty
};

}  // namespace kestrel::station
