// RllcTap: the server's LineTap (kestrel/onboard/line_tap.h) into the black box — every RLLC line
// every session reads or writes becomes one `rllc` record (t = the recorder's clock when the line
// was read or its write completed, session id, "in"/"out", the line without '\n').
//
// All lines are recorded, TEL, SCAN and MAP included: a log then holds exactly what each station
// saw, so a replay can feed them through the station's live code path (protocol/BLACKBOX.md §2,
// "RLLC lines", gives the measured cost).
// Threads: line() runs on the server's I/O thread; it is one Recorder::rllc() call (a queue
// push, never disk I/O). The Recorder must outlive the tap.
#pragma once

#include "kestrel/blackbox/recorder.h"
#include "kestrel/onboard/line_tap.h"

namespace kestrel::blackbox {

class RllcTap final : public onboard::LineTap {
  public:
    explicit RllcTap(Recorder& recorder) : recorder_(recorder) {}
    void line(std::uint64_t session, Direction direction, std::string_view line) override {
        recorder_.rllc(static_cast<std::int64_t>(session), direction == Direction::Out,
                       std::string(line));
    }

  private:
    Recorder& recorder_;
};

}  // namespace kestrel::blackbox
