#include "kestrel/station/inspector_feed.h"

#include <cmath>
#include <numbers>

#include "kestrel/protocol/telemetry.h"
#include "kestrel/station/beam_projection.h"

namespace kestrel::station {

std::vector<widgets::CloudPoint> scanToWorld3d(const rllc::ScanLine& scan) {
    constexpr double kDeg = std::numbers::pi / 180.0;
    const BeamProjection project(scan.x, scan.y, scan.z, scan.roll * kDeg, scan.pitch * kDeg,
                                 scan.yaw * kDeg);
    std::vector<widgets::CloudPoint> out;
    out.reserve(scan.ranges.size());
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const float r = scan.ranges[i];
        if (!std::isfinite(r)) continue;
        const auto w = project(r, (scan.first + static_cast<double>(i) * scan.step) * kDeg);
        out.push_back(
            {static_cast<float>(w[0]), static_cast<float>(w[1]), static_cast<float>(w[2])});
    }
    return out;
}

InspectorFeed::InspectorFeed(Link& link, widgets::CloudView& view, QObject* parent)
    : QObject(parent), link_(link), view_(view) {
    connect(&link_, &Link::statusChanged, this, &InspectorFeed::onStatus);
    connect(&link_, &Link::mapReceived, this, &InspectorFeed::onMap);
    connect(&link_, &Link::scanReceived, this,
            [this](const rllc::ScanLine& scan) { view_.setScan(scanToWorld3d(scan)); });
    connect(&link_, &Link::telemetryReceived, this, [this](const rllc::Telemetry& tel) {
        view_.setVehicle(Eigen::Vector3d(tel.x, tel.y, tel.z), tel.yaw * std::numbers::pi / 180);
    });
}

void InspectorFeed::onStatus(const LinkStatus& status) {
    const bool connected = status.state == LinkStatus::State::Connected;
    if (connected && !connected_) {
        view_.clearPoints();
        view_.setScan({});
        view_.clearPath();
        applied_.clear();
    }
    connected_ = connected;
}

void InspectorFeed::onMap(const rllc::MapUpdate& update) {
    if (!applied_.insert(update.seq).second) return;  // a resend already in the cloud
    std::vector<widgets::CloudPoint> pts(update.points.begin(), update.points.end());
    view_.appendPoints(pts);
}

}  // namespace kestrel::station
