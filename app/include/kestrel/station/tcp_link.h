// TcpLink: RLLC over a QTcpSocket. Frames input with rllc::LineFramer, parses with
// rllc::parseLine, logs in with rllc::ClientHandshake, then decodes TEL and MSG.
//
// Reconnects automatically until close(): after a refused connection, a lost connection or a
// failed login it waits Backoff::next() (0.5 s doubling to 8 s) and tries again; a successful
// login resets the backoff. A refused key is reported as Failed (auth_failed, with the server's
// reason) and retried only at the backoff's pace, never in a tight loop. An attempt that neither
// connects nor logs in within `login_timeout` is aborted and counts as a failure.
// Keep-alive (RLLC.md §6): when nothing has been sent for `keepalive`, a PING is sent, so a
// server with an idle timeout never closes a quiet station. ROLE pushes update status().role and
// status().seat and emit statusChanged() and roleChanged().
// GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QTcpSocket>
#include <QTimer>

#include <memory>

#include "kestrel/protocol/line_framer.h"
#include "kestrel/station/backoff.h"
#include "kestrel/station/link.h"

namespace kestrel::station {

struct TcpLinkConfig {
    BackoffConfig backoff;
    std::chrono::milliseconds login_timeout{5000};  // connect + handshake
    std::chrono::milliseconds keepalive{5000};      // PING after this long without sending
};

class TcpLink : public Link {
    Q_OBJECT
  public:
    explicit TcpLink(QObject* parent = nullptr, TcpLinkConfig config = {});
    ~TcpLink() override;

    void open(const Endpoint& endpoint) override;
    void close() override;
    bool send(const QString& line) override;
    LinkStatus status() const override { return status_; }

  private:
    void attempt();
    void onConnected();
    void onReadyRead();
    void onDisconnected();
    void onSocketError();
    void handleLine(const std::string& line);
    void handleHandshake(const std::string& line);
    void handleSession(const std::string& line);
    void writeLine(const QString& line);
    void endAttempt(const QString& reason, bool auth_failed);
    void setStatus(LinkStatus status);
    void handleRole(const rllc::Message& m);

    TcpLinkConfig config_;
    Backoff backoff_;
    Endpoint endpoint_;
    bool open_ = false;            // between open() and close(): keep reconnecting
    bool attempt_active_ = false;  // a socket attempt is in progress and not yet ended
    QTcpSocket socket_;
    QTimer retry_timer_;
    QTimer login_timer_;
    QTimer keepalive_timer_;  // restarted by every line sent
    rllc::LineFramer framer_;
    std::unique_ptr<rllc::ClientHandshake> handshake_;
    LinkStatus status_;
};

}  // namespace kestrel::station
