#include "kestrel/server/server.h"

#include <algorithm>
#include <boost/asio/post.hpp>
#include <chrono>
#include <exception>
#include <vector>

#include "kestrel/server/log.h"
#include "kestrel/server/session.h"

namespace kestrel::server {

namespace asio = boost::asio;
using asio::ip::tcp;

Server::Server(asio::io_context& io, ServerConfig config, std::string key,
               const CommandDispatcher& dispatcher, Messenger& messenger)
    : io_(io),
      config_(std::move(config)),
      key_(std::move(key)),
      dispatcher_(dispatcher),
      messenger_(messenger),
      acceptor_(io),
      seat_(config_.first_login_pilots),
      throttle_(config_.auth_throttle) {
    messenger_.setSink([this](const Messenger::Entry& entry) { deliverLog(entry); });
}

Server::~Server() {
    messenger_.setSink(nullptr);
}

tcp::endpoint Server::listen(const tcp::endpoint& endpoint) {
    acceptor_.open(endpoint.protocol());
    acceptor_.set_option(tcp::acceptor::reuse_address(true));
    acceptor_.bind(endpoint);
    acceptor_.listen(asio::socket_base::max_listen_connections);
    listening_ = true;
    doAccept();
    return acceptor_.local_endpoint();
}

void Server::doAccept() {
    acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
        if (stopping_ || !acceptor_.is_open()) return;
        if (ec) {
            // Transient (e.g. out of descriptors): log and keep accepting.
            logWarning("Server", "accept failed: " + ec.message());
        } else {
            ++connections_;
            const std::uint64_t id = next_id_++;
            auto transport = tls_ ? makeTlsTransport(std::move(socket), tls_)
                                  : makePlainTransport(std::move(socket));
            auto session = std::make_shared<Session>(std::move(transport), id, *this);
            // Limits, counted before this session joins: total, then those still in the handshake
            // (in total and from this address) — a flood of half-open logins cannot lock out
            // the station or grow memory.
            std::size_t unauthenticated = 0;
            std::size_t from_peer = 0;
            for (const auto& [other_id, other] : sessions_) {
                if (other->authenticated()) continue;
                ++unauthenticated;
                if (other->address() == session->address()) ++from_peer;
            }
            std::string refusal;
            if (sessions_.size() >= config_.max_sessions) {
                refusal = "the daemon already serves " + std::to_string(config_.max_sessions) +
                          " clients";
            } else if (unauthenticated >= config_.max_unauthenticated) {
                refusal = std::to_string(unauthenticated) +
                          " connections are still logging in; try again later";
            } else if (from_peer >= config_.max_unauthenticated_per_peer) {
                refusal = std::to_string(from_peer) + " connections from " + session->address() +
                          " are still logging in; try again later";
            }
            sessions_.emplace(id, session);
            open_sessions_ = sessions_.size();
            if (!refusal.empty()) {
                ++refused_;
                logWarning("Server", "refused " + describe(id) + ": " + refusal);
                session->refuse(refusal);
            } else {
                session->start();
            }
        }
        doAccept();
    });
}

rllc::Role Server::assignRole(Session& session) {
    ++authenticated_;
    throttle_.recordSuccess(session.address());
    PilotSeat::Outcome outcome;
    const rllc::Role role = seat_.login(session.id(), &outcome);
    applySeatOutcome(outcome);
    return role;
}

void Server::sessionClosed(Session& session) {
    const bool authenticated = session.authenticated();
    sessions_.erase(session.id());
    open_sessions_ = sessions_.size();
    if (authenticated) applySeatOutcome(seat_.leave(session.id()));
}

double Server::handshakeFailed(Session& session, const std::string& reason) {
    ++auth_failures_;
    const auto now =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    const AuthThrottle::Failure failure = throttle_.recordFailure(session.address(), now);
    const std::string text = "failed login from " + session.peer() + " (" + reason + "), " +
                             std::to_string(failure.in_a_row) + " in a row from " +
                             session.address() + "; answering after " +
                             rllc::formatNumber(failure.delay_s, 1) + " s";
    logWarning("Server", describe(session.id()) + ": " + text);
    // Operators hear of the first failure of a run and of every power of two after it: a brute
    // force shows up without flooding the message log.
    const std::uint64_t k = failure.in_a_row;
    if ((k & (k - 1)) == 0) messenger_.warning("Server", text);
    return failure.delay_s;
}

