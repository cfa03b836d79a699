// TcpLink: RLLC over a QSslSocket, in plain TCP or TLS (Endpoint::tls). Frames input with
// rllc::LineFramer, parses with rllc::parseLine, logs in with rllc::ClientHandshake, then decodes
// TEL and MSG.
//
// TLS (SECURITY.md "Transport"): TLS 1.3; the daemon's self-signed certificate is accepted only
// when its SHA-256 fingerprint equals Endpoint::tls_fingerprint, checked once the TLS handshake is
// done and before any RLLC line is read or the key's MAC is sent. A mismatch, or no pin at all,
// ends the attempt as Failed with a reason that shows the fingerprint the daemon presented, so
// the operator can compare it with the daemon's log line (trust on first use is never silent).
// Plain TCP to a host that is not loopback is allowed but reported once per open() as a
// problem() (anyone on the path can read and inject lines).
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

#include <QByteArray>
#include <QElapsedTimer>
#include <QSslSocket>
#include <QString>
#include <QTimer>

#include <memory>

#include "kestrel/protocol/line_framer.h"
#include "kestrel/station/link/backoff.h"
#include "kestrel/station/link/link.h"

namespace kestrel::station {

struct TcpLinkConfig {
    BackoffConfig backoff;
    std::chrono::milliseconds login_timeout{5000};  // connect + handshake
    std::chrono::milliseconds keepalive{5000};      // PING after this long without sending
};

// A SHA-256 fingerprint as 32 bytes from "AB:CD:...", "abcd..." or "SHA256:..."; empty when it
// is not 64 hex digits (':' and spaces between pairs ignored).
QByteArray parseFingerprint(const QString& text);
// 32 bytes as "AB:CD:..." (the daemon's log format).
QString formatFingerprint(const QByteArray& sha256);
// True for "localhost", 127.0.0.0/8 and ::1 (where plain TCP is not exposed to a network).
bool isLoopbackHost(const QString& host);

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
    void onEncrypted();  // TLS: checks the pinned fingerprint
    void onReadyRead();
    void onDisconnected();
    void onSocketError();
    void handleLine(const std::string& line);
    void handleHandshake(const std::string& line);
    void handleSession(const std::string& line);
    void writeLine(const QString& line);
    // `failed`: the attempt cannot succeed by retrying as is (key refused, certificate not the
    // pinned one): State::Failed, still retried at the backoff's pace.
    void endAttempt(const QString& reason, bool auth_failed, bool failed = false);
    void setStatus(LinkStatus status);
    void handleRole(const rllc::Message& m);

    TcpLinkConfig config_;
    Backoff backoff_;
    Endpoint endpoint_;
    bool open_ = false;            // between open() and close(): keep reconnecting
    bool attempt_active_ = false;  // a socket attempt is in progress and not yet ended
    QSslSocket socket_;
    bool peer_verified_ = false;  // plain TCP, or TLS with the pinned certificate
    QTimer retry_timer_;
    QTimer login_timer_;
    QTimer keepalive_timer_;  // restarted by every line sent
    rllc::LineFramer framer_;
    std::unique_ptr<rllc::ClientHandshake> handshake_;
    LinkStatus status_;
};

}  // namespace kestrel::station
