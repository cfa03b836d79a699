// Every RLLC line in and out of every session reaches the black box with its session id and
// direction: a real Server on 127.0.0.1 with the RllcTap into a Recorder, read back from the log.
#include <gtest/gtest.h>

#include <boost/asio/io_context.hpp>
#include <memory>
#include <thread>

#include "blackbox_test_support.h"
#include "kestrel/blackbox/recorder.h"
#include "kestrel/blackbox/rllc_tap.h"
#include "kestrel/protocol/blackbox/log_reader.h"
#include "kestrel/server/command_dispatcher.h"
#include "kestrel/server/component_registry.h"
#include "kestrel/server/messenger.h"
#include "kestrel/server/server.h"
#include "rllc_test_client.h"

namespace bb = kestrel::protocol::blackbox;
using kestrel::blackbox::Recorder;
using kestrel::blackbox::RllcTap;
using kestrel::protocol::blackbox::test::TempDir;
using kestrel::testing::RllcTestClient;

namespace {

constexpr const char* kKey = "0123456789abcdef0123456789abcdef";

// The lines of one session and direction, in recording order.
std::vector<std::string> linesOf(const std::vector<bb::RllcRecord>& records, std::int64_t session,
                                 const std::string& direction) {
    std::vector<std::string> out;
    for (const auto& r : records) {
        if (r.session == session && r.direction == direction) out.push_back(r.line);
    }
    return out;
}

}  // namespace

TEST(BlackboxRllcTap, RecordsEveryLineOfEverySessionWithItsDirection) {
    TempDir dir;
    kestrel::onboard::SteadyClock clock;
    std::vector<std::string> errors;
    kestrel::blackbox::RecorderConfig config;
    config.directory = dir.file("logs");
    Recorder recorder(config, {"", 0, "test", "", 0, "", 0}, clock,
                      [&](const std::string& e) { errors.push_back(e); });
    RllcTap tap(recorder);

    boost::asio::io_context io;
    kestrel::server::ComponentRegistry components;
    kestrel::server::CommandDispatcher dispatcher(components);
    kestrel::server::Messenger messenger;
    kestrel::server::Server server(io, {}, kKey, dispatcher, messenger);
    server.setLineTap(&tap);
    const auto port = server.listen({boost::asio::ip::make_address("127.0.0.1"), 0}).port();
    std::thread thread([&io] { io.run(); });

    std::vector<std::string> pilot_rx, observer_rx;
    {
        RllcTestClient pilot, observer;
        ASSERT_TRUE(pilot.connect(port));
        ASSERT_TRUE(pilot.login(kKey).ok);
        ASSERT_TRUE(observer.connect(port));
        ASSERT_TRUE(observer.login(kKey).ok);
        ASSERT_TRUE(pilot.sendLine("PING one"));
        ASSERT_EQ(pilot.readReply(), "PONG one");
        ASSERT_TRUE(pilot.sendLine("FROBNICATE 1"));  // unknown verb: ERR, also recorded
        const auto err = pilot.readReply();
        ASSERT_TRUE(err);
        ASSERT_EQ(err->rfind("ERR unknown", 0), 0u) << *err;
        messenger.warning("Test", "to both");
        ASSERT_TRUE(observer.sendLine("PING two"));
        ASSERT_EQ(observer.readReply(), "PONG two");
        ASSERT_TRUE(pilot.sendLine("QUIT"));
        ASSERT_TRUE(pilot.waitForClose());
    }
    server.stop();
    for (int i = 0; i < 300 && server.stats().open_sessions > 0; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    io.stop();
    thread.join();
    server.setLineTap(nullptr);
    recorder.stop();
    ASSERT_TRUE(errors.empty()) << errors.front();

    std::string error;
    auto log = bb::LogReader::open(recorder.path(), &error);
    ASSERT_TRUE(log) << error;
    const auto records = log->read<bb::RllcRecord>();
    // Sessions 1 (pilot) and 2 (observer), in both directions.
    const auto pilot_in = linesOf(records, 1, "in");
    const auto pilot_out = linesOf(records, 1, "out");
    ASSERT_EQ(pilot_in.size(), 4u);  // AUTH <mac>, PING, FROBNICATE, QUIT
    EXPECT_EQ(pilot_in[0].rfind("AUTH ", 0), 0u) << pilot_in[0];
    EXPECT_EQ(pilot_in[1], "PING one");
    EXPECT_EQ(pilot_in[2], "FROBNICATE 1");
    EXPECT_EQ(pilot_in[3], "QUIT");
    ASSERT_GE(pilot_out.size(), 7u);
    EXPECT_EQ(pilot_out[0].rfind("HELLO RLLC/1", 0), 0u) << pilot_out[0];
    EXPECT_EQ(pilot_out[1].rfind("AUTH ", 0), 0u) << pilot_out[1];
    EXPECT_EQ(pilot_out[2], "OK pilot");
    auto has = [](const std::vector<std::string>& lines, const std::string& line) {
        return std::find(lines.begin(), lines.end(), line) != lines.end();
    };
    EXPECT_TRUE(has(pilot_out, "PONG one"));
    EXPECT_TRUE(has(pilot_out, "OK QUIT"));
    EXPECT_TRUE(has(pilot_out, "MSG warning Test to both"));
    const auto observer_in = linesOf(records, 2, "in");
    const auto observer_out = linesOf(records, 2, "out");
    ASSERT_EQ(observer_in.size(), 2u);
    EXPECT_EQ(observer_in[1], "PING two");
    EXPECT_TRUE(has(observer_out, "OK observer"));
    EXPECT_TRUE(has(observer_out, "MSG warning Test to both"));
    EXPECT_TRUE(has(observer_out, "PONG two"));
    EXPECT_FALSE(has(observer_out, "PONG one"));  // the pilot's reply is not the observer's
    // Times are non-decreasing per session and direction (socket order).
    double last = -1;
    for (const auto& r : records) {
        if (r.session != 1 || r.direction != "out") continue;
        EXPECT_GE(r.t, last);
        last = r.t;
    }
}
