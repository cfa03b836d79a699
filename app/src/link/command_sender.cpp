#include "kestrel/station/link/command_sender.h"

namespace kestrel::station {

QString verbOf(const QString& line) {
    return line.section(QLatin1Char(' '), 0, 0).toUpper();
}

CommandSender::CommandSender(Link& link, QObject* parent) : QObject(parent), link_(link) {
    connect(&link_, &Link::lineSent, this, &CommandSender::onSent);
    connect(&link_, &Link::lineReceived, this, &CommandSender::onReceived);
    connect(&link_, &Link::statusChanged, this, &CommandSender::onStatus);
}

bool CommandSender::send(const QString& line) {
    if (link_.send(line)) return true;
    emit notSent(line, tr("not connected"));
    return false;
}

void CommandSender::onSent(const QString& line) {
    // Handshake lines (AUTH) go out before Connected and are answered by the handshake itself.
    if (link_.status().state != LinkStatus::State::Connected) return;
    pending_.push_back(line);
}

void CommandSender::onReceived(const QString& line) {
    const QString verb = verbOf(line);
    const bool reply = verb == QLatin1String("OK") || verb == QLatin1String("ERR") ||
                       verb == QLatin1String("PONG");
    if (!reply || pending_.empty()) return;
    const QString command = pending_.front();
    pending_.pop_front();
    if (verb == QLatin1String("ERR")) {
        const QString code = line.section(QLatin1Char(' '), 1, 1);
        const QString reason = line.section(QLatin1Char(' '), 2);
        emit refused(command, code, reason);
    } else {
        emit accepted(command, line);
    }
}

void CommandSender::onStatus(const LinkStatus& status) {
    if (status.state == LinkStatus::State::Connected) return;
    while (!pending_.empty()) {
        const QString command = pending_.front();
        pending_.pop_front();
        emit noReply(command);
    }
}

}  // namespace kestrel::station
