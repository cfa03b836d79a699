// Session: one RLLC client connection (one TCP socket, plain or TLS: see transport.h), from
// greeting to close.
//
//  0. With TLS, the TLS handshake comes first; it must complete within the same handshake
//     timeout as the login, and a failed one (a plain client on the TLS port, a bad ClientHello)
//     closes the connection without a reply. Nothing is written before it is done.
//  1. Sends `HELLO RLLC/1 <banner>` and `AUTH <nonce>` (rllc::ServerHandshake).
//  2. Until authenticated, every line must be a correct `AUTH <mac>`; anything else (a wrong MAC,
//     another verb, a malformed or too long line) fails the login: the session stops reading,
//     waits the Server's per-address delay (AuthThrottle), answers `ERR auth ...` and closes.
//     A client that has not authenticated within the handshake timeout (10 s) is told so and
//     closed (no delay: it made no guess).
//  3. On success the Server assigns the role; the session sends `OK pilot|observer`, then the
//     messenger's backlog as MSG lines, then receives broadcasts (TEL, MSG).
//  4. Each line after that is parsed (errors → `ERR <code> <text>`, the connection stays open;
//     too long → `ERR toolong`) and dispatched: PILOT by the Server (the pilot seat), everything
//     else by the CommandDispatcher with the session's current role.
//  5. With an idle timeout configured, a session that sends no line for that long is told
//     `ERR busy idle ...` and closed.
// Output goes through a bounded WriteQueue: a slow client loses TEL lines first; if even the
// other lines do not fit, or a full queue has made no write progress for the stall timeout, the
// session is closed with a logged warning. Nothing here blocks.
//
// Threads: every member runs on the server's I/O thread (a single-threaded io_context).
#pragma once

#include <set>
#include <string>

#include <array>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "kestrel/onboard/line_tap.h"
#include "kestrel/protocol/handshake.h"
#include "kestrel/protocol/line_framer.h"
#include "kestrel/protocol/message.h"
#include "kestrel/server/transport.h"
#include "kestrel/server/write_queue.h"

namespace kestrel::server {

class Server;

class Session : public std::enable_shared_from_this<Session> {
  public:
    // The login is checked against the server's key as it is now (a key rotated later applies
    // to later connections).
    Session(std::unique_ptr<Transport> transport, std::uint64_t id, Server& server);

    void start();
    // Refuses the connection (`ERR busy <reason>`, after the TLS handshake with TLS) and closes
    // it once written.
    void refuse(std::string_view reason);

    // A broadcast line (already formatted, with '\n'); ignored until authenticated.
    void deliver(const std::string& line, bool droppable);
    // A messenger line with its sequence number; skipped if the backlog already carried it.
    void deliverLog(std::uint64_t seq, const std::string& line);

    // Closes the socket now. `reason` is logged.
    void close(std::string_view reason);
    // Stops reading; closes once the queued output is written (at most close_linger_s later).
    void closeAfterFlush(std::string reason);

    // Stream subscriptions (RLLC `STREAM scan|map on|off`); all off at login.
    void setStream(const std::string& stream, bool on) {
        if (on) {
            streams_.insert(stream);
        } else {
            streams_.erase(stream);
        }
    }
    bool subscribed(const std::string& stream) const { return streams_.count(stream) != 0; }

    // Sends a server-initiated line (ROLE) to an authenticated session.
    void sendMessage(const rllc::Message& message);

    std::uint64_t id() const { return id_; }
    bool authenticated() const { return authenticated_; }
    bool closed() const { return closed_; }
    rllc::Role role() const;  // the pilot seat's current answer for this session
    const std::string& peer() const { return peer_; }        // "address:port"
    const std::string& address() const { return address_; }  // the client's address only

  private:
    // Starts the transport (the TLS handshake) under the handshake deadline; then greets, or
    // sends the refusal.
    void begin(std::optional<std::string> refusal);
    void onTransportReady(const std::optional<std::string>& refusal);
    void doRead();
    void onLine(std::string line);
    void onTooLong();
    void handshakeLine(const std::string& line);
    void failHandshake(std::string text);
    void rejectLogin(rllc::Message reply, std::string reason);
    void armIdleTimer(std::chrono::steady_clock::duration after);
    void send(const rllc::Message& message);
    void enqueue(std::string bytes, bool droppable);
    void doWrite();
    // Reports the batch just written, line by line.
    void tapWritten(onboard::LineTap& tap, const std::string& batch) const;

    std::unique_ptr<Transport> transport_;
    const std::uint64_t id_;
    Server& server_;
    std::string peer_;
    std::string address_;
    boost::asio::steady_timer timer_;  // handshake deadline or login rejection, then the linger
    boost::asio::steady_timer idle_timer_;
    rllc::LineFramer framer_;
    rllc::ServerHandshake handshake_;
    WriteQueue queue_;
    std::array<char, 4096> read_buffer_{};
    std::chrono::steady_clock::time_point write_started_{};
    std::chrono::steady_clock::time_point last_input_ = std::chrono::steady_clock::now();
    bool transport_ready_ = false;  // the TLS handshake is done (at once when plain)
    bool authenticated_ = false;
    bool rejecting_ = false;  // login failed: waiting out the delay before ERR auth
    bool closing_ = false;    // no more input is processed; close once the queue is flushed
    bool closed_ = false;
    std::string close_reason_;
    std::uint64_t log_seen_ = 0;  // highest messenger seq delivered
    std::set<std::string> streams_;
};

}  // namespace kestrel::server
