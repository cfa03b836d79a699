// ReplayLink: a Link that plays a black-box log (protocol/BLACKBOX.md) instead of a TCP session.
// Two sources of lines, both emitted and decoded exactly like TcpLink's (lineReceived, then TEL →
// telemetryReceived, SCAN, MAP, MSG), so the window, map feed, instruments and console run their
// live code on the recorded flight:
//   Session  the lines one session of the daemon received from it (`rllc` rows, direction
//            `out`): a station-flown log.
//   Streams  a log without such a session (a headless mission, a flight no station watched, or
//            whose sessions carried no TEL): the lines made from its recorded streams
//            (replay_lines.h: TEL, SCAN, a map rebuilt from the scans, MSG).
//
// Timeline in seconds of the flight (ReplayTimeline/ReplayClock): play, pause, speed 0.1–10×,
// seek, step (one line), jump to a message. A backwards seek rebuilds derived state: the link
// reports Disconnected then Connected (what the map feed and the trail start afresh on) and
// re-feeds every line from the start up to the new position at once; a forward seek feeds the
// lines in between.
// Replay mode: status().replay is the log's file name in every state once loaded, and the
// station attempts nothing over it (link.h); send() refuses everything and counts the attempts
// (sendAttempts(): 0 in a correct station). lineTime() is the recorded time of the line being
// delivered: the log's start (header start_unix) + the line's t, in local time like the live
// clock; a log without a start time (start_unix 0) gives the flight time itself (UTC 00:00:00 =
// t 0). Under `--sim` at another `--speed` t is simulated time, so that clock runs at that
// speed from the log's real start.
// GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QTimer>

#include <optional>
#include <vector>

#include "kestrel/station/link/link.h"
#include "kestrel/station/logs/replay_lines.h"
#include "kestrel/station/logs/replay_timeline.h"

namespace kestrel::station {

class ReplayLink : public Link {
    Q_OBJECT
  public:
    enum class Source { Session, Streams };
    // `--replay-session 0`: the recorded streams, whatever sessions the log holds (the daemon
    // numbers its sessions from 1). For a flight whose link was lost: its session's lines end
    // there, its streams go on to the landing.
    static constexpr qint64 kStreamsSession = 0;

    explicit ReplayLink(QObject* parent = nullptr);
    ~ReplayLink() override;

    // Reads the log at `path` (NAME.kbb, with NAME.kbb-wal beside it) and picks what to play:
    // `session` if given (kStreamsSession: the streams); else the first pilot session, else the
    // session with the most lines, among the sessions that received TEL; else (none did) the
    // recorded streams. False with `error` set if the log cannot be read, holds no session
    // `session`, or has nothing to play.
    bool load(const QString& path, std::optional<qint64> session, QString* error);
    Source source() const { return source_; }
    const std::vector<ReplaySession>& sessions() const { return sessions_; }
    std::int64_t session() const { return session_; }  // Session only
    const ReplayTimeline& timeline() const { return timeline_; }
    const ReplayLines& synthesised() const { return synthesised_; }  // Streams: what was made
    std::size_t sendAttempts() const { return send_attempts_; }

    void open(const Endpoint& endpoint = {}) override;  // "connects" at the start of the timeline
    void close() override;
    bool send(const QString& line) override;  // always false (counted)
    LinkStatus status() const override { return status_; }
    QDateTime lineTime() const override;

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

    std::vector<ReplaySession> sessions_;
    Source source_ = Source::Session;
    ReplayLines synthesised_;  // counts only: its lines moved into timeline_
    std::int64_t session_ = 0;
    QString name_;           // the log's file name (status().replay)
    double start_unix_ = 0;  // s, the log's t = 0 (header start_unix; 0 = unknown)
    double line_t_ = 0;      // s, t of the line being delivered
    std::size_t send_attempts_ = 0;
    ReplayTimeline timeline_;
    ReplayClock clock_;
    std::size_t next_ = 0;  // index of the next line to emit
    LinkStatus status_;
    QTimer timer_;  // playback tick
    QElapsedTimer wall_;
};

}  // namespace kestrel::station
