#include "kestrel/server/command_dispatcher.h"

#include <gtest/gtest.h>

#include "kestrel/protocol/message.h"

namespace kestrel::server {
namespace {

using rllc::Message;
using rllc::Role;

class DispatcherTest : public ::testing::Test {
  protected:
    DispatcherTest() : dispatcher(components) {}

    DispatchResult run(Role role, std::string verb, std::vector<std::string> args = {}) {
        return dispatcher.dispatch(SessionInfo{7, role}, Message{std::move(verb), std::move(args)});
    }
    static std::string line(const DispatchResult& r, std::size_t i = 0) {
        return rllc::formatLine(r.replies.at(i));
    }

    ComponentRegistry components;
    CommandDispatcher dispatcher;
};

TEST_F(DispatcherTest, PingEchoesTheToken) {
    auto r = run(Role::Observer, "PING", {"abc"});
    ASSERT_EQ(r.replies.size(), 1u);
    EXPECT_EQ(line(r), "PONG abc");
    EXPECT_FALSE(r.close);
    EXPECT_EQ(line(run(Role::Pilot, "PING")), "PONG");
}

TEST_F(DispatcherTest, ServerToClientVerbsAreSyntaxErrors) {
    for (const char* verb : {"PONG", "TEL", "MSG", "STAT", "HELLO", "OK", "SCAN", "MAP"}) {
        auto r = run(Role::Pilot, verb, {});
        ASSERT_EQ(r.replies.size(), 1u) << verb;
        EXPECT_EQ(r.replies[0].verb, "ERR");
        EXPECT_EQ(r.replies[0].args.at(0), "syntax") << verb;
        EXPECT_EQ(r.replies[0].args.at(1),
                  std::string(verb) + " is sent by the server, not by clients");
    }
}

TEST_F(DispatcherTest, AuthAfterTheHandshakeIsAStateError) {
    auto r = run(Role::Pilot, "AUTH", {"ab"});
    EXPECT_EQ(r.replies.at(0).args.at(0), "state");
}

TEST_F(DispatcherTest, ObserversCannotMoveTheVehicle) {
    auto r = run(Role::Observer, "TAKEOFF", {"1.0"});
    EXPECT_EQ(line(r), "ERR role observers cannot takeoff; only the pilot moves the vehicle");
    EXPECT_EQ(run(Role::Observer, "GOTO", {"1", "2", "3"}).replies.at(0).args.at(0), "role");
    EXPECT_EQ(run(Role::Observer, "ESTOP", {"CONFIRM"}).replies.at(0).args.at(0), "role");
}

TEST_F(DispatcherTest, UnimplementedVerbsAreUnsupportedForThePilot) {
    auto r = run(Role::Pilot, "TAKEOFF", {"1.0"});
    EXPECT_EQ(
        line(r),
        "ERR unsupported TAKEOFF is part of RLLC/1 but this daemon does not implement it yet");
    // Non-moving unimplemented verbs are unsupported for observers too.
    EXPECT_EQ(run(Role::Observer, "STREAM", {"scan", "on"}).replies.at(0).args.at(0),
              "unsupported");
}

TEST_F(DispatcherTest, RegisteredHandlerRunsWithTheSession) {
    SessionInfo seen;
    dispatcher.registerHandler("takeoff", [&](const SessionInfo& s, const Message& m) {
        seen = s;
        return DispatchResult::reply(rllc::makeOk("TAKEOFF", {m.args.at(0)}));
    });
    EXPECT_TRUE(dispatcher.hasHandler("TAKEOFF"));
    auto r = run(Role::Pilot, "TAKEOFF", {"1.5"});
    EXPECT_EQ(line(r), "OK TAKEOFF 1.5");
    EXPECT_EQ(seen.id, 7u);
    // The role rule still applies before the handler.
    EXPECT_EQ(run(Role::Observer, "TAKEOFF", {"1.5"}).replies.at(0).args.at(0), "role");
}

TEST_F(DispatcherTest, SimOnlyVerbsNeedTheSimulator) {
    dispatcher.registerHandler("FAULT", [](const SessionInfo&, const Message&) {
        return DispatchResult::reply(rllc::makeOk("FAULT"));
    });
    auto r = run(Role::Pilot, "FAULT", {"lidar", "timeout"});
    EXPECT_EQ(r.replies.at(0).args.at(0), "state");
    dispatcher.setSimulating(true);
    EXPECT_EQ(line(run(Role::Pilot, "FAULT", {"lidar", "timeout"})), "OK FAULT");
    EXPECT_EQ(run(Role::Observer, "FAULT", {"lidar", "timeout"}).replies.at(0).args.at(0), "role");
}

TEST_F(DispatcherTest, SimOnlyVerbWithoutHandlerIsUnsupportedWhenSimulating) {
    dispatcher.setSimulating(true);
    EXPECT_EQ(run(Role::Pilot, "FAULT", {"lidar", "timeout"}).replies.at(0).args.at(0),
              "unsupported");
}

TEST_F(DispatcherTest, RegisteringServerVerbsOrUnknownVerbsThrows) {
    auto h = [](const SessionInfo&, const Message&) { return DispatchResult{}; };
    EXPECT_THROW(dispatcher.registerHandler("TEL", h), std::invalid_argument);
    EXPECT_THROW(dispatcher.registerHandler("FLY", h), std::invalid_argument);
    EXPECT_THROW(dispatcher.registerHandler("LAND", nullptr), std::invalid_argument);
}

TEST_F(DispatcherTest, StatusListsEveryComponentThenCount) {
    components.add("alpha", [] {
        rllc::KeyValues kv;
        kv.set("rate_hz", "25.0");
        kv.set("state", "degraded");
        kv.set("extra", "1");
        return kv;
    });
    components.add("beta", [] { return rllc::KeyValues{}; });
    auto r = run(Role::Observer, "STATUS");
    ASSERT_EQ(r.replies.size(), 3u);
    EXPECT_EQ(line(r, 0), "STAT alpha state=degraded rate_hz=25.0 extra=1");
    EXPECT_EQ(line(r, 1), "STAT beta state=ok rate_hz=0");
    EXPECT_EQ(line(r, 2), "OK STATUS 2");

    auto one = run(Role::Observer, "STATUS", {"beta"});
    ASSERT_EQ(one.replies.size(), 2u);
    EXPECT_EQ(line(one, 1), "OK STATUS 1");

    auto missing = run(Role::Observer, "STATUS", {"gamma"});
    ASSERT_EQ(missing.replies.size(), 1u);
    EXPECT_EQ(missing.replies[0].args.at(0), "range");
    EXPECT_NE(missing.replies[0].args.at(1).find("alpha, beta"), std::string::npos);
}

TEST_F(DispatcherTest, StatusWithNoComponentsSaysZero) {
    auto r = run(Role::Observer, "STATUS");
    ASSERT_EQ(r.replies.size(), 1u);
    EXPECT_EQ(line(r), "OK STATUS 0");
}

TEST_F(DispatcherTest, HelpDescribesVerbsFromTheTable) {
    auto all = run(Role::Observer, "HELP");
    ASSERT_EQ(all.replies.size(), 1u);
    const std::string text = line(all);
    EXPECT_EQ(text.rfind("OK HELP ", 0), 0u);
    EXPECT_NE(text.find("TAKEOFF"), std::string::npos);
    EXPECT_EQ(text.find(" TEL "), std::string::npos);  // server-only verbs are not listed

    const std::string one = line(run(Role::Observer, "HELP", {"takeoff"}));
    EXPECT_EQ(
        one,
        "OK HELP TAKEOFF <h:m> - take off and hold at height h (client to server, pilot only)");
    EXPECT_EQ(run(Role::Observer, "HELP", {"FLY"}).replies.at(0).args.at(0), "unknown");
}

TEST_F(DispatcherTest, QuitAnswersAndCloses) {
    auto r = run(Role::Observer, "QUIT");
    ASSERT_EQ(r.replies.size(), 1u);
    EXPECT_EQ(line(r), "OK QUIT");
    EXPECT_TRUE(r.close);
}

}  // namespace
}  // namespace kestrel::server
