// RecordingLink: a Link test double (ARCHITECTURE.md: TCP, replay, test double). It records every
// line sent, with the time since construction, answers each with what `responder` returns (none
// when it returns an empty string), and lets a test inject server lines. setConnected() drives the
// status like a real link would (Connected as pilot / Disconnected).
#pragma once

#include <QElapsedTimer>
#include <QStringList>

#include <functional>
#include <vector>

#include "kestrel/station/link.h"

class RecordingLink : public kestrel::station::Link {
  public:
    RecordingLink() { clock_.start(); }

    void open(const kestrel::station::Endpoint&) override { setConnected(true); }
    void close() override { setConnected(false); }
    bool send(const QString& line) override {
        if (status_.state != kestrel::station::LinkStatus::State::Connected) return false;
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

    void setConnected(bool connected) {
        status_ = {};
        if (connected) {
            status_.state = kestrel::station::LinkStatus::State::Connected;
            status_.role = kestrel::rllc::Role::Pilot;
        }
        emit statusChanged(status_);
    }
    void inject(const QString& line) { emit lineReceived(line); }

    // Lines sent whose verb is `verb` (e.g. "VEL").
    QStringList sentVerb(const QString& verb) const {
        QStringList out;
        for (const QString& l : sent)
            if (l.section(QLatin1Char(' '), 0, 0) == verb) out << l;
        return out;
    }

    QStringList sent;
    std::vector<qint64> sent_ms;
    std::function<QString(const QString&)> responder;

  private:
    QElapsedTimer clock_;
    kestrel::station::LinkStatus status_;
};
