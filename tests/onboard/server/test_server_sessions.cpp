// The Server in-process on 127.0.0.1 with short timeouts: what the daemon-level integration tests
// cannot check quickly (handshake deadline, the session limit, pilot seat hand-over).
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "kestrel/protocol/handshake.h"
#include "kestrel/server/command_dispatcher.h"
#include "kestrel/server/component_registry.h"
#include "kestrel/server/messenger.h"
#include "kestrel/server/server.h"
#include "rllc_test_client.h"

namespace kestrel::server {
namespace {

using testing::RllcTestClient;

constexpr const char* kKey = "0123456789abcdef0123456789abcdef";

// Polls `done` every 10 ms for at most 3 s.
template <typename F>
bool waitFor(F done) {
    for (int i = 0; i < 300; ++i) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return done();
}

// The next line that is not TEL or MSG (readReply() would also skip nothing else; ROLE is a push
// these tests read explicitly).
std::optional<std::string> readNonPush(RllcTestClient& c, double timeout_s = 3.0) {
    for (int i = 0; i < 100; ++i) {
        const auto line = c.readLine(timeout_s);
        if (!line) return line;
        if (line->rfind("TEL ", 0) == 0 || line->rfind("MSG ", 0) == 0) continue;
        return line;
    }
    return std::nullopt;
}

class ServerFixture : public ::testing::Test {
  protected:
    void startServer(ServerConfig config) {
        server = std::make_unique<Server>(io, std::move(config), kKey, dispatcher, messenger);
        port = server->listen({boost::asio::ip::make_address("127.0.0.1"), 0}).port();
        thread = std::thread([this] { io.run(); });
    }
    void TearDown() override {
        if (server) server->stop();
        io.stop();
        if (thread.joinable()) thread.join();
    }

