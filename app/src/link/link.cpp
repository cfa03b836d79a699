#include "kestrel/station/link/link.h"

namespace kestrel::station {

QString describe(LinkStatus::State state) {
    switch (state) {
        case LinkStatus::State::Disconnected:
            return QObject::tr("Disconnected");
        case LinkStatus::State::Connecting:
            return QObject::tr("Connecting");
        case LinkStatus::State::Authenticating:
            return QObject::tr("Authenticating");
        case LinkStatus::State::Connected:
            return QObject::tr("Connected");
        case LinkStatus::State::Reconnecting:
            return QObject::tr("Reconnecting");
        case LinkStatus::State::Failed:
            return QObject::tr("Failed");
    }
    return {};
}

std::optional<std::string> Link::emitStream(const rllc::Message& m) {
    std::string error;
    if (m.verb == "TEL") {
        if (auto tel = rllc::telemetryFromMessage(m, &error)) emit telemetryReceived(*tel);
    } else if (m.verb == "SCAN") {
        if (auto scan = rllc::scanFromMessage(m, &error)) emit scanReceived(*scan);
    } else if (m.verb == "MAP") {
        if (auto map = rllc::mapFromMessage(m, &error)) emit mapReceived(*map);
    } else if (m.verb == "ROUTE") {
        if (auto route = rllc::routeFromMessage(m, &error)) emit routeReceived(*route);
    } else if (m.verb == "MSG") {
        if (auto msg = rllc::logMessageFromMessage(m, &error)) {
            emit messageReceived(msg->level, QString::fromStdString(msg->source),
                                 QString::fromStdString(msg->text));
        }
    }
    if (error.empty()) return std::nullopt;
    return error;
}

}  // namespace kestrel::station
