// PilotSeat: who is the pilot, and how the seat changes hands (RLLC.md §4.1, §5.7). Pure: no I/O,
// no clock; the Server feeds it logins, PILOT commands and disconnects, and turns each Outcome
// into lines (the reply, ROLE pushes, a MSG for everyone).
//
// Rules:
//  - At most one pilot. The first session to log in becomes pilot only while nobody has ever held
//    the seat (`first_login_pilots`); every later login is an observer.
//  - A free seat (the pilot left or released it) is taken only with `PILOT claim`.
//  - `PILOT request` (observer, seat held) adds the session to the pending requests;
//    `PILOT grant <id>` (pilot) hands the seat to a requester; `PILOT release` (pilot) frees it.
//  - Pending requests are cleared whenever the seat changes hands; a requester that leaves is
//    removed.
//
// Threads: not thread-safe; the Server uses it on its I/O thread only.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kestrel/protocol/handshake.h"
#include "kestrel/protocol/message.h"

namespace kestrel::server {

class PilotSeat {
  public:
    explicit PilotSeat(bool first_login_pilots = true) : first_login_pilots_(first_login_pilots) {}

    // What happened; the Server announces it (MSG) with the sessions' addresses.
    enum class Event {
        None,             // nothing changed (an idempotent command, or a refusal)
        FirstPilot,       // login: the first session ever became pilot
        Claimed,          // `actor` took the free seat
        Requested,        // `actor` asks the pilot `other` for the seat
        Granted,          // the pilot `actor` handed the seat to `other`
        Released,         // the pilot `actor` freed the seat
        PilotLeft,        // the pilot `actor` disconnected; the seat is free
        RequestWithdrawn  // the requester `actor` disconnected
    };

    struct Outcome {
        std::optional<rllc::Message> error;  // the ERR reply when refused; OK PILOT otherwise
        Event event = Event::None;
        std::uint64_t actor = 0;
        std::optional<std::uint64_t> other;
        std::vector<std::uint64_t> role_changed;  // sessions to send ROLE to (role changed)
        bool requests_changed = false;  // the pilot's view of the requests changed: send it ROLE
    };

    // A session has authenticated: its role (and whether it became the first pilot).
    rllc::Role login(std::uint64_t session, Outcome* outcome = nullptr);
    // A parsed `PILOT <action> [<session>]` from an authenticated session.
    Outcome command(std::uint64_t session, const rllc::Message& message);
    // An authenticated session has closed.
    Outcome leave(std::uint64_t session);

    std::optional<std::uint64_t> pilot() const { return pilot_; }
    rllc::Role roleOf(std::uint64_t session) const {
        return pilot_ && *pilot_ == session ? rllc::Role::Pilot : rllc::Role::Observer;
    }
    const std::set<std::uint64_t>& requests() const { return requests_; }
    bool everHeld() const { return ever_held_; }
    // Number of times the seat went to a session (first pilot, claims, grants).
    std::uint64_t handovers() const { return handovers_; }

    // `ROLE <role> session=<id> pilot=<id>|none requests=<id>,...|none` for `session`.
    rllc::Message roleLine(std::uint64_t session) const;

  private:
    void seat(std::uint64_t session);

    const bool first_login_pilots_;
    std::optional<std::uint64_t> pilot_;
    std::set<std::uint64_t> requests_;
    bool ever_held_ = false;
    std::uint64_t handovers_ = 0;
};

}  // namespace kestrel::server
