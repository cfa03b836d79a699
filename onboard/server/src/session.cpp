#include "kestrel/server/session.h"

#include <exception>

#include "kestrel/server/log.h"
#include "kestrel/server/server.h"

namespace kestrel::server {
namespace {

std::chrono::steady_clock::duration seconds(double s) {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(s));
}

std::string describePeer(const boost::asio::ip::tcp::socket& socket) {
    boost::system::error_code ec;
    const auto ep = socket.remote_endpoint(ec);
    if (ec) return "?";
    return ep.address().to_string() + ":" + std::to_string(ep.port());
}

std::string peerAddress(const boost::asio::ip::tcp::socket& socket) {
    boost::system::error_code ec;
    const auto ep = socket.remote_endpoint(ec);
    return ec ? std::string("?") : ep.address().to_string();
}

}  // namespace

Session::Session(std::unique_ptr<Transport> transport, std::uint64_t id, Server& server)
    : transport_(std::move(transport)),
      id_(id),
      server_(server),
      peer_(describePeer(transport_->socket())),
      address_(peerAddress(transport_->socket())),
      timer_(transport_->socket().get_executor()),
      idle_timer_(transport_->socket().get_executor()),
      framer_(rllc::kMaxLineBytes),
      handshake_(server.key(), rllc::makeNonce()),
      queue_(server.config().write_queue_bytes) {
    boost::system::error_code ec;
    auto& socket = transport_->socket();
    socket.set_option(boost::asio::ip::tcp::no_delay(true), ec);  // small lines, low lag
    // A peer that vanished (radio shadow, pulled cable) is eventually noticed by TCP even when
    // no idle timeout is configured.
    socket.set_option(boost::asio::socket_base::keep_alive(true), ec);
}

void Session::start() {
    logInfo("Server", "session " + std::to_string(id_) + " connected from " + peer_ +
                          (transport_->encrypted() ? " (TLS)" : " (plain TCP)"));
    begin(std::nullopt);
}

void Session::refuse(std::string_view reason) {
    begin(std::string(reason));
}

void Session::begin(std::optional<std::string> refusal) {
    auto self = shared_from_this();
    timer_.expires_after(seconds(server_.config().handshake_timeout_s));
    timer_.async_wait([self](const boost::system::error_code& ec) {
        if (ec || self->authenticated_ || self->closing_ || self->closed_) return;
        if (!self->transport_ready_) {
            ++self->server_.tls_failures_;
            logWarning("Server", "session " + std::to_string(self->id_) + " (" + self->peer_ +
                                     ") did not complete the TLS handshake in time; closing");
            self->close("TLS handshake timed out");
            return;
        }
        ++self->server_.auth_failures_;
        self->send(rllc::makeErr(
            rllc::ErrorCode::Auth,
            "no valid AUTH within " +
                rllc::formatNumber(self->server_.config().handshake_timeout_s, 1) + " s; closing"));
        self->closeAfterFlush("handshake timed out");
    });
    transport_->start([self, refusal = std::move(refusal)](const boost::system::error_code& ec) {
        if (self->closed_) return;
        if (ec) {
            ++self->server_.tls_failures_;
            logWarning("Server", "session " + std::to_string(self->id_) + " (" + self->peer_ +
                                     ") failed the TLS handshake: " + ec.message());
            self->close("TLS handshake failed: " + ec.message());
            return;
        }
        self->onTransportReady(refusal);
    });
}

void Session::onTransportReady(const std::optional<std::string>& refusal) {
    transport_ready_ = true;
    if (refusal) {
        send(rllc::makeErr(rllc::ErrorCode::Busy, *refusal));
        closeAfterFlush("refused: " + *refusal);
        return;
    }
    for (const auto& line : handshake_.greeting(server_.config().banner))
        send(line);
    doRead();
}

void Session::doRead() {
    auto self = shared_from_this();
    transport_->readSome(
        boost::asio::buffer(read_buffer_),
        [self](const boost::system::error_code& ec, std::size_t n) {
            if (self->closed_) return;
            if (ec) {
                self->close(ec == boost::asio::error::eof ? "client closed the connection"
                                                          : "read failed: " + ec.message());
                return;
            }
            std::vector<rllc::LineFramer::Event> events;
            self->framer_.feed(std::string_view(self->read_buffer_.data(), n), events);
            for (auto& event : events) {
                if (self->closing_ || self->closed_ || self->rejecting_) break;
                if (event.kind == rllc::LineFramer::Event::Kind::TooLong) {
                    self->onTooLong();
                } else {
                    self->onLine(std::move(event.line));
                }
            }
            if (!self->closing_ && !self->closed_ && !self->rejecting_) self->doRead();
        });
}

