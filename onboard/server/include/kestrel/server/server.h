// Server: the RLLC listener of kestrel-onboard (Boost.Asio, one I/O thread).
//
// Roles (PilotSeat, RLLC.md §4.1/§5.7): the first session to authenticate while nobody has ever
// been pilot becomes the pilot; every other one is an observer. The seat changes hands only on
// request: PILOT claim (free seat), request/grant (hand-over), release. When the pilot disconnects
// the seat stays free — stats().pilot_present goes false, so the vehicle holds — until a session
// claims it; a station that reconnects is an observer until it claims.
//
// Transport (SECURITY.md): plain TCP, or TLS after enableTls(); the session logic is the same
// (Transport). The RLLC handshake runs inside TLS too.
//
// Key rotation (RLLC.md §3.2): rotateKey() replaces the key for connections accepted from then
// on; sessions already logged in stay, a login already challenged completes against the key it
// was challenged with. It is logged and told to operators (MSG).
//
// Limits (RLLC.md §3, §6): max_sessions connections at once; max_unauthenticated connections in
// the handshake (max_unauthenticated_per_peer from one address); a failed handshake is answered
// only after AuthThrottle's per-address delay and logged; optional idle timeout.
//
// Threads: the io_context passed in must be run by exactly one thread (the I/O thread); all
// sessions live on it. broadcast(), stop(), rotateKey(), stats() and statusReport() are
// thread-safe and may be called from any thread (they post to the I/O thread). listen() and
// enableTls() are called before the I/O thread runs, or on it.
#pragma once

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl/context.hpp>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "kestrel/onboard/line_tap.h"
#include "kestrel/protocol/handshake.h"
#include "kestrel/protocol/message.h"
#include "kestrel/protocol/telemetry.h"
#include "kestrel/server/auth_throttle.h"
#include "kestrel/server/command_dispatcher.h"
#include "kestrel/server/messenger.h"
#include "kestrel/server/pilot_seat.h"
#include "kestrel/server/write_queue.h"

namespace kestrel::server {

class Session;

struct ServerConfig {
    std::string banner = "kestrel-onboard";  // HELLO RLLC/1 <banner>
    double handshake_timeout_s = 10.0;       // s; unauthenticated connections are closed after it
    double stall_timeout_s = 10.0;           // s; a full queue without write progress → close
    double close_linger_s = 2.0;             // s; how long a closing session may flush its queue
    std::size_t write_queue_bytes = WriteQueue::kDefaultCapacityBytes;  // per session
    // Connections at once, authenticated or not (64 observers + a pilot fit); more get ERR busy.
    std::size_t max_sessions = 72;
    std::size_t max_unauthenticated = 16;          // connections still in the handshake
    std::size_t max_unauthenticated_per_peer = 4;  // ... of them from one client address
    // s; 0 = off. An authenticated session that sends no line for this long is closed with
    // ERR busy (clients keep alive with PING, RLLC.md §6). Off by default: a client other than
    // kestrel-station may not ping, and an observer may legitimately be silent for hours.
    double idle_timeout_s = 0;
    AuthThrottleConfig auth_throttle;  // delay before a failed handshake is answered
    bool first_login_pilots = true;    // the first login ever becomes pilot (PilotSeat)
};

struct ServerStats {
    std::uint64_t connections = 0;    // TCP connections accepted
    std::uint64_t authenticated = 0;  // sessions that passed the handshake ("clients served")
    std::uint64_t auth_failures = 0;
    std::uint64_t commands = 0;       // commands dispatched after authentication
    std::uint64_t tel_written = 0;    // TEL lines written to client sockets (all sessions)
    std::uint64_t tel_dropped = 0;    // TEL lines dropped for slow clients
    std::uint64_t slow_closed = 0;    // sessions closed because their queue overflowed or stalled
    std::uint64_t refused = 0;        // connections refused with ERR busy (limits)
    std::uint64_t idle_closed = 0;    // sessions closed by the idle timeout
    std::uint64_t tls_failures = 0;   // TLS handshakes that failed or timed out
    std::uint64_t key_rotations = 0;  // rotateKey() calls applied
    std::size_t open_sessions = 0;
    bool pilot_present = false;
    std::uint64_t pilot_handovers = 0;  // times the seat went to a session (login, claim, grant)
};

class Server {
  public:
    Server(boost::asio::io_context& io, ServerConfig config, std::string key,
           const CommandDispatcher& dispatcher, Messenger& messenger);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    // Binds and listens on `endpoint` (port 0 = ephemeral) and starts accepting; returns the bound
    // endpoint. Throws boost::system::system_error (e.g. address in use).
    boost::asio::ip::tcp::endpoint listen(const boost::asio::ip::tcp::endpoint& endpoint);

