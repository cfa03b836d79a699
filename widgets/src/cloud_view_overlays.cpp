// CloudView's overlays over the cloud: the live scan, the vehicle's heading arrow and its path,
// the route (route.h), the uncertainty ellipsoids (cloud_ellipsoid.h), and the named marker sets
// (cloud_markers.h) painted over VTK's frame.
#include "kestrel/widgets/cloud_view.h"

#include <QPainter>
#include <algorithm>
#include <cmath>
#include <utility>

#include "cloud_view_vtk.h"
#include "kestrel/widgets/map_route_layer.h"

namespace kestrel::widgets {

namespace {

constexpr double kRouteDashM = 0.25;        // a proposed route's dashes, metres
constexpr double kRouteDashPeriodM = 0.40;  // dash + gap

// The map's colours (map_route_layer.h), so both views agree.
QColor routeColour(Route::Style style) {
    return MapRouteLayer::colour(style);
}

}  // namespace

void CloudView::setScan(const std::vector<CloudPoint>& points) {
    detail::Layer& s = vtk_->scan;
    s.clear();
    for (const CloudPoint& p : points) {
        if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
            s.addVertex(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    s.modified();
    update();
}

void CloudView::setVehicle(const Eigen::Vector3d& position, double yaw_rad) {
    if (!position.allFinite() || !std::isfinite(yaw_rad)) return;
    // A heading arrow: a 0.6 m shaft along the heading and two 0.2 m barbs, plus a marker.
    detail::Layer& veh = vtk_->vehicle;
    veh.clear();
    const Eigen::Vector3d fwd(std::cos(yaw_rad), std::sin(yaw_rad), 0);
    const Eigen::Vector3d left(-fwd.y(), fwd.x(), 0);
    const Eigen::Vector3d tip = position + 0.6 * fwd;
    veh.addVertex(position);
    veh.addLine(position, tip);
    veh.addLine(tip, tip - 0.2 * fwd + 0.12 * left);
    veh.addLine(tip, tip - 0.2 * fwd - 0.12 * left);
    veh.modified();

    if (path_.empty() || (path_.back() - position).norm() >= kPathMinStepM) {
        detail::Layer& p = vtk_->path;
        const vtkIdType id = p.add(position);
        if (!path_.empty()) {
            const vtkIdType ids[2] = {id - 1, id};
            p.lines->InsertNextCell(2, ids);
        }
        path_.push_back(position);
        vtk_->path_doses->InsertNextValue(static_cast<float>(dose_field_.rateAt(position)));
        vtk_->path_doses->Modified();
        p.modified();
    }
    update();
}

void CloudView::clearPath() {
    path_.clear();
    vtk_->path.clear();
    vtk_->path_doses->Reset();
    vtk_->path_doses->Modified();
    update();
}

void CloudView::setRoute(std::optional<Route> route) {
    route_ = std::move(route);
    detail::Layer& r = vtk_->route;
    r.clear();
    if (route_ && route_->points.size() >= 2) {
        const QColor c = routeColour(route_->style);
        r.actor->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
        const bool dashed = route_->style != Route::Style::Flying;
        const auto& pts = route_->points;
        for (std::size_t i = 1; i < pts.size(); ++i) {
            const Eigen::Vector3d a(pts[i - 1][0], pts[i - 1][1], pts[i - 1][2]);
            const Eigen::Vector3d b(pts[i][0], pts[i][1], pts[i][2]);
            if (!a.allFinite() || !b.allFinite()) continue;
            if (!dashed) {
                r.addLine(a, b);
                continue;
            }
            // OpenGL core has no line stipple: dashes of kRouteDashM every kRouteDashPeriodM.
            const double len = (b - a).norm();
            for (double s = 0; s < len; s += kRouteDashPeriodM)
                r.addLine(a + (b - a) * (s / len),
                          a + (b - a) * (std::min(len, s + kRouteDashM) / len));
        }
        const auto& t = pts.back();
        if (std::isfinite(t[0]) && std::isfinite(t[1]) && std::isfinite(t[2]))
            r.addVertex(Eigen::Vector3d(t[0], t[1], t[2]));
    }
    r.modified();
    update();
}

std::size_t CloudView::routeSegmentCount() const {
    return static_cast<std::size_t>(vtk_->route.lines->GetNumberOfCells());
}

void CloudView::setEllipsoids(std::vector<CloudEllipsoid> ellipsoids, const QColor& colour) {
    ellipsoids_ = std::move(ellipsoids);
    detail::Layer& l = vtk_->ellipsoids;
    l.clear();
    l.actor->GetProperty()->SetColor(colour.redF(), colour.greenF(), colour.blueF());
    for (const CloudEllipsoid& e : ellipsoids_)
        for (const Segment3& s : ellipsoidOutline(e))
            l.addLine(s[0], s[1]);
    l.modified();
    update();
}

std::size_t CloudView::ellipsoidSegmentCount() const {
    return static_cast<std::size_t>(vtk_->ellipsoids.lines->GetNumberOfCells());
}

// --- markers ---

void CloudView::setMarkers(const QString& name, std::vector<CloudMarker> markers) {
    if (markers.empty())
        marker_sets_.erase(name);
    else
        marker_sets_[name] = std::move(markers);
    update();
}

void CloudView::addMarker(const QString& name, const CloudMarker& marker) {
    marker_sets_[name].push_back(marker);
    update();
}

void CloudView::clearMarkers(const QString& name) {
    if (marker_sets_.erase(name) > 0) update();
}

void CloudView::clearAllMarkers() {
    marker_sets_.clear();
    update();
}

std::vector<CloudMarker> CloudView::markers(const QString& name) const {
    const auto it = marker_sets_.find(name);
    return it == marker_sets_.end() ? std::vector<CloudMarker>{} : it->second;
}

std::vector<CloudMarker> CloudView::allMarkers() const {
    std::vector<CloudMarker> out;
    for (const auto& [name, set] : marker_sets_)
        out.insert(out.end(), set.begin(), set.end());
    return out;
}

std::vector<PlacedMarker> CloudView::placedMarkers() const {
    return placeMarkers(camera_, allMarkers(), width(), height(), font());
}

// Over VTK's frame, in logical pixels (QPainter scales to the device's).
void CloudView::paintMarkerOverlay() {
    if (marker_sets_.empty()) return;
    const std::vector<CloudMarker> all = allMarkers();
    const auto placed = placeMarkers(camera_, all, width(), height(), font());
    if (placed.empty()) return;
    QPainter painter(this);
    paintMarkers(painter, all, placed, font());
}

}  // namespace kestrel::widgets
