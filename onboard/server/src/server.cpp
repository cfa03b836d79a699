#include "kestrel/server/server.h"

#include <boost/asio/post.hpp>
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
      acceptor_(io) {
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
            auto session = std::make_shared<Session>(std::move(socket), id, *this);
            const bool full = sessions_.size() >= config_.max_sessions;
            sessions_.emplace(id, session);
            open_sessions_ = sessions_.size();
            if (full) {
                session->refuse("the daemon already serves " +
                                std::to_string(config_.max_sessions) + " clients");
            } else {
                session->start();
            }
        }
        doAccept();
    });
}

rllc::Role Server::assignRole(Session& session) {
    ++authenticated_;
    if (!pilot_) {
        pilot_ = session.id();
        pilot_present_ = true;
        return rllc::Role::Pilot;
    }
    return rllc::Role::Observer;
}

void Server::sessionClosed(Session& session) {
    if (pilot_ && *pilot_ == session.id()) {
        pilot_.reset();
        pilot_present_ = false;
        logInfo("Server", "the pilot left; the next client to authenticate becomes pilot");
    }
    sessions_.erase(session.id());
    open_sessions_ = sessions_.size();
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
    s.open_sessions = open_sessions_;
    s.pilot_present = pilot_present_;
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
    return kv;
}

}  // namespace kestrel::server