    // Sends `message` to every authenticated session. TEL lines may be dropped for slow clients.
    void broadcast(const rllc::Message& message);

    // Sends `message` only to the sessions subscribed to `stream` (STREAM scan|map on). Such
    // lines are droppable for slow clients, like TEL.
    void broadcastStream(const std::string& stream, const rllc::Message& message);

    // Subscribes or unsubscribes a session. I/O thread only (a STREAM handler runs there).
    // False when there is no such session.
    bool setStream(std::uint64_t session_id, const std::string& stream, bool on);

    // Every line read or written by a session goes to `tap` (nullptr = none). Call before
    // listen(); `tap` must outlive the sessions (see line_tap.h).
    void setLineTap(onboard::LineTap* tap) { tap_ = tap; }

    // Every connection accepted from now on speaks TLS with `context` (tls_identity.h); plain
    // clients fail the TLS handshake and are closed. Call before listen().
    void enableTls(std::shared_ptr<boost::asio::ssl::context> context) {
        tls_ = std::move(context);
    }
    bool tlsEnabled() const { return tls_ != nullptr; }

    // Logins accepted from now on are checked against `key` (non-empty); `origin` says why, for
    // the log and the operators' MSG (e.g. "SIGHUP: re-read /path/rllc.key").
    void rotateKey(std::string key, std::string origin);

    // Stops accepting and closes every session (each may flush for close_linger_s).
    void stop();

    ServerStats stats() const;
    // state=ok|off rate_hz=0 (event-driven) clients=<open> pilot=yes|no served=<n> ...
    rllc::KeyValues statusReport() const;

    const ServerConfig& config() const { return config_; }

  private:
    friend class Session;
    // Session callbacks (I/O thread).
    rllc::Role assignRole(Session& session);
    void sessionClosed(Session& session);
    rllc::Role roleOf(std::uint64_t session) const { return seat_.roleOf(session); }
    // PILOT <action> [<session>]: the replies for the sender (ROLE before OK), ROLE pushes to
    // the other sessions concerned, and a MSG for everyone.
    DispatchResult pilotCommand(Session& session, const rllc::Message& message);
    // A failed handshake: logs it and returns how long to wait before answering (s).
    double handshakeFailed(Session& session, const std::string& reason);
    void applySeatOutcome(const PilotSeat::Outcome& outcome);
    std::string describe(std::uint64_t session) const;  // "session 3 (127.0.0.1:4711)"
    const CommandDispatcher& dispatcher() const { return dispatcher_; }
    Messenger& messenger() { return messenger_; }
    onboard::LineTap* lineTap() const { return tap_; }
    const std::string& key() const { return key_; }
    boost::asio::io_context& io() { return io_; }

    void doAccept();
    // Formats `message` once and queues it to every authenticated session (only those
    // subscribed to `stream`, when given).
    void deliverToAll(const rllc::Message& message, std::optional<std::string> stream,
                      bool droppable);
    void deliverLog(const Messenger::Entry& entry);

    boost::asio::io_context& io_;
    const ServerConfig config_;
    std::string key_;                                 // I/O thread only (rotateKey posts)
    std::shared_ptr<boost::asio::ssl::context> tls_;  // null = plain TCP
    const CommandDispatcher& dispatcher_;
    Messenger& messenger_;
    boost::asio::ip::tcp::acceptor acceptor_;
    std::map<std::uint64_t, std::shared_ptr<Session>> sessions_;  // I/O thread only
    PilotSeat seat_;                                              // I/O thread only
    AuthThrottle throttle_;                                       // I/O thread only
    std::uint64_t next_id_ = 1;
    bool stopping_ = false;
    onboard::LineTap* tap_ = nullptr;  // set before listen(), read on the I/O thread

    std::atomic<bool> listening_{false};
    std::atomic<std::uint64_t> connections_{0};
    std::atomic<std::uint64_t> authenticated_{0};
    std::atomic<std::uint64_t> auth_failures_{0};
    std::atomic<std::uint64_t> commands_{0};
    std::atomic<std::uint64_t> tel_written_{0};
    std::atomic<std::uint64_t> tel_dropped_{0};
    std::atomic<std::uint64_t> slow_closed_{0};
    std::atomic<std::uint64_t> refused_{0};
    std::atomic<std::uint64_t> idle_closed_{0};
    std::atomic<std::uint64_t> tls_failures_{0};
    std::atomic<std::uint64_t> key_rotations_{0};
    std::atomic<std::uint64_t> pilot_handovers_{0};
    std::atomic<std::size_t> open_sessions_{0};
    std::atomic<bool> pilot_present_{false};
};

}  // namespace kestrel::server
