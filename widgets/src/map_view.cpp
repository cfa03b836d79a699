#include "kestrel/widgets/map_view.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace kestrel::widgets {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

// The "nice" length (1, 2 or 5 × 10^k metres) nearest above `metres`.
double niceLength(double metres) {
    const double e = std::pow(10.0, std::floor(std::log10(metres)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (m * e >= metres) return m * e;
    }
    return 10.0 * e;
}

QString lengthText(double m) {
    if (m < 1.0) return MapView::tr("%1 cm").arg(m * 100.0, 0, 'f', m < 0.1 ? 1 : 0);
    if (m < 1000.0) return MapView::tr("%1 m").arg(m, 0, 'f', m < 10.0 ? 2 : 1);
    return MapView::tr("%1 km").arg(m / 1000.0, 0, 'f', 2);
}

QColor pieEyeColour(int level) {
    // Yellow (level 1) to red (level 5), more opaque when more severe.
    const double t = (level - 1) / 4.0;
    return QColor(255, static_cast<int>(220 * (1.0 - t)), 0, 60 + static_cast<int>(120 * t));
}
}  // namespace

MapView::MapView(QWidget* parent) : QWidget(parent) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    view_.setViewport(size());
}

// ---------------------------------------------------------------- values

void MapView::setVehiclePose(double x_m, double y_m, double yaw_rad) {
    if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(yaw_rad)) return;
    vehicle_ = {x_m, y_m};
    yaw_ = yaw_rad;
    have_pose_ = true;
    if (trail_.empty() ||
        std::hypot(trail_.back().x() - x_m, trail_.back().y() - y_m) >= kTrailMinStepM) {
        trail_.push_back(vehicle_);
        while (trail_.size() > kTrailMaxPoints)
            trail_.pop_front();
    }
    applyVehicleToView();
    update();
}

void MapView::setScan(std::vector<QPointF> world_points) {
    scan_ = std::move(world_points);
    update();
}

size_t MapView::addMapPoints(const std::vector<MapPoint>& points) {
    const size_t n = layer_.addPoints(points);
    if (n > 0) update();
    return n;
}

void MapView::clearMap() {
    layer_.clear();
    update();
}

bool MapView::setHeightRange(double low_m, double high_m) {
    if (!layer_.setHeightRange(low_m, high_m)) return false;
    update();
    return true;
}

void MapView::setTarget(std::optional<QPointF> world) {
    target_ = world;
    update();
}

void MapView::setSetpoint(std::optional<QPointF> world) {
    setpoint_ = world;
    update();
}

bool MapView::setPieEye(const std::vector<int>& levels) {
    for (int l : levels) {
        if (l < 0 || l > kPieEyeLevels) return false;
    }
    pie_eye_ = levels;
    update();
    return true;
}

void MapView::setPieEyeSources(std::vector<PieSource> sources) {
    pie_sources_ = std::move(sources);
    update();
}

void MapView::setPieEyeAction(PieAction action, std::optional<double> push_bearing_rad) {
    pie_action_ = action;
    pie_push_ = action == PieAction::Push ? push_bearing_rad : std::nullopt;
    update();
}

void MapView::setGeofence(std::optional<QRectF> world) {
    geofence_ = world ? std::optional<QRectF>(world->normalized()) : std::nullopt;
    update();
}

void MapView::setRoute(std::optional<Route> route) {
    route_layer_.setRoute(std::move(route));
    update();
}

void MapView::clearTrail() {
    trail_.clear();
    update();
}

// ---------------------------------------------------------------- view

void MapView::setZoom(double px_per_m) {
    view_.setZoom(px_per_m);
    emit viewChanged();
    update();
}

void MapView::centreOn(QPointF world) {
    view_.setCenter(world);
    emit viewChanged();
    update();
}

void MapView::setTileCacheEnabled(bool on) {
    layer_.setCacheEnabled(on);
    update();
}

void MapView::setTool(Tool tool) {
    tool_ = tool;
    measure_awaiting_b_ = false;
    setCursor(tool == Tool::Measure ? Qt::CrossCursor : Qt::ArrowCursor);
}

void MapView::setWaypointsEnabled(bool on) {
    waypoints_enabled_ = on;
    if (!on && pending_) {
        pending_.reset();
        update();
    }
}

void MapView::applyVehicleToView() {
    const double rotation = north_up_ ? 0.0 : yaw_;
    bool changed = false;
    if (view_.viewRotation() != rotation) {
        view_.setViewRotation(rotation);
        changed = true;
    }
    if (follow_ && have_pose_ && view_.center() != vehicle_) {
        view_.setCenter(vehicle_);
        changed = true;
    }
    if (changed) emit viewChanged();
}

