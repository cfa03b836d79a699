// MapView: the top-down interactive map of the seed's GUI (Figure 5.18, item 4). A dumb view: the
// owner feeds it values in the world frame of map_transform.h (metres, radians; x forward at
// start, y left, yaw anticlockwise from +x) and it emits intents. It knows nothing of RLLC.
//
// Shows: the navigation map (MapPointLayer: points coloured by height, legend), the live LiDAR
// scan (already in world coordinates), the vehicle with its heading, a decimated breadcrumb trail,
// the current target and setpoint, a route (MapRouteLayer: proposed dashed, flown solid,
// abandoned in the warning colour), PieEye slices (their severity, which of them the scanner cannot
// see — filled from the map or unknown — and avoidance's answer: a push's arrow, a centring or a
// stop), an optional geofence, a metric grid, a scale bar and a north (+x) arrow.
//
// Interaction (mouse and keyboard; no modal dialogs, so tests can drive it):
//   - wheel: zoom at the cursor (the world point under it stays put);
//   - drag with the left button: pan (switches follow-vehicle off);
//   - click: proposes a waypoint — a marker and "Go here? …" appear; a second click on the marker
//     or Enter confirms → waypointRequested(x, y) with the first click's exact world coordinates;
//     Escape or a click elsewhere cancels / moves the proposal. With a geofence set, a click
//     outside it emits waypointRefused(reason) and proposes nothing; with waypoints disabled
//     (setWaypointsEnabled(false): a replay) a click proposes nothing at all;
//   - measure (tool Measure, or Shift held): drag from A to B, or click A then B →
//     measured(metres), the line and its length stay shown until Escape or the next measurement.
// View options (the seed's controls): northUp ("Rotate North Up"; off = heading-up),
// displayTrails, displayHeading, displayPosition, followVehicle.
// GUI thread only.
#pragma once

#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <deque>
#include <optional>
#include <vector>

#include "kestrel/widgets/map_point_layer.h"
#include "kestrel/widgets/map_route_layer.h"
#include "kestrel/widgets/map_transform.h"

namespace kestrel::widgets {

class MapView : public QWidget {
    Q_OBJECT
    Q_PROPERTY(bool northUp READ northUp WRITE setNorthUp NOTIFY viewOptionsChanged)
    Q_PROPERTY(
        bool displayTrails READ displayTrails WRITE setDisplayTrails NOTIFY viewOptionsChanged)
    Q_PROPERTY(
        bool displayHeading READ displayHeading WRITE setDisplayHeading NOTIFY viewOptionsChanged)
    Q_PROPERTY(bool displayPosition READ displayPosition WRITE setDisplayPosition NOTIFY
                   viewOptionsChanged)
    Q_PROPERTY(
        bool followVehicle READ followVehicle WRITE setFollowVehicle NOTIFY viewOptionsChanged)
  public:
    enum class Tool { Waypoint, Measure };
    Q_ENUM(Tool)
    // Where a PieEye slice's distance comes from: the live scan, the SLAM map (the scanner's
    // blind sector), or nowhere (never observed).
    enum class PieSource { Scan, Map, Unknown };
    // PieEye's answer to a breach (none, centring in a passage, a stop, a push).
    enum class PieAction { Clear, Centre, Stop, Push };

    static constexpr double kTrailMinStepM = 0.05;    // a trail point only after ≥ 5 cm of motion
    static constexpr size_t kTrailMaxPoints = 20000;  // oldest dropped beyond this
    static constexpr int kConfirmRadiusPx = 10;       // a click this close to the marker confirms
    static constexpr int kPieEyeLevels = 5;           // severity levels 0 (clear) … 5
    static constexpr double kPieEyeRadiusM = 1.5;     // the seed's first severity ring

    explicit MapView(QWidget* parent = nullptr);

