// MapFeed: keeps the top-down map fed with the daemon's LiDAR scan and navigation map.
//
// On every login it subscribes (`STREAM scan on`, `STREAM map on`) and rebuilds the map from the
// daemon's store (`MAPSYNC 0`, then page by page while `OK MAPSYNC <n> next=<seq>` says more
// is stored — RLLC.md §5.6). MAP lines are applied once each, by sequence number; a gap in the
// live stream (lines dropped for a slow link) is refilled with `MAPSYNC <first missing>`.
// SCAN lines are projected to world points with the pose they carry (Z-Y-X attitude, RLLC.md
// §5.3) and replace the live scan. A daemon without a map answers `ERR unsupported`, which the
// main window reports like any refusal; the map then shows the vehicle only. On a replay
// (LinkStatus::replay) it sends nothing: the replayed MAP lines are the map.
// GUI thread only.
#pragma once

#include <QObject>
#include <QPointF>
#include <set>
#include <vector>

#include "kestrel/protocol/stream_codec.h"
#include "kestrel/station/link/link.h"

namespace kestrel::widgets {
class MapView;
}

namespace kestrel::station {

class CommandSender;

class MapFeed : public QObject {
    Q_OBJECT
  public:
    MapFeed(Link& link, CommandSender& sender, widgets::MapView& map, QObject* parent = nullptr);

    std::size_t mapLinesApplied() const { return applied_.size(); }

  private:
    void onStatus(const LinkStatus& status);
    void onScan(const rllc::ScanLine& scan);
    void onMap(const rllc::MapUpdate& update);
    void onAccepted(const QString& command, const QString& reply);
    void requestSync(std::uint64_t from);

    Link& link_;
    CommandSender& sender_;
    widgets::MapView& map_;
    bool subscribed_ = false;
    bool syncing_ = false;
    std::set<std::uint64_t> applied_;  // MAP seqs already drawn
    std::uint64_t newest_ = 0;         // highest seq seen + 1
};

// A SCAN line's beams as world x-y points (no-return beams left out).
std::vector<QPointF> scanToWorld(const rllc::ScanLine& scan);

}  // namespace kestrel::station
