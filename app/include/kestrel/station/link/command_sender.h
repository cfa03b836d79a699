// CommandSender: sends the operator's commands over the Link and pairs each with its reply.
// RLLC answers every command with exactly one line, in order (RLLC.md §4): `OK <verb> ...`,
// `ERR <code> <text>` or, for PING, `PONG`. So every line the link sends while Connected —
// whether from a button, the gamepad or the console — is queued, and each reply pops the oldest.
// refused() carries the server's code and reason (e.g. `unsupported`, "TAKEOFF is not
// implemented by this server"); the station never treats a command as done before its OK.
// A lost connection drops the queue (those commands got no answer: noReply()).
// GUI thread only.
#pragma once

#include <QObject>
#include <QString>

#include <deque>

#include "kestrel/station/link/link.h"

namespace kestrel::station {

class CommandSender : public QObject {
    Q_OBJECT
  public:
    explicit CommandSender(Link& link, QObject* parent = nullptr);

    // Sends `line` verbatim. False (and notSent) when the link is not connected.
    bool send(const QString& line);
    int pending() const { return static_cast<int>(pending_.size()); }

  signals:
    void accepted(const QString& command, const QString& reply);
    void refused(const QString& command, const QString& code, const QString& reason);
    void notSent(const QString& command, const QString& reason);
    void noReply(const QString& command);  // the connection ended before the answer

  private:
    void onSent(const QString& line);
    void onReceived(const QString& line);
    void onStatus(const LinkStatus& status);

    Link& link_;
    std::deque<QString> pending_;
};

// The verb of a command line, upper case ("goto 1 2 3" → "GOTO").
QString verbOf(const QString& line);

}  // namespace kestrel::station
