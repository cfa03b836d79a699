#include "kestrel/station/inspector/inspector_feed.h"

#include <algorithm>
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
    connect(&link_, &Link::telemetryReceived, this, &InspectorFeed::onTelemetry);
    dose_timer_.setSingleShot(true);
    connect(&dose_timer_, &QTimer::timeout, this, &InspectorFeed::flushDose);
}

void InspectorFeed::onTelemetry(const rllc::Telemetry& tel) {
    const Eigen::Vector3d position(tel.x, tel.y, tel.z);
    view_.setVehicle(position, tel.yaw * std::numbers::pi / 180);
    const auto seq = tel.extra.get("dose_seq");
    const auto rate = tel.extra.number("dose");
    if (!seq || !rate || !std::isfinite(*rate) || *rate < 0 || !position.allFinite()) return;
    if (dose_seq_ && *dose_seq_ == *seq) return;  // the same sample, repeated in every TEL
    dose_seq_ = std::string(*seq);
    dose_samples_.push_back({position, *rate});
    dose_times_.push_back(tel.t);
    if (dose_samples_.size() == 1 || *rate > dose_samples_[hottest_].rate)
        hottest_ = dose_samples_.size() - 1;
    dose_dirty_ = true;
    scheduleDoseRebuild();
    emit doseChanged();
}

std::optional<widgets::DoseSample> InspectorFeed::hottestDose() const {
    if (dose_samples_.empty()) return std::nullopt;
    return dose_samples_[hottest_];
}

void InspectorFeed::scheduleDoseRebuild() {
    if (dose_timer_.isActive()) return;  // the pending rebuild takes this sample too
    const qint64 wait = since_rebuild_.isValid()
                            ? std::max<qint64>(0, rebuild_gap_ms_ - since_rebuild_.elapsed())
                            : 0;
    dose_timer_.start(static_cast<int>(wait));
}

void InspectorFeed::flushDose() {
    dose_timer_.stop();
    if (!dose_dirty_) return;
    dose_dirty_ = false;
    QElapsedTimer cost;
    cost.start();
    view_.setDoseField(widgets::DoseField(dose_samples_));
    // A large map makes each rebuild cost more: keep them to ≤ 10 % of the GUI thread.
    rebuild_gap_ms_ = std::max<qint64>(kDoseRefreshMinMs, 10 * cost.elapsed());
    since_rebuild_.start();
}

void InspectorFeed::onStatus(const LinkStatus& status) {
    const bool connected = status.state == LinkStatus::State::Connected;
    if (connected && !connected_) {
        view_.clearPoints();
        view_.setScan({});
        view_.clearPath();
        applied_.clear();
        dose_samples_.clear();
        dose_times_.clear();
        dose_seq_.reset();
        dose_dirty_ = false;
        dose_timer_.stop();
        view_.setDoseField(widgets::DoseField{});  // the cloud was just cleared: cheap
        emit doseChanged();
    }
    connected_ = connected;
}

void InspectorFeed::onMap(const rllc::MapUpdate& update) {
    if (!applied_.insert(update.seq).second) return;  // a resend already in the cloud
    std::vector<widgets::CloudPoint> pts(update.points.begin(), update.points.end());
    view_.appendPoints(pts);
}

}  // namespace kestrel::station