std::string Server::describe(std::uint64_t session) const {
    const auto it = sessions_.find(session);
    return "session " + std::to_string(session) +
           (it != sessions_.end() ? " (" + it->second->peer() + ")" : std::string());
}

DispatchResult Server::pilotCommand(Session& session, const rllc::Message& message) {
    const PilotSeat::Outcome outcome = seat_.command(session.id(), message);
    DispatchResult result;
    if (outcome.error) {
        result.replies.push_back(*outcome.error);
        return result;
    }
    // The sender's own ROLE comes before its OK (RLLC.md §5.7); everyone else's is pushed.
    for (const auto id : outcome.role_changed) {
        if (id == session.id()) result.replies.push_back(seat_.roleLine(id));
    }
    result.replies.push_back(rllc::makeOk("PILOT", {message.args.at(0)}));
    PilotSeat::Outcome others = outcome;
    std::erase(others.role_changed, session.id());
    applySeatOutcome(others);
    return result;
}

void Server::applySeatOutcome(const PilotSeat::Outcome& outcome) {
    pilot_present_ = seat_.pilot().has_value();
    pilot_handovers_ = seat_.handovers();
    const auto push = [this](std::uint64_t id) {
        const auto it = sessions_.find(id);
        if (it != sessions_.end()) it->second->sendMessage(seat_.roleLine(id));
    };
    for (const auto id : outcome.role_changed)
        push(id);
    const bool pilot_told =
        seat_.pilot() && std::find(outcome.role_changed.begin(), outcome.role_changed.end(),
                                   *seat_.pilot()) != outcome.role_changed.end();
    if (outcome.requests_changed && seat_.pilot() && !pilot_told) push(*seat_.pilot());

    const std::string actor = describe(outcome.actor);
    const std::string other = outcome.other ? describe(*outcome.other) : std::string("nobody");
    switch (outcome.event) {
        case PilotSeat::Event::None:
        case PilotSeat::Event::FirstPilot:  // the login's own log line says it
            break;
        case PilotSeat::Event::Claimed:
            messenger_.info("Server", actor + " claimed the free pilot seat and is now the pilot");
            break;
        case PilotSeat::Event::Requested:
            messenger_.info("Server", actor + " requests the pilot seat; the pilot (" + other +
                                          ") hands it over with PILOT grant " +
                                          std::to_string(outcome.actor));
            break;
        case PilotSeat::Event::Granted:
            messenger_.info("Server", other + " is now the pilot (granted by " + actor + ")");
            break;
        case PilotSeat::Event::Released:
            messenger_.warning("Server", "the pilot (" + actor +
                                             ") released the pilot seat; the vehicle has no "
                                             "pilot until a client sends PILOT claim");
            break;
        case PilotSeat::Event::PilotLeft:
            // `actor` is already gone from sessions_: name it by id.
            messenger_.warning("Server", "the pilot (session " + std::to_string(outcome.actor) +
                                             ") disconnected; the vehicle has no pilot until a "
                                             "client sends PILOT claim");
            break;
        case PilotSeat::Event::RequestWithdrawn:
            break;
    }
}

void Server::broadcast(const rllc::Message& message) {
    deliverToAll(message, std::nullopt, message.verb == "TEL");
}

void Server::broadcastStream(const std::string& stream, const rllc::Message& message) {
    deliverToAll(message, stream, true);
}

void Server::deliverToAll(const rllc::Message& message, std::optional<std::string> stream,
                          bool droppable) {
    std::string line;
    try {
        line = rllc::formatLine(message);
    } catch (const std::exception& e) {
        logError("Server", "not broadcasting malformed " + message.verb + " line: " + e.what());
        return;
    }
    line.push_back('\n');
    asio::post(io_, [this, stream = std::move(stream), line = std::move(line), droppable] {
        // Copy the targets first: delivering may close a session, which erases it.
        std::vector<std::shared_ptr<Session>> targets;
        targets.reserve(sessions_.size());
        for (const auto& [id, s] : sessions_) {
            if (!stream || s->subscribed(*stream)) targets.push_back(s);
        }
        for (const auto& s : targets)
            s->deliver(line, droppable);
    });
}

