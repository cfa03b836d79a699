// Link: the station's one connection to a vehicle, behind an interface so that the GUI runs the
// same code against TCP (TcpLink), a replay, or a test double. A Link moves RLLC lines and reports
// what they mean: telemetry, messenger entries, its state and the session's role.
// GUI thread only (signals are emitted from the Qt event loop).
#pragma once

#include <QDateTime>
#include <QList>
#include <QMetaType>
#include <QObject>
#include <QString>

#include <optional>
#include <string>

#include "kestrel/protocol/handshake.h"
#include "kestrel/protocol/route_line.h"
#include "kestrel/protocol/stream_codec.h"
#include "kestrel/protocol/telemetry.h"

namespace kestrel::station {

struct Endpoint {
    QString host;
    quint16 port = 0;
    QString key;  // the shared RLLC key (content of the key file)
    // RLLC over TLS (SECURITY.md "Transport"): the daemon is authenticated by its certificate's
    // SHA-256 fingerprint, pinned here (hex, ':' optional); the key is sent only after it matched.
    bool tls = false;
    QString tls_fingerprint{};
};

// The pilot seat as the server last described it (RLLC.md §4.1, §5.7: ROLE pushes). Unknown
// fields stay unset: after `OK observer` the station does not know who holds the seat until a
// ROLE line says so.
struct PilotSeat {
    std::optional<quint64> session;  // this session's id
    std::optional<quint64> pilot;    // the pilot's session id; unset = none or unknown
    bool free = false;               // ROLE said pilot=none
    QList<quint64> requests;         // sessions asking for the seat (sent to the pilot only)
};

struct LinkStatus {
    enum class State { Disconnected, Connecting, Authenticating, Connected, Reconnecting, Failed };
    State state = State::Disconnected;
    std::optional<rllc::Role> role;  // set while Connected
    QString reason;                  // why the last attempt ended (Reconnecting, Failed)
    int retry_in_ms = -1;            // >= 0: next attempt scheduled in this many ms
    bool auth_failed = false;        // the server refused our key (Failed)
    PilotSeat seat;                  // while Connected, from ROLE pushes
    // Non-empty on a replay (ReplayLink, in every state once a log is loaded): what is replayed,
    // the log's file name. A replay reaches no vehicle: while it is set the station attempts no
    // line at all (no command, no STREAM/MAPSYNC/STATUS of its own) and offers no control.
    QString replay;

    bool replaying() const { return !replay.isEmpty(); }
    // Connected to a vehicle that can be sent lines: Connected and not a replay.
    bool live() const { return state == State::Connected && !replaying(); }
};

class Link : public QObject {
    Q_OBJECT
  public:
    using QObject::QObject;
    ~Link() override = default;

    virtual void open(const Endpoint& endpoint) = 0;  // connects, and reconnects until close()
    virtual void close() = 0;
    // Sends one line verbatim (no terminator). False, with nothing sent, unless Connected.
    virtual bool send(const QString& line) = 0;
    virtual LinkStatus status() const = 0;
    // When the line being delivered now (lineReceived and the signals it decodes into) was
    // received: now, for a live link; a replay gives the time it was recorded (replay_link.h).
    virtual QDateTime lineTime() const { return QDateTime::currentDateTime(); }

  protected:
    // Decodes a stream line of an authenticated session (TEL, SCAN, MAP, MSG, ROUTE) and emits its
    // signal. Returns the decoder's error for a stream verb that does not decode (nothing emitted);
    // nullopt when it was emitted or `m` is no stream verb. One decoder for every Link, so a live
    // session and a replayed log mean the same thing.
    std::optional<std::string> emitStream(const rllc::Message& m);

  signals:
    void lineReceived(const QString& line);  // every line from the server, handshake included
    void lineSent(const QString& line);      // every line we sent, AUTH included
    void statusChanged(const kestrel::station::LinkStatus& status);
    void roleChanged(kestrel::rllc::Role role);
    void telemetryReceived(const kestrel::rllc::Telemetry& telemetry);
    void messageReceived(kestrel::rllc::Level level, const QString& source, const QString& text);
    void scanReceived(const kestrel::rllc::ScanLine& scan);    // STREAM scan on (RLLC.md §5.6)
    void mapReceived(const kestrel::rllc::MapUpdate& update);  // STREAM map on, MAPSYNC
    // A route and its state (RLLC.md §5.2.1): PLAN's answer, and on the map stream; the same
    // route may come twice (key by id).
    void routeReceived(const kestrel::rllc::RouteLine& route);
    // Something about the link the operator should know (a malformed line, a dropped long line).
    void problem(const QString& text);
};

QString describe(LinkStatus::State state);

}  // namespace kestrel::station

Q_DECLARE_METATYPE(kestrel::station::LinkStatus)
Q_DECLARE_METATYPE(kestrel::rllc::Telemetry)
Q_DECLARE_METATYPE(kestrel::rllc::ScanLine)
Q_DECLARE_METATYPE(kestrel::rllc::MapUpdate)
Q_DECLARE_METATYPE(kestrel::rllc::RouteLine)
