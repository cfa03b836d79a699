// RecordingLink: a Link test double (ARCHITECTURE.md: TCP, replay, test double). It records every
// line sent, with the time since construction, answers each with what `responder` returns (none
// when it returns an empty string), and lets a test inject server lines. The map feed's STREAM
// and MAPSYNC lines are answered as by a daemon with an empty map and listed apart. setConnected()
// drives the status like a real link would (Connected as pilot, or the given role / Disconnected).
// injectStream() delivers a server line as TcpLink does: lineReceived, then the stream decoder
// (Link::emitStream: TEL, SCAN, MAP, MSG, ROUTE).
#pragma once

#include <QElapsedTimer>
#include <QStringList>

#include <functional>
#include <vector>

#include "kestrel/protocol/message.h"
#include "kestrel/station/link/link.h"

class RecordingLink : public kestrel::station::Link {
  public:
    RecordingLink() { clock_.start(); }

    void open(const kestrel::station::Endpoint&) override { setConnected(true); }
    void close() override { setConnected(false); }
    bool send(const QString& line) override {
        if (status_.state != kestrel::station::LinkStatus::State::Connected) return false;
        const QString verb = line.section(QLatin1Char(' '), 0, 0).toUpper();
        if (verb == QLatin1String("STREAM") || verb == QLatin1String("MAPSYNC")) {
            // The map feed's housekeeping: answered like a daemon with an empty map, and kept
            // out of `sent` so tests see only what the operator's actions sent.
            housekeeping.append(line);
            emit lineSent(line);
            emit lineReceived(verb == QLatin1String("STREAM")
                                  ? QStringLiteral("OK STREAM ") + line.section(' ', 1)
                                  : QStringLiteral("OK MAPSYNC 0 next=0"));
            return true;
        }
        sent.append(line);
        sent_ms.push_back(clock_.elapsed());
        emit lineSent(line);
        if (responder) {
            const QString reply = responder(line);
            if (!reply.isEmpty()) emit lineReceived(reply);
        }
        return true;
    }
    kestrel::station::LinkStatus status() const override { return status_; }

    void setConnected(bool connected, kestrel::rllc::Role role = kestrel::rllc::Role::Pilot) {
        status_ = {};
        if (connected) {
            status_.state = kestrel::station::LinkStatus::State::Connected;
            status_.role = role;
        }
        emit statusChanged(status_);
    }
    void inject(const QString& line) { emit lineReceived(line); }
    void injectStream(const QString& line) {
        emit lineReceived(line);
        const auto parsed = kestrel::rllc::parseLine(line.toStdString());
        if (parsed.ok()) emitStream(*parsed.message);
    }

    // Lines sent whose verb is `verb` (e.g. "VEL").
    QStringList sentVerb(const QString& verb) const {
        QStringList out;
        for (const QString& l : sent)
            if (l.section(QLatin1Char(' '), 0, 0) == verb) out << l;
        return out;
    }

    QStringList sent;
    QStringList housekeeping;  // STREAM / MAPSYNC lines (see send())
    std::vector<qint64> sent_ms;
    std::function<QString(const QString&)> responder;

  private:
    QElapsedTimer clock_;
    kestrel::station::LinkStatus status_;
};