void MapView::setNorthUp(bool on) {
    if (north_up_ == on) return;
    north_up_ = on;
    applyVehicleToView();
    emit viewOptionsChanged();
    update();
}

void MapView::setDisplayTrails(bool on) {
    if (show_trails_ == on) return;
    show_trails_ = on;
    emit viewOptionsChanged();
    update();
}

void MapView::setDisplayHeading(bool on) {
    if (show_heading_ == on) return;
    show_heading_ = on;
    emit viewOptionsChanged();
    update();
}

void MapView::setDisplayPosition(bool on) {
    if (show_position_ == on) return;
    show_position_ = on;
    emit viewOptionsChanged();
    update();
}

void MapView::setFollowVehicle(bool on) {
    if (follow_ == on) return;
    follow_ = on;
    applyVehicleToView();
    emit viewOptionsChanged();
    update();
}

void MapView::zoomIn() {
    view_.zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.25);
    emit viewChanged();
    update();
}

void MapView::zoomOut() {
    view_.zoomAt(QPointF(width() / 2.0, height() / 2.0), 0.8);
    emit viewChanged();
    update();
}

std::optional<double> MapView::measuredDistance() const {
    if (!measure_a_ || !measure_b_) return std::nullopt;
    return std::hypot(measure_b_->x() - measure_a_->x(), measure_b_->y() - measure_a_->y());
}

QString MapView::promptText() const {
    if (!pending_) return {};
    return tr("Go here? (x %1 m, y %2 m) — Enter/click again to confirm, Esc to cancel")
        .arg(pending_->x(), 0, 'f', 2)
        .arg(pending_->y(), 0, 'f', 2);
}

// ---------------------------------------------------------------- waypoints

std::optional<QString> MapView::geofenceRefusal(QPointF w) const {
    if (!geofence_) return std::nullopt;
    const QRectF& g = *geofence_;
    if (w.x() >= g.left() && w.x() <= g.right() && w.y() >= g.top() && w.y() <= g.bottom()) {
        return std::nullopt;
    }
    return tr("(%1, %2) m is outside the geofence x %3…%4 m, y %5…%6 m")
        .arg(w.x(), 0, 'f', 2)
        .arg(w.y(), 0, 'f', 2)
        .arg(g.left(), 0, 'f', 2)
        .arg(g.right(), 0, 'f', 2)
        .arg(g.top(), 0, 'f', 2)
        .arg(g.bottom(), 0, 'f', 2);
}

void MapView::clickAt(QPointF screen) {
    if (!waypoints_enabled_) return;
    if (pending_) {
        const QPointF marker = view_.worldToScreen(*pending_);
        if (std::hypot(marker.x() - screen.x(), marker.y() - screen.y()) <= kConfirmRadiusPx) {
            confirmWaypoint();
            return;
        }
    }
    const QPointF world = view_.screenToWorld(screen);
    if (const auto reason = geofenceRefusal(world)) {
        pending_.reset();
        update();
        emit waypointRefused(*reason);
        return;
    }
    pending_ = world;
    update();
}

void MapView::confirmWaypoint() {
    if (!pending_ || !waypoints_enabled_) return;
    const QPointF w = *pending_;
    pending_.reset();
    update();
    emit waypointRequested(w.x(), w.y());
}

void MapView::cancelPending() {
    pending_.reset();
    measure_a_.reset();
    measure_b_.reset();
    measure_awaiting_b_ = false;
    update();
}

// ---------------------------------------------------------------- input

void MapView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    view_.setViewport(size());
    emit viewChanged();
}

