// A small in-process RLLC server for the station's tests (a test double, not a daemon): listens on
// 127.0.0.1 (ephemeral port), runs rllc::ServerHandshake per connection, answers OK pilot to the
// first authenticated client and OK observer to later ones, then sends one MSG and one TEL line,
// answers PING with PONG, and records what authenticated clients send. pushAll() sends a line to
// every client; dropAll() cuts every connection (a "server drop").
#pragma once

#include <QTcpServer>
#include <QTcpSocket>

#include <memory>
#include <vector>

#include "kestrel/protocol/handshake.h"
#include "kestrel/protocol/line_framer.h"
#include "kestrel/protocol/message.h"

class RllcTestServer {
  public:
    explicit RllcTestServer(std::string key) : key_(std::move(key)) {
        QObject::connect(&server_, &QTcpServer::newConnection, [this] { accept(); });
        server_.listen(QHostAddress::LocalHost, 0);
    }

    quint16 port() const { return server_.serverPort(); }
    int connections() const { return connections_; }
    int logins() const { return logins_; }

    // Lines received from authenticated clients (all sessions, in arrival order).
    const std::vector<std::string>& received() const { return received_; }
    // Sends `line` to every authenticated session.
    void pushAll(const std::string& line) {
        for (auto& s : sessions_)
            if (s->handshake.state() == kestrel::rllc::ServerHandshake::State::Authenticated)
                s->socket->write(QByteArray::fromStdString(line + "\n"));
    }

    void dropAll() {
        for (auto& s : sessions_)
            s->socket->abort();
        sessions_.clear();
    }

  private:
    struct Session {
        QTcpSocket* socket;
        kestrel::rllc::ServerHandshake handshake;
        kestrel::rllc::LineFramer framer;
    };

    static void send(QTcpSocket* socket, const kestrel::rllc::Message& m) {
        socket->write(QByteArray::fromStdString(kestrel::rllc::formatLine(m) + "\n"));
    }

    void accept() {
        while (QTcpSocket* socket = server_.nextPendingConnection()) {
            ++connections_;
            auto session = std::make_shared<Session>(
                Session{socket, kestrel::rllc::ServerHandshake(key_, kestrel::rllc::makeNonce()),
                        kestrel::rllc::LineFramer(kestrel::rllc::kMaxLineBytes)});
            sessions_.push_back(session);
            for (const auto& m : session->handshake.greeting("kestrel test server"))
                send(socket, m);
            QObject::connect(socket, &QTcpSocket::readyRead, socket,
                             [this, session] { read(*session); });
            QObject::connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
        }
    }

    void read(Session& s) {
        const QByteArray bytes = s.socket->readAll();
        std::vector<kestrel::rllc::LineFramer::Event> events;
        s.framer.feed(bytes.toStdString(), events);
        for (const auto& e : events) {
            const auto parsed = kestrel::rllc::parseLine(e.line);
            if (!parsed.ok()) continue;
            if (s.handshake.state() != kestrel::rllc::ServerHandshake::State::Authenticated) {
                const auto outcome = s.handshake.receive(*parsed.message);
                if (outcome.reply) send(s.socket, *outcome.reply);
                if (outcome.close) {
                    s.socket->disconnectFromHost();
                    return;
                }
                if (outcome.authenticated) {
                    send(s.socket, kestrel::rllc::makeOk(logins_++ == 0 ? "pilot" : "observer"));
                    send(
                        s.socket,
                        kestrel::rllc::parseLine("MSG info Server Server Started").message.value());
                    send(s.socket, kestrel::rllc::parseLine(
                                       "TEL t=1.5 x=1 y=2 z=3 roll=0 pitch=0 yaw=90 tx=1 ty=2 tz=3 "
                                       "mode=landed battery=99")
                                       .message.value());
                }
            } else if (received_.push_back(e.line); parsed.message->verb == "PING") {
                kestrel::rllc::Message pong{"PONG", parsed.message->args};
                send(s.socket, pong);
            }
        }
    }

    std::string key_;
    QTcpServer server_;
    std::vector<std::shared_ptr<Session>> sessions_;
    int connections_ = 0;
    int logins_ = 0;
    std::vector<std::string> received_;
};
