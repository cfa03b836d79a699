// InspectorFeed: keeps the inspector's 3D view (CloudView) fed from the link, next to MapFeed.
// It only listens: MapFeed subscribes and asks for MAPSYNC pages and gap refills; every MAP line
// reaching the link (live or resent) is appended to the 3D cloud once, by sequence number —
// the cloud grows by each update's points, never by re-sending the whole map. SCAN lines are
// projected to 3D world points with the pose they carry (Z-Y-X attitude, RLLC.md §5.3) and
// replace the view's current scan; TEL moves the vehicle marker and extends its path. A new
// connection starts the cloud and path afresh (it may be another daemon run).
// GUI thread only.
#pragma once

#include <QObject>
#include <set>
#include <vector>

#include "kestrel/protocol/stream_codec.h"
#include "kestrel/station/link.h"
#include "kestrel/widgets/cloud_view.h"

namespace kestrel::station {

class InspectorFeed : public QObject {
    Q_OBJECT
  public:
    InspectorFeed(Link& link, widgets::CloudView& view, QObject* parent = nullptr);

    std::size_t mapLinesApplied() const { return applied_.size(); }

  private:
    void onStatus(const LinkStatus& status);
    void onMap(const rllc::MapUpdate& update);

    Link& link_;
    widgets::CloudView& view_;
    bool connected_ = false;
    std::set<std::uint64_t> applied_;  // MAP seqs already in the cloud
};

// A SCAN line's beams as 3D world points (no-return beams left out).
std::vector<widgets::CloudPoint> scanToWorld3d(const rllc::ScanLine& scan);

}  // namespace kestrel::station