void MapView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;  // one notch = 120
    if (steps == 0.0) return;
    view_.zoomAt(event->position(), std::pow(1.2, steps));
    emit viewChanged();
    update();
    event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    setFocus(Qt::MouseFocusReason);
    pressed_ = true;
    dragging_ = false;
    press_pos_ = last_pos_ = event->position();
    measuring_gesture_ = tool_ == Tool::Measure || (event->modifiers() & Qt::ShiftModifier) != 0;
    if (measuring_gesture_ && !measure_awaiting_b_) {
        measure_a_ = view_.screenToWorld(press_pos_);
        measure_b_.reset();
    }
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
    if (!pressed_) return;
    const QPointF pos = event->position();
    if (!dragging_ && (pos - press_pos_).manhattanLength() >= QApplication::startDragDistance()) {
        dragging_ = true;
    }
    if (!dragging_) return;
    if (measuring_gesture_) {
        measure_awaiting_b_ = false;
        measure_b_ = view_.screenToWorld(pos);
    } else {
        if (follow_) {
            follow_ = false;  // the operator took the view
            emit viewOptionsChanged();
        }
        view_.panByPixels(pos - last_pos_);
        emit viewChanged();
    }
    last_pos_ = pos;
    update();
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !pressed_) return;
    pressed_ = false;
    const QPointF pos = event->position();
    if (measuring_gesture_) {
        if (dragging_) {
            measure_b_ = view_.screenToWorld(pos);
            measure_awaiting_b_ = false;
        } else if (measure_awaiting_b_) {
            measure_b_ = view_.screenToWorld(pos);
            measure_awaiting_b_ = false;
        } else {
            measure_awaiting_b_ = true;  // A set at press; the next click gives B
        }
        update();
        if (const auto d = measuredDistance(); d && !measure_awaiting_b_) emit measured(*d);
        return;
    }
    if (!dragging_) clickAt(pos);
}

void MapView::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_Return:
        case Qt::Key_Enter:
            if (pending_) {
                confirmWaypoint();
                return;
            }
            break;
        case Qt::Key_Escape:
            if (pending_ || measure_a_) {
                cancelPending();
                return;
            }
            break;
        case Qt::Key_Plus:
            zoomIn();
            return;
        case Qt::Key_Minus:
            zoomOut();
            return;
        default:
            break;
    }
    QWidget::keyPressEvent(event);
}

// ---------------------------------------------------------------- painting

