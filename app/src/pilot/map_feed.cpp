#include "kestrel/station/pilot/map_feed.h"

#include <QRegularExpression>
#include <cmath>
#include <numbers>

#include "kestrel/station/beam_projection.h"
#include "kestrel/station/link/command_sender.h"
#include "kestrel/widgets/map_view.h"

namespace kestrel::station {

std::vector<QPointF> scanToWorld(const rllc::ScanLine& scan) {
    constexpr double kDeg = std::numbers::pi / 180.0;
    // The full 3D rotation matters (a tilted scan reaches less far); only x-y is drawn.
    const BeamProjection project(scan.x, scan.y, scan.z, scan.roll * kDeg, scan.pitch * kDeg,
                                 scan.yaw * kDeg);
    std::vector<QPointF> out;
    out.reserve(scan.ranges.size());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const float r = scan.ranges[i];
        if (!std::isfinite(r)) continue;
        const auto w = project(r, (scan.first + static_cast<double>(i) * scan.step) * kDeg);
        out.emplace_back(w[0], w[1]);
    }
    return out;
}

MapFeed::MapFeed(Link& link, CommandSender& sender, widgets::MapView& map, QObject* parent)
    : QObject(parent), link_(link), sender_(sender), map_(map) {
    connect(&link_, &Link::statusChanged, this, &MapFeed::onStatus);
    connect(&link_, &Link::scanReceived, this, &MapFeed::onScan);
    connect(&link_, &Link::mapReceived, this, &MapFeed::onMap);
    connect(&sender_, &CommandSender::accepted, this, &MapFeed::onAccepted);
}

void MapFeed::onStatus(const LinkStatus& status) {
    if (status.state != LinkStatus::State::Connected) {
        subscribed_ = false;
        syncing_ = false;
        return;
    }
    if (subscribed_) return;
    subscribed_ = true;
    // A (re)connection may be to another daemon run: start the map afresh.
    map_.clearMap();
    map_.setScan({});
    applied_.clear();
    newest_ = 0;
    // A replay holds the lines it holds: nothing to subscribe to or resend, and no gap to fill.
    if (status.replaying()) return;
    sender_.send(QStringLiteral("STREAM scan on"));
    sender_.send(QStringLiteral("STREAM map on"));
    requestSync(0);
}

void MapFeed::requestSync(std::uint64_t from) {
    if (syncing_) return;
    // Set first: a reply may arrive before send() returns (a test double answers at once).
    syncing_ = true;
    if (!sender_.send(QStringLiteral("MAPSYNC %1").arg(from))) syncing_ = false;
}

void MapFeed::onScan(const rllc::ScanLine& scan) {
    map_.setScan(scanToWorld(scan));
}

void MapFeed::onMap(const rllc::MapUpdate& update) {
    const bool gap = update.seq > newest_ && !syncing_ && !applied_.empty();
    const std::uint64_t first_missing = newest_;
    newest_ = std::max(newest_, update.seq + 1);
    if (!applied_.insert(update.seq).second) return;  // a resend we already drew
    std::vector<widgets::MapPoint> points;
    points.reserve(update.points.size());
    for (const auto& p : update.points)
        points.push_back({p[0], p[1], p[2]});
    map_.addMapPoints(std::move(points));
    if (gap && !link_.status().replaying()) requestSync(first_missing);
}

void MapFeed::onAccepted(const QString& command, const QString& reply) {
    if (verbOf(command) != QLatin1String("MAPSYNC")) return;
    syncing_ = false;
    static const QRegularExpression re(QStringLiteral("^OK MAPSYNC (\\d+) next=(\\d+)"));
    const auto m = re.match(reply);
    if (!m.hasMatch()) return;
    const std::uint64_t resent = m.captured(1).toULongLong();
    const std::uint64_t next = m.captured(2).toULongLong();
    // More stored lines than one page: ask for the next. An empty page means the daemon holds
    // nothing more (its store is bounded), so stop rather than ask again.
    if (resent > 0 && next < newest_) requestSync(next);
}

}  // namespace kestrel::station