bool Server::setStream(std::uint64_t session_id, const std::string& stream, bool on) {
    const auto it = sessions_.find(session_id);
    if (it == sessions_.end()) return false;
    it->second->setStream(stream, on);
    return true;
}

void Server::deliverLog(const Messenger::Entry& entry) {
    std::string line;
    try {
        line = rllc::formatLine(rllc::toMessage(entry.message));
    } catch (const std::exception& e) {
        logError("Server", std::string("not sending malformed MSG line: ") + e.what());
        return;
    }
    line.push_back('\n');
    asio::post(io_, [this, seq = entry.seq, line = std::move(line)] {
        std::vector<std::shared_ptr<Session>> targets;
        targets.reserve(sessions_.size());
        for (const auto& [id, s] : sessions_)
            targets.push_back(s);
        for (const auto& s : targets)
            s->deliverLog(seq, line);
    });
}

void Server::rotateKey(std::string key, std::string origin) {
    if (key.empty()) {
        logError("Server", "refusing to rotate to an empty RLLC key (" + origin + ")");
        return;
    }
    asio::post(io_, [this, key = std::move(key), origin = std::move(origin)]() mutable {
        const bool same = key == key_;
        key_ = std::move(key);
        ++key_rotations_;
        std::size_t logged_in = 0;
        for (const auto& [id, s] : sessions_)
            if (s->authenticated()) ++logged_in;
        const std::string text =
            std::string(same ? "RLLC key re-read, unchanged" : "RLLC key rotated") + " (" + origin +
            "): new logins must use the " + (same ? "same" : "new") + " key; the " +
            std::to_string(logged_in) + " session(s) logged in stay connected";
        logInfo("Server", text);
        messenger_.warning("Server", text);
    });
}

void Server::stop() {
    asio::post(io_, [this] {
        stopping_ = true;
        listening_ = false;
        boost::system::error_code ec;
        acceptor_.close(ec);
        std::vector<std::shared_ptr<Session>> targets;
        for (const auto& [id, s] : sessions_)
            targets.push_back(s);
        for (const auto& s : targets)
            s->closeAfterFlush("the daemon is shutting down");
    });
}

ServerStats Server::stats() const {
    ServerStats s;
    s.connections = connections_;
    s.authenticated = authenticated_;
    s.auth_failures = auth_failures_;
    s.commands = commands_;
    s.tel_written = tel_written_;
    s.tel_dropped = tel_dropped_;
    s.slow_closed = slow_closed_;
    s.refused = refused_;
    s.idle_closed = idle_closed_;
    s.tls_failures = tls_failures_;
    s.key_rotations = key_rotations_;
    s.open_sessions = open_sessions_;
    s.pilot_present = pilot_present_;
    s.pilot_handovers = pilot_handovers_;
    return s;
}

rllc::KeyValues Server::statusReport() const {
    const ServerStats s = stats();
    rllc::KeyValues kv;
    kv.set("state", listening_ ? "ok" : "off");
    kv.set("rate_hz", "0");  // event-driven: no loop of its own
    kv.set("clients", std::to_string(s.open_sessions));
    kv.set("pilot", s.pilot_present ? "yes" : "no");
    kv.set("served", std::to_string(s.authenticated));
    kv.set("auth_failures", std::to_string(s.auth_failures));
    kv.set("commands", std::to_string(s.commands));
    kv.set("tel_dropped", std::to_string(s.tel_dropped));
    kv.set("slow_closed", std::to_string(s.slow_closed));
    kv.set("refused", std::to_string(s.refused));
    kv.set("idle_closed", std::to_string(s.idle_closed));
    kv.set("transport", tls_ ? "tls" : "plain");
    kv.set("tls_failures", std::to_string(s.tls_failures));
    kv.set("key_rotations", std::to_string(s.key_rotations));
    return kv;
}

}  // namespace kestrel::server
