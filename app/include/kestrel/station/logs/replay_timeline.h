// ReplayTimeline and ReplayClock: the pure part of replaying a black-box log in the station
// (issue §3). A replay feeds the RLLC lines one session of the daemon SENT (the log's `rllc`
// rows with direction `out`, protocol/BLACKBOX.md §4.1) into the station as if they came from
// TcpLink, so instruments, map, messages and console run their live code.
//
// ReplayTimeline: the lines of one session in socket order (or the lines made from a log's
// recorded streams when it holds no session, replay_lines.h), with their times (s since the
// flight's start, the daemon's clock), the MSG lines' indices (jump to a message) and the role
// the session got (`OK pilot|observer`).
// ReplayClock: the playback position (s), play/pause, speed in [kMinSpeed, kMaxSpeed]; advance()
// takes the wall time that passed and says which lines are due. Seeking does not emit anything
// itself: the caller rebuilds derived state (trail, map) by re-feeding the lines from the start
// up to the new position (ReplayLink does).
// Pure, no Qt, no I/O (the log is read by ReplayLink); not thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/protocol/blackbox/records.h"
#include "kestrel/protocol/handshake.h"

namespace kestrel::station {

struct ReplaySession {
    std::int64_t id = 0;
    std::size_t lines_out = 0;       // lines the daemon sent to it
    std::optional<rllc::Role> role;  // from its `OK pilot|observer`
    double first_t = 0, last_t = 0;  // s
};

class ReplayTimeline {
  public:
    struct Line {
        double t = 0;  // s since the flight's start
        std::string text;
    };

    // The sessions of a log's rllc records (any order), by id.
    static std::vector<ReplaySession> sessions(
        const std::vector<protocol::blackbox::RllcRecord>& rllc);
    // The `out` lines of `session`, in recording (= socket) order. Times are made non-decreasing
    // (a line is never due before the one written before it).
    static ReplayTimeline fromRecords(const std::vector<protocol::blackbox::RllcRecord>& rllc,
                                      std::int64_t session);
    // Lines made for a replay (replay_lines.h), in their order; times made non-decreasing as
    // above. No role: no session logged in.
    static ReplayTimeline fromLines(std::vector<Line> lines);

    std::size_t size() const { return lines_.size(); }
    const Line& at(std::size_t i) const { return lines_.at(i); }
    double start() const { return lines_.empty() ? 0 : lines_.front().t; }
    double end() const { return lines_.empty() ? 0 : lines_.back().t; }
    // Index of the first line with t > `t` (size() if none): lines [0, upperBound(t)) are due at t.
    std::size_t upperBound(double t) const;
    const std::vector<std::size_t>& messages() const { return messages_; }  // MSG line indices
    std::optional<rllc::Role> role() const { return role_; }

  private:
    std::vector<Line> lines_;
    std::vector<std::size_t> messages_;
    std::optional<rllc::Role> role_;
};

class ReplayClock {
  public:
    static constexpr double kMinSpeed = 0.1, kMaxSpeed = 10.0;

    explicit ReplayClock(double start = 0, double end = 0) : start_(start), end_(end), t_(start) {}

    double position() const { return t_; }
    double speed() const { return speed_; }
    bool playing() const { return playing_; }
    bool atEnd() const { return t_ >= end_; }

    void play() { playing_ = !atEnd(); }
    void pause() { playing_ = false; }
    // Clamped to [kMinSpeed, kMaxSpeed]; returns the speed set.
    double setSpeed(double speed);
    // Clamped to [start, end]; returns the position set.
    double seek(double t);
    // `wall_s` of wall time passed: while playing the position moves by wall_s·speed (stopping
    // at the end, which pauses). Returns the new position.
    double advance(double wall_s);

  private:
    double start_, end_, t_;
    double speed_ = 1.0;
    bool playing_ = false;
};

}  // namespace kestrel::station
