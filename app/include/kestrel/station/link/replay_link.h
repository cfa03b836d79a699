// ReplayLink: a Link that plays a black-box log (protocol/BLACKBOX.md) instead of a TCP session —
// the lines one session of the daemon received from it (`rllc` rows, direction `out`) are emitted
// and decoded exactly like TcpLink's (lineReceived, then TEL → telemetryReceived, SCAN, MAP, MSG),
// so the window, map feed, instruments and console run their live code on the recorded flight.
//
// Timeline in seconds of the flight (ReplayTimeline/ReplayClock): play, pause, speed 0.1–10×,
// seek, step (one line), jump to a message. A backwards seek rebuilds derived state: the link
// reports Disconnected then Connected (what the map feed and the trail start afresh on) and
// re-feeds every line from the start up to the new position at once; a forward seek feeds the
// lines in between. send() refuses everything: a replay cannot command the vehicle (the map
// feed's STREAM/MAPSYNC requests are therefore not answered; the recorded MAP lines rebuild the
// map).
// GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QTimer>

#include <optional>
#include <vector>

#include "kestrel/station/link/link.h"
#include "kestrel/station/logs/replay_timeline.h"

namespace kestrel::station {

class ReplayLink : public Link {
    Q_OBJECT
  public:
    explicit ReplayLink(QObject* parent = nullptr);
    ~ReplayLink() override;

    // Reads the log at `path` (NAME.kbb, with NAME.kbb-wal beside it) and picks a session:
    // `session`, else the first pilot session, else the one with the most lines. False with
    // `error` set if the log cannot be read or holds no such session.
    bool load(const QString& path, std::optional<qint64> session, QString* error);
    const std::vector<ReplaySession>& sessions() const { return sessions_; }
    std::int64_t session() const { return session_; }
    const ReplayTimeline& timeline() const { return timeline_; }

    void open(const Endpoint& endpoint = {}) override;  // "connects" at the start of the timeline
    void close() override;
    bool send(const QString& line) override;  // always false
    LinkStatus status() const override { return status_; }

    void play();
    void pause();
    double setSpeed(double speed);      // clamped to [0.1, 10]
    void seek(double t);                // s since the flight's start, clamped to the timeline
    void step();                        // feeds the next line (and pauses)
    bool jumpToMessage(std::size_t k);  // seeks to the k-th MSG line, that line included
    double position() const { return clock_.position(); }
    double speed() const { return clock_.speed(); }
    bool playing() const { return clock_.playing(); }

  signals:
    void positionChanged(double t);

  private:
    void tick();
    void feedUpTo(std::size_t end);  // emits lines [next_, end)
    void emitLine(const std::string& line);
    void setState(LinkStatus::State state);

    std::vector<protocol::blackbox::RllcRecord> rllc_;
    std::vector<ReplaySession> sessions_;
    std::int64_t session_ = 0;
    ReplayTimeline timeline_;
    ReplayClock clock_;
    std::size_t next_ = 0;  // index of the next line to emit
    LinkStatus status_;
    QTimer timer_;  // playback tick
    QElapsedTimer wall_;
};

}  // namespace kestrel::station
