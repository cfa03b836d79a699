// The Server over TLS and key rotation, in-process on 127.0.0.1 with short timeouts
// (SECURITY.md "Transport", RLLC.md §3.2): login inside TLS with the generated identity, a plain
// client on the TLS port, limits answered inside TLS, and rotating the key while logged in.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "kestrel/protocol/key_file.h"
#include "kestrel/server/command_dispatcher.h"
#include "kestrel/server/component_registry.h"
#include "kestrel/server/messenger.h"
#include "kestrel/server/server.h"
#include "kestrel/server/tls_identity.h"
#include "rllc_test_client.h"
#include "temp_dir.h"
#include "tls_test_client.h"

namespace kestrel::server {
namespace {

using testing::RllcTestClient;
using testing::TempDir;
using testing::TlsTestClient;

constexpr const char* kKey = "0123456789abcdef0123456789abcdef";
constexpr const char* kNewKey = "fedcba9876543210fedcba9876543210";

template <typename F>
bool waitFor(F done) {
    for (int i = 0; i < 300; ++i) {
        if (done()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return done();
}

class ServerTls : public ::testing::Test {
  protected:
    void startServer(ServerConfig config, bool tls) {
        server = std::make_unique<Server>(io, std::move(config), kKey, dispatcher, messenger);
        if (tls) {
            const TlsIdentityResult id =
                loadOrCreateTlsIdentity(dir.file("cert.pem"), dir.file("key.pem"), true);
            ASSERT_TRUE(id.ok) << id.error;
            identity = id.identity;
            std::string error;
            auto context = makeServerTlsContext(identity, &error);
            ASSERT_TRUE(context) << error;
            server->enableTls(context);
        }
        port = server->listen({boost::asio::ip::make_address("127.0.0.1"), 0}).port();
        thread = std::thread([this] { io.run(); });
    }
    void TearDown() override {
        if (server) server->stop();
        io.stop();
        if (thread.joinable()) thread.join();
    }

    TempDir dir;
    TlsIdentity identity;
    boost::asio::io_context io;
    ComponentRegistry components;
    CommandDispatcher dispatcher{components};
    Messenger messenger;
    std::unique_ptr<Server> server;
    std::uint16_t port = 0;
    std::thread thread;
};

TEST_F(ServerTls, LoginRunsInsideTlsWithTheGeneratedCertificate) {
    startServer({}, true);
    TlsTestClient c;
    ASSERT_TRUE(c.connect(port)) << c.error();
    EXPECT_EQ(c.peerFingerprint(), identity.fingerprint);
    EXPECT_EQ(identity.fingerprint.size(), 95u);  // 32 hex pairs and 31 colons
    const auto login = c.login(kKey);
    ASSERT_TRUE(login.ok) << login.error;
    EXPECT_EQ(login.role, rllc::Role::Pilot);
    ASSERT_TRUE(c.sendLine("PING tls"));
    EXPECT_EQ(c.readReply(3.0), "PONG tls");
    EXPECT_TRUE(server->tlsEnabled());
    EXPECT_EQ(server->statusReport().get("transport"), "tls");
    // A wrong key is still refused inside TLS: the RLLC handshake is not replaced by TLS.
    TlsTestClient wrong;
    ASSERT_TRUE(wrong.connect(port)) << wrong.error();
    const auto refused = wrong.login("not-the-key");
    EXPECT_FALSE(refused.ok);
    EXPECT_NE(refused.error.find("auth"), std::string::npos) << refused.error;
    EXPECT_EQ(server->stats().auth_failures, 1u);
}

TEST_F(ServerTls, APlainClientOnTheTlsPortIsClosedWithoutAnRllcLine) {
    ServerConfig config;
    config.handshake_timeout_s = 0.3;
    startServer(config, true);
    // One that talks first: its bytes are no ClientHello, the TLS handshake fails at once.
    RllcTestClient talker;
    ASSERT_TRUE(talker.connect(port));
    ASSERT_TRUE(talker.sendLine("AUTH 00"));
    EXPECT_TRUE(talker.waitForClose(3.0));
    // One that waits for HELLO: the TLS handshake deadline closes it.
    RllcTestClient waiter;
    ASSERT_TRUE(waiter.connect(port));
    EXPECT_FALSE(waiter.readLine(1.0).has_value());  // nothing in clear text, ever
    EXPECT_TRUE(waiter.waitForClose(3.0));
    EXPECT_TRUE(waitFor([&] { return server->stats().tls_failures == 2; }))
        << server->stats().tls_failures;
    EXPECT_EQ(server->stats().auth_failures, 0u);  // no key was guessed
    EXPECT_TRUE(waitFor([&] { return server->stats().open_sessions == 0; }));
    // The server still serves TLS clients.
    TlsTestClient c;
    ASSERT_TRUE(c.connect(port)) << c.error();
    EXPECT_TRUE(c.login(kKey).ok);
}

TEST_F(ServerTls, APlainServerIsNoTlsServer) {
    startServer({}, false);
    TlsTestClient c;
    EXPECT_FALSE(c.connect(port, 2.0));  // the HELLO line is no ServerHello
    EXPECT_NE(c.error().find("TLS handshake"), std::string::npos) << c.error();
    EXPECT_EQ(server->statusReport().get("transport"), "plain");
}

TEST_F(ServerTls, ConnectionsBeyondTheLimitAreToldBusyInsideTls) {
    ServerConfig config;
    config.max_sessions = 1;
    startServer(config, true);
    TlsTestClient first;
    ASSERT_TRUE(first.connect(port)) << first.error();
    ASSERT_TRUE(first.login(kKey).ok);
    TlsTestClient second;
    ASSERT_TRUE(second.connect(port)) << second.error();
    const auto line = second.readLine(3.0);
    ASSERT_TRUE(line);
    EXPECT_EQ(line->rfind("ERR busy", 0), 0u) << *line;
}

TEST_F(ServerTls, ARotatedKeyAppliesToNewLoginsWhileLoggedInSessionsStay) {
    startServer({}, true);
    TlsTestClient before;
    ASSERT_TRUE(before.connect(port)) << before.error();
    ASSERT_TRUE(before.login(kKey).ok);

    server->rotateKey(kNewKey, "test rotation");
    ASSERT_TRUE(waitFor([&] { return server->stats().key_rotations == 1; }));

    TlsTestClient old_key;
    ASSERT_TRUE(old_key.connect(port)) << old_key.error();
    EXPECT_FALSE(old_key.login(kKey).ok);
    TlsTestClient new_key;
    ASSERT_TRUE(new_key.connect(port)) << new_key.error();
    const auto login = new_key.login(kNewKey);
    EXPECT_TRUE(login.ok) << login.error;

    // The session from before the rotation still works, and its operator was told.
    ASSERT_TRUE(before.sendLine("PING still-here"));
    bool told = false;
    for (int i = 0; i < 50; ++i) {
        const auto line = before.readLine(3.0);
        ASSERT_TRUE(line);
        if (line->rfind("MSG warning Server RLLC key rotated (test rotation)", 0) == 0) {
            told = true;
            EXPECT_NE(line->find("1 session(s) logged in stay connected"), std::string::npos)
                << *line;
        }
        if (*line == "PONG still-here") break;
    }
    EXPECT_TRUE(told);
    EXPECT_EQ(server->stats().key_rotations, 1u);
    EXPECT_EQ(server->statusReport().get("key_rotations"), "1");
}

TEST_F(ServerTls, AnEmptyKeyIsNeverRotatedTo) {
    startServer({}, false);
    server->rotateKey("", "test");
    RllcTestClient c;
    ASSERT_TRUE(c.connect(port));
    EXPECT_TRUE(c.login(kKey).ok);
    EXPECT_EQ(server->stats().key_rotations, 0u);
}

// --- the identity files ---

TEST(TlsIdentity, GeneratedOnceWithMode0600AndReloadedUnchanged) {
    TempDir dir;
    const auto first = loadOrCreateTlsIdentity(dir.file("c.pem"), dir.file("k.pem"), true);
    ASSERT_TRUE(first.ok) << first.error;
    EXPECT_TRUE(first.created);
    struct stat st {};
    ASSERT_EQ(::stat(dir.file("k.pem").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    const auto again = loadOrCreateTlsIdentity(dir.file("c.pem"), dir.file("k.pem"), true);
    ASSERT_TRUE(again.ok) << again.error;
    EXPECT_FALSE(again.created);
    EXPECT_EQ(again.identity.fingerprint, first.identity.fingerprint);
    std::string error;
    EXPECT_EQ(certificateFingerprint(first.identity.certificate_pem, &error),
              first.identity.fingerprint);
    // Another identity has another fingerprint (what a station's pin tells apart).
    TempDir other;
    const auto second = loadOrCreateTlsIdentity(other.file("c.pem"), other.file("k.pem"), true);
    ASSERT_TRUE(second.ok) << second.error;
    EXPECT_NE(second.identity.fingerprint, first.identity.fingerprint);
}

TEST(TlsIdentity, RefusesHalfAnIdentityAForeignKeyAndAnExposedKey) {
    TempDir a;
    TempDir b;
    ASSERT_TRUE(loadOrCreateTlsIdentity(a.file("c.pem"), a.file("k.pem"), true).ok);
    ASSERT_TRUE(loadOrCreateTlsIdentity(b.file("c.pem"), b.file("k.pem"), true).ok);

    auto r = loadOrCreateTlsIdentity(a.file("c.pem"), a.file("missing.pem"), true);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("exists but its key"), std::string::npos) << r.error;
    EXPECT_FALSE(std::filesystem::exists(a.file("missing.pem")));  // nothing replaced

    r = loadOrCreateTlsIdentity(a.file("c.pem"), b.file("k.pem"), true);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("does not belong to the certificate"), std::string::npos) << r.error;

    ASSERT_EQ(::chmod(a.file("k.pem").c_str(), 0640), 0);
    r = loadOrCreateTlsIdentity(a.file("c.pem"), a.file("k.pem"), true);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("readable by others"), std::string::npos) << r.error;

    { std::ofstream(a.file("junk.pem")) << "not a certificate\n"; }
    r = loadOrCreateTlsIdentity(a.file("junk.pem"), b.file("k.pem"), false);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("is not a PEM certificate"), std::string::npos) << r.error;

    r = loadOrCreateTlsIdentity(a.file("none-c.pem"), a.file("none-k.pem"), false);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("cannot open TLS certificate"), std::string::npos) << r.error;
}

}  // namespace
}  // namespace kestrel::server