void MapView::paintEvent(QPaintEvent* /*event*/) {
    QPainter p(this);
    p.fillRect(rect(), QColor(24, 26, 30));
    drawGrid(p);
    layer_.draw(p, view_);
    p.setRenderHint(QPainter::Antialiasing);
    if (geofence_) {
        const QRectF& g = *geofence_;
        const std::array<QPointF, 4> c{
            view_.worldToScreen(g.topLeft()), view_.worldToScreen(g.topRight()),
            view_.worldToScreen(g.bottomRight()), view_.worldToScreen(g.bottomLeft())};
        p.setPen(QPen(QColor(255, 80, 80), 1.5, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawPolygon(c.data(), static_cast<int>(c.size()));
    }
    if (show_trails_) drawTrail(p);
    drawScan(p);
    route_layer_.draw(p, view_);
    if (have_pose_) drawPieEye(p);
    drawMarkers(p);
    if (have_pose_) drawVehicle(p);
    drawMeasure(p);
    drawOverlay(p);
}

void MapView::drawGrid(QPainter& p) const {
    const double step = niceLength(40.0 / view_.zoom());  // lines ≥ 40 px apart
    const QSizeF v = view_.viewport();
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (QPointF c : {QPointF(0, 0), QPointF(v.width(), 0), QPointF(0, v.height()),
                      QPointF(v.width(), v.height())}) {
        const QPointF w = view_.screenToWorld(c);
        x0 = std::min(x0, w.x());
        x1 = std::max(x1, w.x());
        y0 = std::min(y0, w.y());
        y1 = std::max(y1, w.y());
    }
    const QPen minor(QColor(50, 54, 60), 1);
    const QPen axis(QColor(90, 96, 110), 1);
    for (double x = std::floor(x0 / step) * step; x <= x1; x += step) {
        p.setPen(std::abs(x) < step / 2 ? axis : minor);
        p.drawLine(view_.worldToScreen({x, y0}), view_.worldToScreen({x, y1}));
    }
    for (double y = std::floor(y0 / step) * step; y <= y1; y += step) {
        p.setPen(std::abs(y) < step / 2 ? axis : minor);
        p.drawLine(view_.worldToScreen({x0, y}), view_.worldToScreen({x1, y}));
    }
}

void MapView::drawTrail(QPainter& p) const {
    if (trail_.size() < 2) return;
    std::vector<QPointF> pts;
    pts.reserve(trail_.size());
    for (const QPointF& w : trail_)
        pts.push_back(view_.worldToScreen(w));
    p.setPen(QPen(QColor(120, 200, 255, 180), 1.5));
    p.drawPolyline(pts.data(), static_cast<int>(pts.size()));
}

void MapView::drawScan(QPainter& p) const {
    if (scan_.empty()) return;
    std::vector<QPointF> pts;
    pts.reserve(scan_.size());
    for (const QPointF& w : scan_)
        pts.push_back(view_.worldToScreen(w));
    p.save();
    p.setRenderHint(QPainter::Antialiasing, false);
    QPen pen(QColor(255, 60, 60), 3);
    pen.setCapStyle(Qt::SquareCap);
    p.setPen(pen);
    p.drawPoints(pts.data(), static_cast<int>(pts.size()));
    p.restore();
}

void MapView::drawPieEye(QPainter& p) const {
    const QPointF c = view_.worldToScreen(vehicle_);
    const double r_px = kPieEyeRadiusM * view_.zoom();
    const QRectF box(c.x() - r_px, c.y() - r_px, 2 * r_px, 2 * r_px);
    // Slice k of n centred on heading + k·2π/n (world, anticlockwise). Qt's arc angles are
    // anticlockwise from screen-right in degrees; screen-up is 90°.
    const auto slice = [&](size_t k, size_t n) {
        const double width = 2.0 * std::numbers::pi / static_cast<double>(n);
        const double centre_world = yaw_ + static_cast<double>(k) * width;
        const double from_up = -view_.screenAngleFromUp(centre_world);  // anticlockwise, rad
        QPainterPath path(c);
        path.arcTo(box, 90.0 + (from_up - width / 2.0) * kDeg, width * kDeg);
        path.closeSubpath();
        return path;
    };
    p.setPen(Qt::NoPen);
    for (size_t k = 0; k < pie_eye_.size(); ++k) {
        if (pie_eye_[k] <= 0) continue;
        p.setBrush(pieEyeColour(pie_eye_[k]));
        p.drawPath(slice(k, pie_eye_.size()));
    }
    // What the scanner cannot see: hatched where nothing is known, outlined where the map fills
    // it in.
    for (size_t k = 0; k < pie_sources_.size(); ++k) {
        if (pie_sources_[k] == PieSource::Unknown) {
            p.setPen(Qt::NoPen);
            p.setBrush(QBrush(QColor(170, 170, 180, 200), Qt::BDiagPattern));
        } else if (pie_sources_[k] == PieSource::Map) {
            p.setPen(QPen(QColor(110, 170, 255, 220), 1.0, Qt::DashLine));
            p.setBrush(QColor(110, 170, 255, 40));
        } else {
            continue;
        }
        p.drawPath(slice(k, pie_sources_.size()));
    }
    if (pie_push_) {
        const double a = yaw_ + *pie_push_;
        const QPointF tip = view_.worldToScreen({vehicle_.x() + kPieEyeRadiusM * std::cos(a),
                                                 vehicle_.y() + kPieEyeRadiusM * std::sin(a)});
        p.setPen(QPen(QColor(255, 160, 40), 3.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(c, tip);
        const QPointF d = (tip - c) / std::max(1.0, std::hypot((tip - c).x(), (tip - c).y()));
        const QPointF n(-d.y(), d.x());
        p.drawLine(tip, tip - 10.0 * d + 6.0 * n);
        p.drawLine(tip, tip - 10.0 * d - 6.0 * n);
    }
    if (pie_action_ == PieAction::Centre || pie_action_ == PieAction::Stop) {
        p.setPen(pie_action_ == PieAction::Stop ? QColor(255, 90, 80) : QColor(255, 200, 80));
        p.drawText(c + QPointF(r_px * 0.75, -r_px * 0.75), pie_action_ == PieAction::Stop
                                                               ? tr("avoidance: stopped")
                                                               : tr("avoidance: centring"));
    }
}

void MapView::drawVehicle(QPainter& p) const {
    const QPointF c = view_.worldToScreen(vehicle_);
    p.save();
    p.translate(c);
    p.rotate(view_.screenAngleFromUp(yaw_) * kDeg);
    // A chevron pointing along the heading, 24 px long regardless of zoom.
    const std::array<QPointF, 4> body{QPointF(0, -14), QPointF(9, 10), QPointF(0, 5),
                                      QPointF(-9, 10)};
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(QColor(255, 255, 255));
    p.drawPolygon(body.data(), static_cast<int>(body.size()));
    if (show_heading_) {
        p.setPen(QPen(QColor(255, 255, 255, 200), 1.5, Qt::DashLine));
        p.drawLine(QPointF(0, -14), QPointF(0, -60));
    }
    p.restore();
    if (show_position_) {
        p.setPen(QColor(230, 230, 230));
        p.drawText(c + QPointF(14, -12), tr("x %1 m, y %2 m, ψ %3°")
                                             .arg(vehicle_.x(), 0, 'f', 2)
                                             .arg(vehicle_.y(), 0, 'f', 2)
                                             .arg(yaw_ * kDeg, 0, 'f', 0));
    }
}

void MapView::drawMarkers(QPainter& p) const {
    if (setpoint_) {
        const QPointF s = view_.worldToScreen(*setpoint_);
        p.setPen(QPen(QColor(80, 220, 120), 2));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(s, 5, 5);
    }
    if (target_) {
        const QPointF t = view_.worldToScreen(*target_);
        p.setPen(QPen(QColor(255, 160, 0), 2));
        p.drawLine(t + QPointF(-8, -8), t + QPointF(8, 8));
        p.drawLine(t + QPointF(-8, 8), t + QPointF(8, -8));
        p.drawEllipse(t, 10, 10);
    }
    if (pending_) {
        const QPointF m = view_.worldToScreen(*pending_);
        p.setPen(QPen(QColor(255, 255, 0), 2));
        p.setBrush(QColor(255, 255, 0, 60));
        p.drawEllipse(m, kConfirmRadiusPx, kConfirmRadiusPx);
        p.drawLine(m + QPointF(0, -4), m + QPointF(0, 4));
        p.drawLine(m + QPointF(-4, 0), m + QPointF(4, 0));
    }
}

void MapView::drawMeasure(QPainter& p) const {
    if (!measure_a_) return;
    const QPointF a = view_.worldToScreen(*measure_a_);
    p.setPen(QPen(QColor(0, 255, 255), 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(a, 3, 3);
    if (!measure_b_) return;
    const QPointF b = view_.worldToScreen(*measure_b_);
    p.drawLine(a, b);
    p.drawEllipse(b, 3, 3);
    p.drawText((a + b) / 2 + QPointF(6, -6), lengthText(*measuredDistance()));
}

void MapView::drawOverlay(QPainter& p) const {
    const QFontMetrics fm = p.fontMetrics();
    // Scale bar, bottom left: a nice length about 100 px long.
    const double len_m = niceLength(100.0 / view_.zoom());
    const double len_px = len_m * view_.zoom();
    const QPointF s0(12, height() - 14.0);
    p.setPen(QPen(Qt::white, 2));
    p.drawLine(s0, s0 + QPointF(len_px, 0));
    p.drawLine(s0, s0 + QPointF(0, -5));
    p.drawLine(s0 + QPointF(len_px, 0), s0 + QPointF(len_px, -5));
    p.drawText(s0 + QPointF(0, -8), lengthText(len_m));

    // +x ("north") arrow, top right.
    const QPointF n0(width() - 24.0, 30.0);
    p.save();
    p.translate(n0);
    p.rotate(view_.screenAngleFromUp(0.0) * kDeg);
    p.setPen(QPen(Qt::white, 1.5));
    p.drawLine(QPointF(0, 12), QPointF(0, -12));
    p.drawLine(QPointF(0, -12), QPointF(-5, -5));
    p.drawLine(QPointF(0, -12), QPointF(5, -5));
    p.drawText(QPointF(-4, -15), tr("x"));
    p.restore();

    // Height legend, right edge: the ramp with its range.
    if (layer_.size() > 0) {
        const int h = 100, w = 10;
        const QRect bar(width() - w - 44, height() - h - 20, w, h);
        for (int k = 0; k < h; ++k) {
            p.setPen(QColor::fromRgb(HeightColourRamp::viridis(1.0 - k / (h - 1.0))));
            p.drawLine(bar.left(), bar.top() + k, bar.right(), bar.top() + k);
        }
        p.setPen(Qt::white);
        p.drawText(bar.right() + 4, bar.top() + fm.ascent() / 2,
                   tr("%1 m").arg(layer_.ramp().high(), 0, 'f', 1));
        p.drawText(bar.right() + 4, bar.bottom() + fm.ascent() / 2,
                   tr("%1 m").arg(layer_.ramp().low(), 0, 'f', 1));
        p.drawText(bar.left() - 4, bar.top() - 6, tr("height"));
    }

    // Inline confirmation prompt, top left.
    if (pending_) {
        const QString text = promptText();
        const QRect box(8, 8, fm.horizontalAdvance(text) + 12, fm.height() + 8);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0, 0, 0, 180));
        p.drawRoundedRect(box, 4, 4);
        p.setPen(QColor(255, 255, 0));
        p.drawText(box.adjusted(6, 4, -6, -4), Qt::AlignVCenter | Qt::AlignLeft, text);
    }
}

}  // namespace kestrel::widgets