void Session::onTooLong() {
    last_input_ = std::chrono::steady_clock::now();
    const std::string text =
        "line longer than " + std::to_string(rllc::kMaxLineBytes) + " bytes dropped";
    if (!authenticated_) {
        failHandshake(text + "; expected AUTH <mac>");
        return;
    }
    send(rllc::makeErr(rllc::ErrorCode::TooLong, text));
}

void Session::onLine(std::string line) {
    if (onboard::LineTap* tap = server_.lineTap())
        tap->line(id_, onboard::LineTap::Direction::In, line);
    last_input_ = std::chrono::steady_clock::now();
    if (!authenticated_) {
        handshakeLine(line);
        return;
    }
    const rllc::ParseResult parsed = rllc::parseLine(line);
    if (!parsed.ok()) {
        send(rllc::makeErr(parsed.error.code, parsed.error.text));
        return;
    }
    ++server_.commands_;
    DispatchResult result;
    try {
        // The pilot seat belongs to the server, not to the vehicle's dispatcher.
        result = parsed.message->verb == "PILOT"
                     ? server_.pilotCommand(*this, *parsed.message)
                     : server_.dispatcher().dispatch(SessionInfo{id_, role()}, *parsed.message);
    } catch (const std::exception& e) {
        logError("Server", "handler for " + parsed.message->verb + " failed: " + e.what());
        result = DispatchResult::reply(rllc::makeErr(
            rllc::ErrorCode::Internal, parsed.message->verb + " failed inside the daemon"));
    }
    for (const auto& reply : result.replies)
        send(reply);
    if (result.close) closeAfterFlush("client sent QUIT");
}

void Session::handshakeLine(const std::string& line) {
    const rllc::ParseResult parsed = rllc::parseLine(line);
    if (!parsed.ok()) {
        failHandshake(parsed.error.text + "; expected AUTH <mac>");
        return;
    }
    const rllc::ServerHandshake::Outcome outcome = handshake_.receive(*parsed.message);
    if (!outcome.authenticated) {
        const rllc::Message reply =
            outcome.reply.value_or(rllc::makeErr(rllc::ErrorCode::Auth, "handshake failed"));
        rejectLogin(reply, reply.args.size() > 1 ? reply.args[1] : std::string("refused"));
        return;
    }
    authenticated_ = true;
    timer_.cancel();
    const rllc::Role role = server_.assignRole(*this);
    logInfo("Server", "session " + std::to_string(id_) + " (" + peer_ + ") authenticated as " +
                          std::string(rllc::toString(role)));
    send(rllc::makeOk(rllc::toString(role)));
    if (server_.config().idle_timeout_s > 0) {
        armIdleTimer(seconds(server_.config().idle_timeout_s));
    }
    for (const auto& entry : server_.messenger().backlog()) {
        send(rllc::toMessage(entry.message));
        log_seen_ = entry.seq;
    }
}

void Session::failHandshake(std::string text) {
    rejectLogin(rllc::makeErr(rllc::ErrorCode::Auth, text), text);
}

void Session::rejectLogin(rllc::Message reply, std::string reason) {
    if (rejecting_ || closing_ || closed_) return;
    rejecting_ = true;  // no further input: one attempt per connection
    const double delay_s = server_.handshakeFailed(*this, reason);
    // Replaces the handshake deadline: the answer comes after the throttle's delay, and the
    // connection keeps its unauthenticated slot until then (that is what bounds the guess rate).
    auto self = shared_from_this();
    timer_.expires_after(seconds(delay_s));
    timer_.async_wait([self, reply = std::move(reply),
                       reason = std::move(reason)](const boost::system::error_code&) {
        if (self->closed_) return;
        self->send(reply);
        self->closeAfterFlush("authentication failed: " + reason);
    });
}

void Session::armIdleTimer(std::chrono::steady_clock::duration after) {
    auto self = shared_from_this();
    idle_timer_.expires_after(after);
    idle_timer_.async_wait([self](const boost::system::error_code& ec) {
        if (ec || self->closing_ || self->closed_) return;
        const double timeout_s = self->server_.config().idle_timeout_s;
        const auto quiet = std::chrono::steady_clock::now() - self->last_input_;
        if (quiet < seconds(timeout_s)) {
            self->armIdleTimer(seconds(timeout_s) - quiet);
            return;
        }
        ++self->server_.idle_closed_;
        const std::string text = "idle for " + rllc::formatNumber(timeout_s, 1) +
                                 " s without a line from the client; closing";
        logWarning("Server",
                   "session " + std::to_string(self->id_) + " (" + self->peer_ + ") " + text);
        self->send(rllc::makeErr(rllc::ErrorCode::Busy, text));
        self->closeAfterFlush("idle timeout");
    });
}

