#include "kestrel/station/link/tcp_link.h"

#include <QCryptographicHash>
#include <QHostAddress>
#include <QSslCertificate>
#include <QSslConfiguration>

#include "kestrel/protocol/message.h"

namespace kestrel::station {

QByteArray parseFingerprint(const QString& text) {
    QString hex = text.trimmed();
    if (hex.startsWith(QLatin1String("SHA256:"), Qt::CaseInsensitive)) hex = hex.mid(7);
    hex.remove(QLatin1Char(':'));
    hex.remove(QLatin1Char(' '));
    if (hex.size() != 64) return {};
    for (const QChar c : hex) {
        if (!c.isDigit() && !(c.toLower() >= QLatin1Char('a') && c.toLower() <= QLatin1Char('f')))
            return {};
    }
    return QByteArray::fromHex(hex.toLatin1());
}

QString formatFingerprint(const QByteArray& sha256) {
    return QString::fromLatin1(sha256.toHex(':').toUpper());
}

bool isLoopbackHost(const QString& host) {
    if (host.compare(QLatin1String("localhost"), Qt::CaseInsensitive) == 0) return true;
    const QHostAddress address(host);
    return !address.isNull() && address.isLoopback();
}

TcpLink::TcpLink(QObject* parent, TcpLinkConfig config)
    : Link(parent), config_(config), backoff_(config.backoff) {
    retry_timer_.setSingleShot(true);
    login_timer_.setSingleShot(true);
    connect(&retry_timer_, &QTimer::timeout, this, &TcpLink::attempt);
    connect(&login_timer_, &QTimer::timeout, this, [this] {
        endAttempt(tr("no login within %1 ms").arg(config_.login_timeout.count()), false);
    });
    keepalive_timer_.setSingleShot(true);
    connect(&keepalive_timer_, &QTimer::timeout, this, [this] {
        if (status_.state == LinkStatus::State::Connected) writeLine(QStringLiteral("PING"));
    });
    connect(&socket_, &QTcpSocket::connected, this, &TcpLink::onConnected);
    connect(&socket_, &QSslSocket::encrypted, this, &TcpLink::onEncrypted);
    connect(&socket_, &QTcpSocket::readyRead, this, &TcpLink::onReadyRead);
    connect(&socket_, &QTcpSocket::disconnected, this, &TcpLink::onDisconnected);
    connect(&socket_, &QTcpSocket::errorOccurred, this, &TcpLink::onSocketError);
}

TcpLink::~TcpLink() {
    // No signals to a half-destroyed owner.
    socket_.disconnect(this);
    attempt_active_ = false;
    socket_.abort();
}

void TcpLink::open(const Endpoint& endpoint) {
    close();
    endpoint_ = endpoint;
    open_ = true;
    backoff_.reset();
    if (!endpoint_.tls && !isLoopbackHost(endpoint_.host)) {
        emit problem(tr("connecting to %1 in plain text: anyone on the network path can read the "
                        "telemetry and inject commands; use TLS (kestrel-onboard --tls) or a "
                        "tunnel")
                         .arg(endpoint_.host));
    }
    attempt();
}

void TcpLink::close() {
    open_ = false;
    retry_timer_.stop();
    login_timer_.stop();
    keepalive_timer_.stop();
    if (attempt_active_) {
        attempt_active_ = false;
        socket_.abort();
    }
    if (status_.state != LinkStatus::State::Disconnected) setStatus(LinkStatus{});
}

bool TcpLink::send(const QString& line) {
    if (status_.state != LinkStatus::State::Connected) return false;
    writeLine(line);
    return true;
}

void TcpLink::attempt() {
    if (!open_) return;
    socket_.abort();  // before the attempt is active: a stale socket's signals are ignored
    attempt_active_ = true;
    handshake_ = std::make_unique<rllc::ClientHandshake>(endpoint_.key.toStdString());
    framer_.reset();
    LinkStatus s;
    s.state = LinkStatus::State::Connecting;
    s.reason = status_.reason;  // keep the last reason visible while retrying
    setStatus(s);
    login_timer_.start(config_.login_timeout);
    peer_verified_ = !endpoint_.tls;
    if (!endpoint_.tls) {
        socket_.connectToHost(endpoint_.host, endpoint_.port);
        return;
    }
    QSslConfiguration tls = QSslConfiguration::defaultConfiguration();
    tls.setProtocol(QSsl::TlsV1_3OrLater);
    // The daemon's certificate is self-signed: no CA can vouch for it. QueryPeer gets it without
    // judging it; onEncrypted() then accepts exactly the pinned one.
    tls.setPeerVerifyMode(QSslSocket::QueryPeer);
    socket_.setSslConfiguration(tls);
    socket_.connectToHostEncrypted(endpoint_.host, endpoint_.port);
}

void TcpLink::onEncrypted() {
    if (!attempt_active_) return;
    const QByteArray presented = socket_.peerCertificate().digest(QCryptographicHash::Sha256);
    const QByteArray pinned = parseFingerprint(endpoint_.tls_fingerprint);
    if (pinned.isEmpty()) {
        endAttempt(tr("TLS: no certificate fingerprint is pinned for %1; the daemon presented "
                      "%2. Compare it with the daemon's log line \"TLS certificate SHA-256 "
                      "fingerprint\" and pin it to connect")
                       .arg(endpoint_.host, formatFingerprint(presented)),
                   false, true);
        return;
    }
    if (presented != pinned) {
        endAttempt(
            tr("TLS: the certificate of %1 is not the pinned one (presented %2, pinned "
               "%3); the key was not sent. Someone may be intercepting the link; if the "
               "daemon's certificate was replaced, pin the new fingerprint")
                .arg(endpoint_.host, formatFingerprint(presented), formatFingerprint(pinned)),
            false, true);
        return;
    }
    peer_verified_ = true;
    // Lines that arrived with the last handshake record are read now.
    if (socket_.bytesAvailable() > 0) onReadyRead();
}

void TcpLink::onConnected() {
    if (!attempt_active_) return;
    LinkStatus s;
    s.state = LinkStatus::State::Authenticating;
    setStatus(s);
}

void TcpLink::onReadyRead() {
    if (!attempt_active_ || !peer_verified_) return;  // nothing before the pin is checked
    const QByteArray bytes = socket_.readAll();
    std::vector<rllc::LineFramer::Event> events;
    framer_.feed(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                 events);
    for (const auto& event : events) {
        if (!attempt_active_) return;  // a line ended the attempt; the rest is stale
        if (event.kind == rllc::LineFramer::Event::Kind::TooLong) {
            emit problem(tr("a line from the server was longer than %1 bytes and was dropped")
                             .arg(rllc::kMaxLineBytes));
            continue;
        }
        emit lineReceived(
            QString::fromUtf8(event.line.data(), static_cast<qsizetype>(event.line.size())));
        handleLine(event.line);
    }
}

void TcpLink::handleLine(const std::string& line) {
    if (status_.state == LinkStatus::State::Connected) {
        handleSession(line);
    } else {
        handleHandshake(line);
    }
}

void TcpLink::handleHandshake(const std::string& line) {
    const rllc::ParseResult parsed = rllc::parseLine(line);
    if (!parsed.ok()) {
        endAttempt(tr("malformed line from the server during login: %1")
                       .arg(QString::fromStdString(parsed.error.text)),
                   false);
        return;
    }
    const rllc::ClientHandshake::Step step = handshake_->receive(*parsed.message);
    if (step.send) writeLine(QString::fromStdString(rllc::formatLine(*step.send)));
    if (!step.done) return;
    if (handshake_->state() == rllc::ClientHandshake::State::Authenticated && handshake_->role()) {
        login_timer_.stop();
        backoff_.reset();
        LinkStatus s;
        s.state = LinkStatus::State::Connected;
        s.role = handshake_->role();
        setStatus(s);
        emit roleChanged(*s.role);
        return;
    }
    const rllc::Message& m = *parsed.message;
    const bool refused = m.verb == "ERR" && !m.args.empty() && m.args[0] == "auth";
    endAttempt(QString::fromStdString(step.error), refused);
}

void TcpLink::handleSession(const std::string& line) {
    const rllc::ParseResult parsed = rllc::parseLine(line);
    if (!parsed.ok()) {
        emit problem(tr("malformed line from the server: %1")
                         .arg(QString::fromStdString(parsed.error.text)));
        return;
    }
    const rllc::Message& m = *parsed.message;
    if (m.verb == "ROLE") {
        handleRole(m);
    } else if (const auto error = emitStream(m)) {
        emit problem(
            tr("bad %1: %2").arg(QString::fromStdString(m.verb), QString::fromStdString(*error)));
    }
}

// ROLE <role> [session=<id>] [pilot=<id>|none] [requests=<id>,...|none] (RLLC.md §5.7).
void TcpLink::handleRole(const rllc::Message& m) {
    std::optional<rllc::Role> role;
    if (!m.args.empty() && m.args[0] == "pilot") role = rllc::Role::Pilot;
    if (!m.args.empty() && m.args[0] == "observer") role = rllc::Role::Observer;
    if (!role) {
        emit problem(tr("bad ROLE: the first field must be pilot or observer"));
        return;
    }
    PilotSeat seat = status_.seat;
    for (std::size_t i = 1; i < m.args.size(); ++i) {
        const std::string& kv = m.args[i];
        const auto eq = kv.find('=');
        if (eq == std::string::npos) continue;  // unknown forms are ignored, like unknown keys
        const QString key = QString::fromStdString(kv.substr(0, eq));
        const QString value = QString::fromStdString(kv.substr(eq + 1));
        bool ok = false;
        if (key == QLatin1String("session")) {
            const quint64 id = value.toULongLong(&ok);
            if (ok) seat.session = id;
        } else if (key == QLatin1String("pilot")) {
            const quint64 id = value.toULongLong(&ok);
            seat.pilot = ok ? std::optional<quint64>(id) : std::nullopt;
            seat.free = value == QLatin1String("none");
        } else if (key == QLatin1String("requests")) {
            seat.requests.clear();
            if (value != QLatin1String("none"))
                for (const QString& part : value.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
                    const quint64 id = part.toULongLong(&ok);
                    if (ok) seat.requests.append(id);
                }
        }
    }
    if (*role == rllc::Role::Observer) seat.requests.clear();  // only the pilot is asked
    LinkStatus s = status_;
    const bool changed = s.role != role;
    s.role = role;
    s.seat = seat;
    setStatus(s);
    if (changed) emit roleChanged(*role);
}

void TcpLink::writeLine(const QString& line) {
    QByteArray bytes = line.toUtf8();
    bytes.append('\n');
    socket_.write(bytes);
    if (config_.keepalive.count() > 0) keepalive_timer_.start(config_.keepalive);
    emit lineSent(line);
}

void TcpLink::onDisconnected() {
    if (!attempt_active_) return;
    endAttempt(status_.state == LinkStatus::State::Connected
                   ? tr("connection lost")
                   : tr("the server closed the connection during login"),
               false);
}

void TcpLink::onSocketError() {
    if (!attempt_active_) return;
    if (socket_.error() == QAbstractSocket::RemoteHostClosedError) {
        onDisconnected();
        return;
    }
    endAttempt(endpoint_.tls ? tr("TLS: %1").arg(socket_.errorString()) : socket_.errorString(),
               false);
}

void TcpLink::endAttempt(const QString& reason, bool auth_failed, bool failed) {
    if (!attempt_active_) return;
    attempt_active_ = false;
    login_timer_.stop();
    keepalive_timer_.stop();
    socket_.abort();
    if (!open_) {
        setStatus(LinkStatus{});
        return;
    }
    const auto delay = backoff_.next();
    LinkStatus s;
    s.state = auth_failed || failed ? LinkStatus::State::Failed : LinkStatus::State::Reconnecting;
    s.reason = reason;
    s.auth_failed = auth_failed;
    s.retry_in_ms = static_cast<int>(delay.count());
    setStatus(s);
    retry_timer_.start(delay);
}

void TcpLink::setStatus(LinkStatus status) {
    status_ = std::move(status);
    emit statusChanged(status_);
}

}  // namespace kestrel::station
