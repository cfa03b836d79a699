// InspectorFeed: keeps the inspector's 3D view (CloudView) fed from the link, next to MapFeed.
// It only listens: MapFeed subscribes and asks for MAPSYNC pages and gap refills; every MAP line
// reaching the link (live or resent) is appended to the 3D cloud once, by sequence number —
// the cloud grows by each update's points, never by re-sending the whole map. SCAN lines are
// projected to 3D world points with the pose they carry (Z-Y-X attitude, RLLC.md §5.3) and
// replace the view's current scan; TEL moves the vehicle marker and extends its path. A new
// connection starts the cloud, path and dose samples afresh (it may be another daemon run).
// Dose (issue 8 §4): a TEL whose `dose_seq` differs from the last one seen carries a new dosimeter
// sample (RLLC.md §5.3); it is kept with that TEL's position (m, world frame) and rate (µSv/h).
// TEL lines without `dose`/`dose_seq`, or with a rate that is not a finite number ≥ 0, change
// nothing. The samples become the view's DoseField (the cloud and the path in Dose colour mode,
// the same ramp and legend as a flight log's), rebuilt at most once per kDoseRefreshMinMs and no
// more often than every 10× the last rebuild's cost — re-colouring is one nearest-neighbour query
// per map point (≈ 1 s per 10⁶), so a large live map is not re-coloured per TEL.
// GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kestrel/protocol/stream_codec.h"
#include "kestrel/station/link/link.h"
#include "kestrel/widgets/cloud_view.h"

namespace kestrel::station {

class InspectorFeed : public QObject {
    Q_OBJECT
  public:
    InspectorFeed(Link& link, widgets::CloudView& view, QObject* parent = nullptr);

    static constexpr int kDoseRefreshMinMs = 1000;

    std::size_t mapLinesApplied() const { return applied_.size(); }
    // Every dose sample of this connection, in arrival order.
    const std::vector<widgets::DoseSample>& doseSamples() const { return dose_samples_; }
    // Their TEL times (s, the daemon's clock), one per sample.
    const std::vector<double>& doseTimes() const { return dose_times_; }
    // The hottest sample so far (the first of equal rates); none before the first sample.
    std::optional<widgets::DoseSample> hottestDose() const;
    // Applies the samples to the view now if some arrived since the last rebuild (for tests and
    // for owners that must show them at once); otherwise does nothing.
    void flushDose();

  signals:
    // The dose samples changed: one was kept (hottestDose() may have changed), or a new
    // connection cleared them.
    void doseChanged();

  private:
    void onStatus(const LinkStatus& status);
    void onMap(const rllc::MapUpdate& update);
    void onTelemetry(const rllc::Telemetry& tel);
    void scheduleDoseRebuild();

    Link& link_;
    widgets::CloudView& view_;
    bool connected_ = false;
    std::set<std::uint64_t> applied_;  // MAP seqs already in the cloud
    std::vector<widgets::DoseSample> dose_samples_;
    std::vector<double> dose_times_;
    std::size_t hottest_ = 0;              // index into dose_samples_ (when not empty)
    std::optional<std::string> dose_seq_;  // the last `dose_seq` kept, as sent
    bool dose_dirty_ = false;              // samples not yet in the view's field
    QTimer dose_timer_;                    // single shot: the next rebuild
    QElapsedTimer since_rebuild_;          // invalid before the first rebuild
    qint64 rebuild_gap_ms_ = kDoseRefreshMinMs;
};

// A SCAN line's beams as 3D world points (no-return beams left out).
std::vector<widgets::CloudPoint> scanToWorld3d(const rllc::ScanLine& scan);

}  // namespace kestrel::station
