#include "kestrel/server/pilot_seat.h"

#include <cmath>

namespace kestrel::server {
namespace {

using rllc::ErrorCode;
using rllc::makeErr;

std::string idList(const std::set<std::uint64_t>& ids) {
    std::string out;
    for (const auto id : ids) {
        if (!out.empty()) out += ',';
        out += std::to_string(id);
    }
    return out.empty() ? "none" : out;
}

PilotSeat::Outcome refused(ErrorCode code, std::string text) {
    PilotSeat::Outcome out;
    out.error = makeErr(code, text);
    return out;
}

// A session id field: a non-negative integer that fits (the parser has checked it is a number).
std::optional<std::uint64_t> sessionId(const std::string& field) {
    const auto value = rllc::parseNumber(field);
    if (!value || *value < 1 || *value > 9.0e15 || std::floor(*value) != *value)
        return std::nullopt;
    return static_cast<std::uint64_t>(*value);
}

}  // namespace

void PilotSeat::seat(std::uint64_t session) {
    pilot_ = session;
    ever_held_ = true;
    ++handovers_;
    requests_.clear();
}

rllc::Role PilotSeat::login(std::uint64_t session, Outcome* outcome) {
    if (!pilot_ && !ever_held_ && first_login_pilots_) {
        seat(session);
        if (outcome != nullptr) {
            *outcome = Outcome{};
            outcome->event = Event::FirstPilot;
            outcome->actor = session;
        }
        return rllc::Role::Pilot;
    }
    if (outcome != nullptr) *outcome = Outcome{};
    return rllc::Role::Observer;
}

PilotSeat::Outcome PilotSeat::command(std::uint64_t session, const rllc::Message& message) {
    if (message.args.empty()) {
        return refused(ErrorCode::Syntax, "PILOT needs an action: claim|request|grant|release");
    }
    const std::string& action = message.args[0];
    const bool has_session = message.args.size() > 1;
    if (action != "claim" && action != "request" && action != "grant" && action != "release") {
        return refused(ErrorCode::Range,
                       "unknown PILOT action '" + action + "' (claim|request|grant|release)");
    }
    if (action != "grant" && has_session) {
        return refused(ErrorCode::Syntax, "PILOT " + action + " takes no session id");
    }
    const bool is_pilot = pilot_ && *pilot_ == session;
    Outcome out;
    out.actor = session;

    if (action == "claim") {
        if (is_pilot) return out;  // already the pilot: nothing changes
        if (pilot_) {
            return refused(ErrorCode::State, "the pilot seat is held by session " +
                                                 std::to_string(*pilot_) +
                                                 "; PILOT request asks its pilot for it");
        }
        seat(session);
        out.event = Event::Claimed;
        out.role_changed.push_back(session);
        return out;
    }
    if (action == "request") {
        if (is_pilot) return refused(ErrorCode::State, "this session is the pilot already");
        if (!pilot_) {
            return refused(ErrorCode::State, "the pilot seat is free; PILOT claim takes it");
        }
        if (!requests_.insert(session).second) return out;  // already pending: nothing new
        out.event = Event::Requested;
        out.other = *pilot_;
        out.requests_changed = true;
        return out;
    }
    if (action == "grant") {
        if (!is_pilot) return refused(ErrorCode::Role, "only the pilot can grant the pilot seat");
        if (!has_session) {
            return refused(ErrorCode::Syntax,
                           "PILOT grant needs the session id of a requester (requests: " +
                               idList(requests_) + ")");
        }
        const auto target = sessionId(message.args[1]);
        if (!target || requests_.count(*target) == 0) {
            return refused(ErrorCode::Range, "session " + message.args[1] +
                                                 " has not requested the pilot seat (requests: " +
                                                 idList(requests_) + ")");
        }
        seat(*target);
        out.event = Event::Granted;
        out.other = *target;
        out.role_changed = {session, *target};
        return out;
    }
    // release
    if (!is_pilot) return refused(ErrorCode::State, "this session is not the pilot");
    pilot_.reset();
    requests_.clear();
    out.event = Event::Released;
    out.role_changed.push_back(session);
    return out;
}

PilotSeat::Outcome PilotSeat::leave(std::uint64_t session) {
    Outcome out;
    out.actor = session;
    if (pilot_ && *pilot_ == session) {
        pilot_.reset();
        requests_.clear();
        out.event = Event::PilotLeft;
        return out;
    }
    if (requests_.erase(session) != 0) {
        out.event = Event::RequestWithdrawn;
        out.other = pilot_;
        out.requests_changed = true;
    }
    return out;
}

rllc::Message PilotSeat::roleLine(std::uint64_t session) const {
    return rllc::Message{
        "ROLE",
        {std::string(rllc::toString(roleOf(session))), "session=" + std::to_string(session),
         "pilot=" + (pilot_ ? std::to_string(*pilot_) : std::string("none")),
         "requests=" + idList(requests_)}};
}

}  // namespace kestrel::server