void Session::sendMessage(const rllc::Message& message) {
    if (!authenticated_ || closing_ || closed_) return;
    send(message);
}

rllc::Role Session::role() const {
    return authenticated_ ? server_.roleOf(id_) : rllc::Role::Observer;
}

void Session::deliver(const std::string& line, bool droppable) {
    if (!authenticated_ || closing_ || closed_) return;
    enqueue(line, droppable);
}

void Session::deliverLog(std::uint64_t seq, const std::string& line) {
    if (!authenticated_ || closing_ || closed_ || seq <= log_seen_) return;
    log_seen_ = seq;
    enqueue(line, false);
}

void Session::send(const rllc::Message& message) {
    if (closed_) return;
    std::string bytes;
    try {
        bytes = rllc::formatLine(message);
    } catch (const std::exception& e) {
        logError("Server", "not sending malformed " + message.verb + " line: " + e.what());
        return;
    }
    bytes.push_back('\n');
    enqueue(std::move(bytes), message.verb == "TEL");
}

void Session::enqueue(std::string bytes, bool droppable) {
    if (closed_) return;
    switch (queue_.push(std::move(bytes), droppable)) {
        case WriteQueue::PushResult::Queued:
            break;
        case WriteQueue::PushResult::Dropped: {
            ++server_.tel_dropped_;
            const auto stalled = std::chrono::steady_clock::now() - write_started_;
            if (queue_.writing() && stalled > seconds(server_.config().stall_timeout_s)) {
                logWarning("Server", "session " + std::to_string(id_) + " (" + peer_ +
                                         ") made no write progress for " +
                                         rllc::formatNumber(server_.config().stall_timeout_s, 1) +
                                         " s; closing it");
                server_.slow_closed_ += 1;
                close("client stalled");
                return;
            }
            break;
        }
        case WriteQueue::PushResult::Overflow:
            logWarning("Server", "session " + std::to_string(id_) + " (" + peer_ +
                                     ") is too slow: its " +
                                     std::to_string(queue_.capacity() / 1024) +
                                     " KiB output queue is full; closing it");
            server_.slow_closed_ += 1;
            close("output queue overflow");
            return;
    }
    if (!queue_.writing()) doWrite();
}

void Session::doWrite() {
    if (closed_ || !transport_ready_ || queue_.writing() || !queue_.hasQueued()) return;
    const std::string& batch = queue_.beginWrite();
    write_started_ = std::chrono::steady_clock::now();
    auto self = shared_from_this();
    transport_->write(boost::asio::buffer(batch),
                      [self, written = &batch](const boost::system::error_code& ec, std::size_t) {
                          if (self->closed_) return;
                          if (ec) {
                              self->close("write failed: " + ec.message());
                              return;
                          }
                          self->server_.tel_written_ += self->queue_.inFlightDroppable();
                          if (onboard::LineTap* tap = self->server_.lineTap()) {
                              self->tapWritten(*tap, *written);
                          }
                          self->queue_.endWrite();
                          if (self->queue_.hasQueued()) {
                              self->doWrite();
                          } else if (self->closing_) {
                              self->close(self->close_reason_);
                          }
                      });
}

void Session::tapWritten(onboard::LineTap& tap, const std::string& batch) const {
    // The batch is whole lines, each ending in '\n' (WriteQueue::push's contract).
    std::size_t begin = 0;
    while (begin < batch.size()) {
        std::size_t end = batch.find('\n', begin);
        if (end == std::string::npos) end = batch.size();
        tap.line(id_, onboard::LineTap::Direction::Out,
                 std::string_view(batch).substr(begin, end - begin));
        begin = end + 1;
    }
}

void Session::closeAfterFlush(std::string reason) {
    if (closing_ || closed_) return;
    closing_ = true;
    close_reason_ = std::move(reason);
    if (queue_.idle()) {
        close(close_reason_);
        return;
    }
    // A client that does not read must not keep the session alive: bounded linger.
    auto self = shared_from_this();
    timer_.expires_after(seconds(server_.config().close_linger_s));
    timer_.async_wait([self](const boost::system::error_code& ec) {
        if (!ec) self->close(self->close_reason_ + " (output not flushed)");
    });
}

void Session::close(std::string_view reason) {
    if (closed_) return;
    closed_ = true;
    closing_ = true;
    timer_.cancel();
    idle_timer_.cancel();
    transport_->close();
    logInfo("Server",
            "session " + std::to_string(id_) + " (" + peer_ + ") closed: " + std::string(reason));
    server_.sessionClosed(*this);
}

}  // namespace kestrel::server