    // --- values from the owner ---
    void setVehiclePose(double x_m, double y_m, double yaw_rad);  // appends to the trail
    void setScan(std::vector<QPointF> world_points);              // replaces the live scan
    size_t addMapPoints(const std::vector<MapPoint>& points);     // returns how many were kept
    void clearMap();
    bool setHeightRange(double low_m, double high_m);  // colour ramp range; false if low >= high
    void setTarget(std::optional<QPointF> world);      // nullopt hides it
    void setSetpoint(std::optional<QPointF> world);
    // PieEye: one severity level (0 … kPieEyeLevels) per slice, slices evenly spaced anticlockwise
    // from the vehicle's heading (slice 0 centred on it); the seed uses 31. Empty hides it.
    // Returns false (and keeps the previous state) for a level outside 0 … kPieEyeLevels.
    bool setPieEye(const std::vector<int>& levels);
    // Each slice's source, same slices (empty hides them): Map slices are outlined, Unknown ones
    // hatched, so the operator sees what avoidance cannot see.
    void setPieEyeSources(std::vector<PieSource> sources);
    // The answer, and a push's direction (rad, from the heading, anticlockwise): an arrow for a
    // push, a label for a centring or a stop.
    void setPieEyeAction(PieAction action, std::optional<double> push_bearing_rad = std::nullopt);
    PieAction pieEyeAction() const { return pie_action_; }
    void setGeofence(std::optional<QRectF> world);  // x in [left, right], y in [top, bottom]
    // The route to show (route.h; world frame, metres); nullopt removes it.
    void setRoute(std::optional<Route> route);
    const std::optional<Route>& route() const { return route_layer_.route(); }
    void clearTrail();

    // --- view ---
    const MapTransform& view() const { return view_; }
    void setZoom(double px_per_m);
    void centreOn(QPointF world);
    void setTool(Tool tool);
    Tool tool() const { return tool_; }
    // Off: clicks propose no waypoint and drop a pending one (pan, zoom and measure still work).
    void setWaypointsEnabled(bool on);
    bool waypointsEnabled() const { return waypoints_enabled_; }
    void setTileCacheEnabled(bool on);  // on by default; off = the benchmark's baseline
    const MapPointLayer& layer() const { return layer_; }
    const MapRouteLayer& routeLayer() const { return route_layer_; }

    bool northUp() const { return north_up_; }
    bool displayTrails() const { return show_trails_; }
    bool displayHeading() const { return show_heading_; }
    bool displayPosition() const { return show_position_; }
    bool followVehicle() const { return follow_; }

    // --- state, for the owner and tests ---
    const std::deque<QPointF>& trail() const { return trail_; }
    const std::vector<QPointF>& scan() const { return scan_; }  // the live scan, world points
    std::optional<QPointF> pendingWaypoint() const { return pending_; }
    std::optional<double> measuredDistance() const;
    QString promptText() const;  // the inline confirmation text, empty when none

    QSize sizeHint() const override { return {640, 480}; }

  public slots:
    void setNorthUp(bool on);
    void setDisplayTrails(bool on);
    void setDisplayHeading(bool on);
    void setDisplayPosition(bool on);
    void setFollowVehicle(bool on);
    void confirmWaypoint();  // sends the pending proposal (no-op without one)
    void cancelPending();    // drops the proposal and any measurement
    void zoomIn();
    void zoomOut();

  signals:
    void waypointRequested(double x_m, double y_m);
    void waypointRefused(const QString& reason);
    void measured(double metres);
    void viewOptionsChanged();
    void viewChanged();  // zoom, pan or rotation changed

  protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

  private:
    void applyVehicleToView();
    void clickAt(QPointF screen);
    std::optional<QString> geofenceRefusal(QPointF world) const;
    void drawGrid(QPainter& p) const;
    void drawTrail(QPainter& p) const;
    void drawScan(QPainter& p) const;
    void drawPieEye(QPainter& p) const;
    void drawVehicle(QPainter& p) const;
    void drawMarkers(QPainter& p) const;
    void drawMeasure(QPainter& p) const;
    void drawOverlay(QPainter& p) const;  // scale bar, north arrow, legend, prompt

    MapTransform view_;
    MapPointLayer layer_;
    MapRouteLayer route_layer_;
    std::vector<QPointF> scan_;
    std::deque<QPointF> trail_;
    QPointF vehicle_{0, 0};
    double yaw_ = 0.0;
    bool have_pose_ = false;
    std::optional<QPointF> target_, setpoint_, pending_;
    std::optional<QRectF> geofence_;
    std::vector<int> pie_eye_;
    std::vector<PieSource> pie_sources_;
    PieAction pie_action_ = PieAction::Clear;
    std::optional<double> pie_push_;  // rad, from the heading

    Tool tool_ = Tool::Waypoint;
    bool waypoints_enabled_ = true;
    bool north_up_ = true;
    bool show_trails_ = true;
    bool show_heading_ = true;
    bool show_position_ = true;
    bool follow_ = false;

    // Mouse gesture state.
    bool pressed_ = false;
    bool dragging_ = false;
    bool measuring_gesture_ = false;
    QPointF press_pos_, last_pos_;
    std::optional<QPointF> measure_a_, measure_b_;
    bool measure_awaiting_b_ = false;
};

}  // namespace kestrel::widgets
