// Transport security in the real kestrel-onboard (SECURITY.md "Transport", RLLC.md §3.2):
// plain TCP refused on a non-loopback address, RLLC login over TLS with the certificate the
// daemon generated and logged, and key rotation by SIGHUP while a session stays logged in.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "daemon_process.h"
#include "kestrel/protocol/key_file.h"
#include "rllc_test_client.h"
#include "temp_dir.h"
#include "tls_test_client.h"

namespace kestrel {
namespace {

using testing::DaemonProcess;
using testing::RllcTestClient;
using testing::TempDir;
using testing::TlsTestClient;

constexpr const char* kBinary = KESTREL_ONBOARD_BINARY;

// The fingerprint from the daemon's "TLS certificate SHA-256 fingerprint XX:..." log line.
std::string loggedFingerprint(const std::string& stderr_text) {
    const std::string marker = "TLS certificate SHA-256 fingerprint ";
    const auto at = stderr_text.find(marker);
    if (at == std::string::npos) return {};
    return stderr_text.substr(at + marker.size(), 95);
}

class TransportSecurity : public ::testing::Test {
  protected:
    void SetUp() override {
        key = rllc::makeRandomKey();
        ASSERT_TRUE(rllc::writeKeyFile(dir.file("rllc.key"), key).ok);
    }
    void start(std::vector<std::string> extra) {
        std::vector<std::string> args{"--listen", "127.0.0.1:0", "--key-file", dir.file("rllc.key"),
                                      "--no-blackbox"};
        args.insert(args.end(), extra.begin(), extra.end());
        daemon = std::make_unique<DaemonProcess>();
        ASSERT_TRUE(daemon->start(kBinary, args, dir.file("stderr.txt")));
        const auto p = daemon->waitForListening(10.0);
        ASSERT_TRUE(p) << daemon->stderrText();
        port = *p;
    }

    TempDir dir;
    std::string key;
    std::unique_ptr<DaemonProcess> daemon;
    std::uint16_t port = 0;
};

TEST_F(TransportSecurity, PlainTcpOnANonLoopbackAddressIsRefusedWithExitTwo) {
    daemon = std::make_unique<DaemonProcess>();
    ASSERT_TRUE(daemon->start(kBinary,
                              {"--listen", "0.0.0.0:0", "--key-file", dir.file("rllc.key")},
                              dir.file("stderr.txt")));
    EXPECT_EQ(daemon->waitForExit(10.0), 2);
    const std::string err = daemon->stderrText();
    EXPECT_NE(err.find("is not a loopback address"), std::string::npos) << err;
    EXPECT_NE(err.find("--tls"), std::string::npos) << err;
}

TEST_F(TransportSecurity, TheStationLogsInOverTlsWithTheCertificateTheDaemonGeneratedAndLogged) {
    start({"--tls"});
    // Generated beside the key file at first start; the key file 0600.
    struct stat st {};
    ASSERT_EQ(::stat(dir.file("tls-key.pem").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    const std::string fingerprint = loggedFingerprint(daemon->stderrText());
    ASSERT_EQ(fingerprint.size(), 95u) << daemon->stderrText();

    TlsTestClient c;
    ASSERT_TRUE(c.connect(port)) << c.error();
    EXPECT_EQ(c.peerFingerprint(), fingerprint);  // what the station's pin compares
    const auto login = c.login(key);
    ASSERT_TRUE(login.ok) << login.error;
    ASSERT_TRUE(c.sendLine("PING over-tls"));
    EXPECT_EQ(c.readReply(3.0), "PONG over-tls");

    // A plain RLLC client gets no clear-text line and is closed.
    RllcTestClient plain;
    ASSERT_TRUE(plain.connect(port));
    ASSERT_TRUE(plain.sendLine("AUTH 00"));
    EXPECT_TRUE(plain.waitForClose(5.0));

    // The identity survives a restart: the stations' pins stay valid.
    daemon.reset();
    start({"--tls"});
    EXPECT_EQ(loggedFingerprint(daemon->stderrText()), fingerprint);
}

TEST_F(TransportSecurity, SighupRotatesTheKeyAndLoggedInSessionsStay) {
    start({"--tls"});
    TlsTestClient before;
    ASSERT_TRUE(before.connect(port)) << before.error();
    ASSERT_TRUE(before.login(key).ok);

    // A broken key file first: the current key stays, operators are told.
    ASSERT_EQ(::chmod(dir.file("rllc.key").c_str(), 0644), 0);
    daemon->signal(SIGHUP);
    bool refused_told = false;
    for (int i = 0; i < 200 && !refused_told; ++i) {
        const auto line = before.readLine(5.0);
        ASSERT_TRUE(line) << daemon->stderrText();
        refused_told = line->rfind("MSG error Server SIGHUP: the RLLC key was not rotated", 0) == 0;
    }
    EXPECT_TRUE(refused_told);
    {
        TlsTestClient still_old;
        ASSERT_TRUE(still_old.connect(port)) << still_old.error();
        EXPECT_TRUE(still_old.login(key).ok);
    }

    // The real rotation.
    const std::string new_key = rllc::makeRandomKey();
    ASSERT_TRUE(rllc::writeKeyFile(dir.file("rllc.key"), new_key).ok);  // 0600 again
    daemon->signal(SIGHUP);
    bool rotated_told = false;
    for (int i = 0; i < 200 && !rotated_told; ++i) {
        const auto line = before.readLine(5.0);
        ASSERT_TRUE(line) << daemon->stderrText();
        rotated_told = line->rfind("MSG warning Server RLLC key rotated (SIGHUP", 0) == 0;
    }
    EXPECT_TRUE(rotated_told);

    TlsTestClient with_old;
    ASSERT_TRUE(with_old.connect(port)) << with_old.error();
    EXPECT_FALSE(with_old.login(key).ok);
    TlsTestClient with_new;
    ASSERT_TRUE(with_new.connect(port)) << with_new.error();
    const auto login = with_new.login(new_key);
    EXPECT_TRUE(login.ok) << login.error;
    // The session from before still works.
    ASSERT_TRUE(before.sendLine("PING after-rotation"));
    EXPECT_EQ(before.readReply(5.0), "PONG after-rotation");
    EXPECT_NE(daemon->stderrText().find("RLLC key rotated"), std::string::npos);
}

}  // namespace
}  // namespace kestrel
