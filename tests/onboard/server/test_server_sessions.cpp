// The Server in-process on 127.0.0.1 with short timeouts: what the daemon-level integration tests
// cannot check quickly (handshake deadline, the session limit, pilot seat hand-over).
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <memory>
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

TEST_F(ServerFixture, PilotSeatGoesToTheNextClientToAuthenticate) {
    startServer({});
    auto pilot = std::make_unique<RllcTestClient>();
    ASSERT_TRUE(pilot->connect(port));
    EXPECT_EQ(pilot->login(kKey).role, rllc::Role::Pilot);
    RllcTestClient observer;
    ASSERT_TRUE(observer.connect(port));
    EXPECT_EQ(observer.login(kKey).role, rllc::Role::Observer);
    pilot.reset();  // the pilot disconnects
    // Wait (bounded) until the server has noticed.
    for (int i = 0; i < 300 && server->stats().pilot_present; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_FALSE(server->stats().pilot_present);
    RllcTestClient next;
    ASSERT_TRUE(next.connect(port));
    EXPECT_EQ(next.login(kKey).role, rllc::Role::Pilot);
    // The observer stays an observer.
    ASSERT_TRUE(observer.sendLine("TAKEOFF 1.0"));
    const auto reply = observer.readReply(3.0);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->rfind("ERR role", 0), 0u) << *reply;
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
