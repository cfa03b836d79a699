// A small blocking RLLC-over-TLS client for tests (OpenSSL over a POSIX socket on 127.0.0.1).
// Every call is bounded by a timeout (SO_RCVTIMEO/SO_SNDTIMEO), so no test can hang on a silent
// server. It verifies nothing itself: it records the server certificate's SHA-256 fingerprint
// and the test compares it with the pinned one, as the station does. One thread only.
#pragma once

#include <openssl/ssl.h>

#include <cstdint>
#include <optional>
#include <string>

#include "kestrel/protocol/handshake.h"

namespace kestrel::testing {

class TlsTestClient {
  public:
    TlsTestClient();
    ~TlsTestClient();
    TlsTestClient(const TlsTestClient&) = delete;
    TlsTestClient& operator=(const TlsTestClient&) = delete;

    // TCP connect, then the TLS 1.3 handshake. False with error() set when either fails.
    bool connect(std::uint16_t port, double timeout_s = 5.0);
    void close();

    bool sendLine(const std::string& line, double timeout_s = 5.0);
    // The next line without '\n'; nullopt on timeout or close (eof()).
    std::optional<std::string> readLine(double timeout_s = 5.0);
    // The next line that is not TEL or MSG.
    std::optional<std::string> readReply(double timeout_s = 5.0);

    struct Login {
        bool ok = false;
        std::optional<rllc::Role> role;
        std::string error;
    };
    Login login(const std::string& key, double timeout_s = 5.0);

    // "AB:CD:..." of the certificate the server presented (after connect()).
    const std::string& peerFingerprint() const { return fingerprint_; }
    const std::string& error() const { return error_; }
    bool eof() const { return eof_; }

  private:
    void setTimeout(double timeout_s);

    SSL_CTX* ctx_ = nullptr;
    SSL* ssl_ = nullptr;
    int fd_ = -1;
    bool eof_ = false;
    std::string buffer_;
    std::string fingerprint_;
    std::string error_;
};

}  // namespace kestrel::testing
