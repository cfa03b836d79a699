// PilotSeat: the pilot seat's rules (RLLC.md §4.1, §5.7), without sockets.
#include <gtest/gtest.h>

#include "kestrel/server/pilot_seat.h"

namespace kestrel::server {
namespace {

using rllc::ErrorCode;
using rllc::Message;
using rllc::Role;
using Event = PilotSeat::Event;

Message pilot(std::string action, std::string session = "") {
    Message m{"PILOT", {std::move(action)}};
    if (!session.empty()) m.args.push_back(std::move(session));
    return m;
}

std::string errCode(const PilotSeat::Outcome& o) {
    return o.error ? o.error->args.at(0) : std::string("none");
}

TEST(PilotSeat, FirstLoginEverIsPilotLaterOnesObserve) {
    PilotSeat seat;
    PilotSeat::Outcome o;
    EXPECT_EQ(seat.login(1, &o), Role::Pilot);
    EXPECT_EQ(o.event, Event::FirstPilot);
    EXPECT_EQ(seat.login(2, &o), Role::Observer);
    EXPECT_EQ(o.event, Event::None);
    EXPECT_EQ(seat.pilot(), 1u);
    EXPECT_EQ(seat.handovers(), 1u);
}

TEST(PilotSeat, WithoutFirstLoginPilotsEveryoneMustClaim) {
    PilotSeat seat(false);
    EXPECT_EQ(seat.login(1), Role::Observer);
    EXPECT_FALSE(seat.pilot());
    EXPECT_FALSE(seat.command(1, pilot("claim")).error);
    EXPECT_EQ(seat.roleOf(1), Role::Pilot);
}

TEST(PilotSeat, AfterThePilotLeavesTheSeatIsFreeUntilClaimed) {
    PilotSeat seat;
    seat.login(1);
    seat.login(2);
    const auto left = seat.leave(1);
    EXPECT_EQ(left.event, Event::PilotLeft);
    EXPECT_FALSE(seat.pilot());
    // A new login, e.g. the old pilot's station reconnecting, is NOT made pilot.
    EXPECT_EQ(seat.login(3), Role::Observer);
    const auto claim = seat.command(3, pilot("claim"));
    EXPECT_FALSE(claim.error);
    EXPECT_EQ(claim.event, Event::Claimed);
    EXPECT_EQ(claim.role_changed, std::vector<std::uint64_t>{3});
    EXPECT_EQ(seat.pilot(), 3u);
    // Another claim is refused while it is held; the pilot's own claim changes nothing.
    EXPECT_EQ(errCode(seat.command(2, pilot("claim"))), "state");
    const auto again = seat.command(3, pilot("claim"));
    EXPECT_FALSE(again.error);
    EXPECT_EQ(again.event, Event::None);
    EXPECT_TRUE(again.role_changed.empty());
}

TEST(PilotSeat, RequestThenGrantHandsTheSeatOver) {
    PilotSeat seat;
    seat.login(1);
    seat.login(2);
    seat.login(3);
    const auto req = seat.command(2, pilot("request"));
    EXPECT_FALSE(req.error);
    EXPECT_EQ(req.event, Event::Requested);
    EXPECT_EQ(req.other, 1u);
    EXPECT_TRUE(req.requests_changed);
    EXPECT_EQ(seat.requests(), (std::set<std::uint64_t>{2}));
    EXPECT_EQ(seat.roleLine(1).args,
              (std::vector<std::string>{"pilot", "session=1", "pilot=1", "requests=2"}));
    // A repeated request is not news.
    EXPECT_FALSE(seat.command(2, pilot("request")).requests_changed);
    // Only the pilot grants, and only to a requester.
    EXPECT_EQ(errCode(seat.command(3, pilot("grant", "2"))), "role");
    EXPECT_EQ(errCode(seat.command(1, pilot("grant", "3"))), "range");
    EXPECT_EQ(errCode(seat.command(1, pilot("grant", "2.5"))), "range");
    EXPECT_EQ(errCode(seat.command(1, pilot("grant"))), "syntax");
    const auto grant = seat.command(1, pilot("grant", "2"));
    EXPECT_FALSE(grant.error);
    EXPECT_EQ(grant.event, Event::Granted);
    EXPECT_EQ(grant.role_changed, (std::vector<std::uint64_t>{1, 2}));
    EXPECT_EQ(seat.pilot(), 2u);
    EXPECT_EQ(seat.roleOf(1), Role::Observer);
    EXPECT_TRUE(seat.requests().empty());
    EXPECT_EQ(seat.roleLine(1).args,
              (std::vector<std::string>{"observer", "session=1", "pilot=2", "requests=none"}));
}

TEST(PilotSeat, RequestsNeedAHeldSeatAndAnObserver) {
    PilotSeat seat;
    seat.login(1);
    seat.login(2);
    EXPECT_EQ(errCode(seat.command(1, pilot("request"))), "state");  // the pilot itself
    seat.leave(1);
    EXPECT_EQ(errCode(seat.command(2, pilot("request"))), "state");  // free: claim instead
}

TEST(PilotSeat, ARequesterThatLeavesIsWithdrawn) {
    PilotSeat seat;
    seat.login(1);
    seat.login(2);
    seat.command(2, pilot("request"));
    const auto out = seat.leave(2);
    EXPECT_EQ(out.event, Event::RequestWithdrawn);
    EXPECT_TRUE(out.requests_changed);
    EXPECT_TRUE(seat.requests().empty());
    EXPECT_EQ(seat.pilot(), 1u);
}

TEST(PilotSeat, ReleaseFreesTheSeatAndDropsRequests) {
    PilotSeat seat;
    seat.login(1);
    seat.login(2);
    seat.command(2, pilot("request"));
    EXPECT_EQ(errCode(seat.command(2, pilot("release"))), "state");
    const auto out = seat.command(1, pilot("release"));
    EXPECT_FALSE(out.error);
    EXPECT_EQ(out.event, Event::Released);
    EXPECT_FALSE(seat.pilot());
    EXPECT_TRUE(seat.requests().empty());
    EXPECT_EQ(seat.roleOf(1), Role::Observer);
}

TEST(PilotSeat, MalformedCommandsAreRefusedWithoutEffect) {
    PilotSeat seat;
    seat.login(1);
    seat.login(2);
    EXPECT_EQ(errCode(seat.command(2, pilot("steal"))), "range");
    EXPECT_EQ(errCode(seat.command(2, pilot("claim", "2"))), "syntax");
    EXPECT_EQ(errCode(seat.command(2, Message{"PILOT", {}})), "syntax");
    EXPECT_EQ(seat.pilot(), 1u);
}

}  // namespace
}  // namespace kestrel::server
