// A small blocking RLLC client for tests (POSIX sockets on 127.0.0.1). Every call takes a
// timeout, so no test can hang on a silent or stalled daemon. Not thread-safe; one per thread.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "kestrel/protocol/handshake.h"

namespace kestrel::testing {

class RllcTestClient {
  public:
    RllcTestClient() = default;
    ~RllcTestClient();
    RllcTestClient(const RllcTestClient&) = delete;
    RllcTestClient& operator=(const RllcTestClient&) = delete;

    // `receive_buffer_bytes` > 0 sets SO_RCVBUF before connecting (to make a client slow).
    bool connect(std::uint16_t port, double timeout_s = 5.0, int receive_buffer_bytes = 0);
    void close();

    // Sends `line` plus '\n' (or raw bytes). False when the connection is gone or the send did
    // not complete within the timeout.
    bool sendLine(const std::string& line, double timeout_s = 5.0);
    bool sendRaw(const std::string& bytes, double timeout_s = 5.0);

    // The next line (without '\n'); nullopt on timeout or when the server closed (see eof()).
    std::optional<std::string> readLine(double timeout_s = 5.0);
    // The next line that is not a push (TEL, MSG, SCAN, MAP) (a command's reply); skipped lines are counted.
    std::optional<std::string> readReply(double timeout_s = 5.0);
    // Reads until the server closes; true if it did within the timeout.
    bool waitForClose(double timeout_s = 5.0);

    struct Login {
        bool ok = false;
        std::optional<rllc::Role> role;
        std::string error;  // the server's ERR text, or what went wrong
    };
    // Runs rllc::ClientHandshake with `key` (HELLO, AUTH nonce → AUTH mac → OK role / ERR auth).
    Login login(const std::string& key, double timeout_s = 5.0);

    bool eof() const { return eof_; }
    std::size_t skippedTel() const { return skipped_tel_; }
    std::size_t skippedStream() const { return skipped_stream_; }  // SCAN and MAP lines
    const std::vector<std::string>& skippedMsg() const { return skipped_msg_; }

  private:
    int fd_ = -1;
    bool eof_ = false;
    std::string buffer_;
    std::size_t skipped_tel_ = 0;
    std::size_t skipped_stream_ = 0;
    std::vector<std::string> skipped_msg_;
};

}  // namespace kestrel::testing