    boost::asio::io_context io;
    ComponentRegistry components;
    CommandDispatcher dispatcher{components};
    Messenger messenger;
    std::unique_ptr<Server> server;
    std::uint16_t port = 0;
    std::thread thread;
};

TEST_F(ServerFixture, SilentClientIsClosedAfterTheHandshakeTimeout) {
    ServerConfig config;
    config.handshake_timeout_s = 0.3;
    startServer(config);
    RllcTestClient c;
    ASSERT_TRUE(c.connect(port));
    EXPECT_EQ(c.readLine()->rfind("HELLO RLLC/1 ", 0), 0u);
    EXPECT_EQ(c.readLine()->rfind("AUTH ", 0), 0u);
    const auto err = c.readLine(3.0);
    ASSERT_TRUE(err);
    EXPECT_EQ(err->rfind("ERR auth no valid AUTH within", 0), 0u) << *err;
    EXPECT_TRUE(c.waitForClose(3.0));
    EXPECT_EQ(server->stats().auth_failures, 1u);
}

TEST_F(ServerFixture, AnythingButAuthBeforeLoginFailsTheHandshake) {
    startServer({});
    RllcTestClient c;
    ASSERT_TRUE(c.connect(port));
    c.readLine();
    c.readLine();
    ASSERT_TRUE(c.sendLine("PING x"));
    const auto err = c.readLine(3.0);
    ASSERT_TRUE(err);
    EXPECT_EQ(err->rfind("ERR auth", 0), 0u) << *err;
    EXPECT_TRUE(c.waitForClose(3.0));
}

TEST_F(ServerFixture, ConnectionsBeyondTheLimitGetBusy) {
    ServerConfig config;
    config.max_sessions = 1;
    startServer(config);
    RllcTestClient first;
    ASSERT_TRUE(first.connect(port));
    ASSERT_TRUE(first.login(kKey).ok);
    RllcTestClient second;
    ASSERT_TRUE(second.connect(port));
    const auto line = second.readLine(3.0);
    ASSERT_TRUE(line);
    EXPECT_EQ(line->rfind("ERR busy", 0), 0u) << *line;
    EXPECT_TRUE(second.waitForClose(3.0));
}

TEST_F(ServerFixture, AfterThePilotLeavesTheNextClientObservesUntilItClaims) {
    startServer({});
    auto pilot = std::make_unique<RllcTestClient>();
    ASSERT_TRUE(pilot->connect(port));
    EXPECT_EQ(pilot->login(kKey).role, rllc::Role::Pilot);
    RllcTestClient observer;
    ASSERT_TRUE(observer.connect(port));
    EXPECT_EQ(observer.login(kKey).role, rllc::Role::Observer);
    pilot.reset();  // the pilot disconnects
    ASSERT_TRUE(waitFor([&] { return !server->stats().pilot_present; }));
    // A new client (e.g. the pilot's station reconnecting) is not silently made pilot.
    RllcTestClient next;
    ASSERT_TRUE(next.connect(port));
    EXPECT_EQ(next.login(kKey).role, rllc::Role::Observer);
    ASSERT_TRUE(next.sendLine("TAKEOFF 1.0"));
    auto reply = next.readReply(3.0);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR role", 0), 0u) << *reply;
    // It claims the free seat: ROLE first, then OK; the vehicle has a pilot again.
    ASSERT_TRUE(next.sendLine("PILOT claim"));
    const auto role = readNonPush(next);
    ASSERT_TRUE(role);
    EXPECT_EQ(role->rfind("ROLE pilot session=", 0), 0u) << *role;
    EXPECT_NE(role->find(" requests=none"), std::string::npos) << *role;
    EXPECT_EQ(readNonPush(next), "OK PILOT claim");
    EXPECT_TRUE(server->stats().pilot_present);
    ASSERT_TRUE(next.sendLine("TAKEOFF 1.0"));  // now past the role check (no handler here)
    reply = next.readReply(3.0);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR unsupported", 0), 0u) << *reply;
    // The older observer cannot claim a held seat.
    ASSERT_TRUE(observer.sendLine("PILOT claim"));
    reply = readNonPush(observer);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR state the pilot seat is held by session", 0), 0u) << *reply;
}

TEST_F(ServerFixture, AnObserverRequestsAndThePilotGrantsTheSeat) {
    startServer({});
    RllcTestClient pilot;
    ASSERT_TRUE(pilot.connect(port));
    ASSERT_EQ(pilot.login(kKey).role, rllc::Role::Pilot);
    RllcTestClient observer;
    ASSERT_TRUE(observer.connect(port));
    ASSERT_EQ(observer.login(kKey).role, rllc::Role::Observer);
    ASSERT_TRUE(observer.sendLine("PILOT request"));
    EXPECT_EQ(readNonPush(observer), "OK PILOT request");
    // The pilot is told who asks (session ids: pilot 1, observer 2 on a fresh server).
    EXPECT_EQ(readNonPush(pilot), "ROLE pilot session=1 pilot=1 requests=2");
    ASSERT_TRUE(pilot.sendLine("PILOT grant 3"));  // not a requester
    auto reply = readNonPush(pilot);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR range session 3 has not requested", 0), 0u) << *reply;
    ASSERT_TRUE(pilot.sendLine("PILOT grant 2"));
    EXPECT_EQ(readNonPush(pilot), "ROLE observer session=1 pilot=2 requests=none");
    EXPECT_EQ(readNonPush(pilot), "OK PILOT grant");
    EXPECT_EQ(readNonPush(observer), "ROLE pilot session=2 pilot=2 requests=none");
    EXPECT_TRUE(server->stats().pilot_present);
    EXPECT_EQ(server->stats().pilot_handovers, 2u);
    // Roles are applied from the next command on: the old pilot may no longer move it.
    ASSERT_TRUE(pilot.sendLine("HOLD"));
    reply = pilot.readReply(3.0);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR role", 0), 0u) << *reply;
    // The new pilot releases: no pilot (the vehicle holds), the seat is free for a claim.
    ASSERT_TRUE(observer.sendLine("PILOT release"));
    EXPECT_EQ(readNonPush(observer), "ROLE observer session=2 pilot=none requests=none");
    EXPECT_EQ(readNonPush(observer), "OK PILOT release");
    EXPECT_FALSE(server->stats().pilot_present);
}

TEST_F(ServerFixture, AWrongKeyIsAnsweredAfterADelayThatDoublesPerAddress) {
    ServerConfig config;
    config.auth_throttle.base_delay_s = 0.2;
    startServer(config);
    const auto failOnce = [&] {
        RllcTestClient c;
        EXPECT_TRUE(c.connect(port));
        c.readLine();
        c.readLine();
        const auto sent = std::chrono::steady_clock::now();
        EXPECT_TRUE(c.sendLine("AUTH " + std::string(64, 'a')));
        const auto err = c.readLine(5.0);
        const double waited =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
        EXPECT_TRUE(err && err->rfind("ERR auth wrong key", 0) == 0) << err.value_or("none");
        EXPECT_TRUE(c.waitForClose(3.0));
        return waited;
    };
    EXPECT_GE(failOnce(), 0.19);  // 1st failure from 127.0.0.1: 0.2 s
    EXPECT_GE(failOnce(), 0.39);  // 2nd in a row: 0.4 s
    EXPECT_EQ(server->stats().auth_failures, 2u);
    // A right key is never delayed, and it resets the address.
    RllcTestClient good;
    ASSERT_TRUE(good.connect(port));
    ASSERT_TRUE(good.login(kKey).ok);
    // Operators were told (first failure, and the second: powers of two).
    ASSERT_TRUE(good.sendLine("PING x"));
    ASSERT_EQ(good.readReply(3.0), "PONG x");
    std::size_t warnings = 0;
    for (const auto& m : good.skippedMsg()) {
        if (m.rfind("MSG warning Server failed login from 127.0.0.1", 0) == 0) ++warnings;
    }
    EXPECT_EQ(warnings, 2u);
    // After the reset the next failure is the first of a new run again: 0.2 s, and announced
    // (it would be the third in a row, 0.8 s and not announced, without the reset).
    EXPECT_GE(failOnce(), 0.19);
    ASSERT_TRUE(good.sendLine("PING y"));
    ASSERT_EQ(good.readReply(3.0), "PONG y");
    std::size_t first_of_run = 0;
    for (const auto& m : good.skippedMsg()) {
        if (m.rfind("MSG warning Server failed login from 127.0.0.1", 0) == 0 &&
            m.find(", 1 in a row from 127.0.0.1") != std::string::npos) {
            ++first_of_run;
        }
    }
    EXPECT_EQ(first_of_run, 2u);
}

TEST_F(ServerFixture, HalfOpenLoginsAreLimitedPerAddressAndInTotal) {
    ServerConfig config;
    config.max_unauthenticated_per_peer = 2;
    startServer(config);
    RllcTestClient a, b, c;
    ASSERT_TRUE(a.connect(port));
    ASSERT_TRUE(b.connect(port));
    ASSERT_EQ(b.readLine()->rfind("HELLO", 0), 0u);
    ASSERT_TRUE(waitFor([&] { return server->stats().connections == 2; }));
    ASSERT_TRUE(c.connect(port));
    auto line = c.readLine(3.0);
    ASSERT_TRUE(line);
    EXPECT_EQ(line->rfind("ERR busy 2 connections from 127.0.0.1 are still logging in", 0), 0u)
        << *line;
    EXPECT_TRUE(c.waitForClose(3.0));
    // Once one of them logs in, there is room again.
    ASSERT_TRUE(a.login(kKey).ok);
    RllcTestClient d;
    ASSERT_TRUE(d.connect(port));
    EXPECT_EQ(d.readLine(3.0)->rfind("HELLO", 0), 0u);
    EXPECT_EQ(server->stats().refused, 1u);
}

TEST_F(ServerFixture, UnauthenticatedTotalLimitAppliesAcrossAddresses) {
    ServerConfig config;
    config.max_unauthenticated = 1;
    startServer(config);
    RllcTestClient a, b;
    ASSERT_TRUE(a.connect(port));
    ASSERT_EQ(a.readLine()->rfind("HELLO", 0), 0u);
    ASSERT_TRUE(b.connect(port));
    const auto line = b.readLine(3.0);
    ASSERT_TRUE(line);
    EXPECT_EQ(line->rfind("ERR busy 1 connections are still logging in", 0), 0u) << *line;
}

TEST_F(ServerFixture, AnIdleSessionIsClosedAndPingKeepsOneAlive) {
    ServerConfig config;
    config.idle_timeout_s = 0.5;
    startServer(config);
    RllcTestClient quiet, pinging;
    ASSERT_TRUE(quiet.connect(port));
    ASSERT_TRUE(quiet.login(kKey).ok);
    ASSERT_TRUE(pinging.connect(port));
    ASSERT_TRUE(pinging.login(kKey).ok);
    // 1.5 s = three idle timeouts, one PING every 0.2 s.
    for (int i = 0; i < 8; ++i) {
        ASSERT_TRUE(pinging.sendLine("PING " + std::to_string(i)));
        ASSERT_EQ(pinging.readReply(3.0), "PONG " + std::to_string(i));
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    std::optional<std::string> err;
    for (int i = 0; i < 50 && !err; ++i) {
        const auto line = quiet.readLine(0.2);
        if (line && line->rfind("ERR ", 0) == 0) err = line;
        if (quiet.eof()) break;
    }
    ASSERT_TRUE(err);
    EXPECT_EQ(err->rfind("ERR busy idle for 0.5 s without a line from the client", 0), 0u) << *err;
    EXPECT_TRUE(quiet.waitForClose(3.0));
    EXPECT_EQ(server->stats().idle_closed, 1u);
    ASSERT_TRUE(pinging.sendLine("PING last"));
    EXPECT_EQ(pinging.readReply(3.0), "PONG last");
}

TEST_F(ServerFixture, MessagesReachLoggedInClientsOnceEach) {
    startServer({});
    messenger.info("Test", "from the backlog");
    RllcTestClient c;
    ASSERT_TRUE(c.connect(port));
    ASSERT_TRUE(c.login(kKey).ok);
    messenger.warning("Test", "broadcast live");
    ASSERT_TRUE(c.sendLine("PING end"));
    // Both MSGs come before the PONG (ordering on the I/O thread), each exactly once.
    ASSERT_EQ(c.readReply(3.0), "PONG end");
    EXPECT_EQ(c.skippedMsg(), (std::vector<std::string>{"MSG info Test from the backlog",
                                                        "MSG warning Test broadcast live"}));
}

}  // namespace
}  // namespace kestrel::server
