#include "kestrel/widgets/cloud_view.h"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include <vtkCamera.h>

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

CloudView::CloudView(QWidget* parent)
    : QOpenGLWidget(parent), vtk_(std::make_unique<Vtk>(this)), budget_(quality_.budget) {
    clock_.start();
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(160, 120);
    // VTK's OpenGL2 backend needs a 3.2 core context; Qt's default is a legacy one, in which
    // VTK's framebuffers come out incomplete.
    QSurfaceFormat fmt;
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setVersion(3, 2);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    fmt.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    fmt.setRedBufferSize(8);
    fmt.setGreenBufferSize(8);
    fmt.setBlueBufferSize(8);
    fmt.setAlphaBufferSize(8);
    fmt.setDepthBufferSize(24);
    fmt.setSamples(0);
    setFormat(fmt);
    setLabelPalette({});
    rest_timer_ = new QTimer(this);
    rest_timer_->setSingleShot(true);
    connect(rest_timer_, &QTimer::timeout, this, [this] {
        if (const auto at = motion_.restsAt(); at && nowMs() < *at) {
            rest_timer_->start(std::max(1, int(std::ceil(*at - nowMs()))));
            return;
        }
        update();  // at rest: the refined frame
    });
    connect(this, &QOpenGLWidget::frameSwapped, this, &CloudView::onFrameSwapped);

    setBackground(QColor(20, 22, 28));
    setColourMode(ColourMode::Height);
    setHeightRange(height_low_, height_high_);
    setPointSize(point_size_);
    setEyeDomeLighting(edl_);
    camera_ = presetPose(CameraPreset::Perspective, bounds_, 4.0 / 3.0);
    applyCamera();
}

CloudView::~CloudView() {
    // Disconnect first: otherwise the context's destruction calls back into a half-destroyed
    // widget (TOOLCHAIN.md).
    if (QOpenGLContext* c = context()) {
        disconnect(c, &QOpenGLContext::aboutToBeDestroyed, this, nullptr);
        makeCurrent();
        releaseGL();
        doneCurrent();
    }
}

// --- the cloud ---

void CloudView::appendPoints(const std::vector<CloudPoint>& points) {
    appendPoints(points, std::vector<std::uint8_t>(points.size(), 0));
}

bool CloudView::appendPoints(const std::vector<CloudPoint>& points,
                             const std::vector<std::uint8_t>& labels) {
    if (labels.size() != points.size()) return false;
    if (points.empty()) return true;
    Vtk& v = *vtk_;
    std::vector<detail::Chunk*> touched;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const CloudPoint& p = points[i];
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
        if (v.chunks.empty() || v.chunks.back()->size() >= kLodChunkPoints) {
            v.chunks.push_back(std::make_unique<detail::Chunk>(v.cloud_property, v.lut));
            v.renderer->AddActor(v.chunks.back()->actor);
        }
        detail::Chunk& c = *v.chunks.back();
        if (touched.empty() || touched.back() != &c) touched.push_back(&c);
        c.points->InsertNextPoint(p[0], p[1], p[2]);
        c.heights->InsertNextValue(p[2]);
        c.doses->InsertNextValue(static_cast<float>(
            dose_field_.rateAt(Eigen::Vector3d(p[0], p[1], p[2]))));  // NaN when the field is empty
        c.labels->InsertNextValue(labels[i]);
        bounds_.add(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    for (detail::Chunk* c : touched)
        c->rebuildVerts();
    if (!touched.empty()) applyColourMode();  // new chunks take the mode's table and range
    // Until the user or the owner moves the camera, it keeps the whole cloud in view.
    if (!camera_set_) {
        const double aspect = height() > 0 ? double(width()) / height() : 4.0 / 3.0;
        camera_ = presetPose(CameraPreset::Perspective, bounds_, aspect);
    }
    update();
    return true;
}

void CloudView::clearPoints() {
    Vtk& v = *vtk_;
    if (v.gl_ready && context()) {
        makeCurrent();
        for (const auto& c : v.chunks)
            c->mapper->ReleaseGraphicsResources(v.window);
        doneCurrent();
    }
    for (const auto& c : v.chunks)
        v.renderer->RemoveActor(c->actor);
    v.chunks.clear();
    bounds_ = CloudBounds{};
    clearPicks();
    update();
}

std::size_t CloudView::pointCount() const {
    std::size_t n = 0;
    for (const auto& c : vtk_->chunks)
        n += c->size();
    return n;
}

std::vector<CloudPoint> CloudView::points() const {
    std::vector<CloudPoint> out(pointCount());
    float* dst = out.empty() ? nullptr : out.front().data();
    for (const auto& c : vtk_->chunks) {
        std::copy(c->xyz(), c->xyz() + 3 * c->size(), dst);
        dst += 3 * c->size();
    }
    return out;
}

// --- overlays ---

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

// --- camera ---

void CloudView::setCameraPreset(CameraPreset preset) {
    const double aspect = height() > 0 ? double(width()) / height() : 4.0 / 3.0;
    setCameraPose(presetPose(preset, bounds_, aspect));
}

void CloudView::setCameraPose(const CameraPose& pose) {
    camera_ = pose;
    camera_set_ = true;
    applyCamera();
    update();
}

void CloudView::applyCamera() {
    vtkCamera* cam = vtk_->renderer->GetActiveCamera();
    cam->SetPosition(camera_.position.data());
    cam->SetFocalPoint(camera_.focal.data());
    cam->SetViewUp(camera_.up.data());
    cam->SetParallelProjection(camera_.parallel);
    cam->SetViewAngle(camera_.view_angle_deg);
    cam->SetParallelScale(camera_.parallel_scale);
}

// --- picking ---

std::optional<PickResult> CloudView::pickAt(QPoint pos) const {
    const Ray ray = pixelRay(camera_, pos.x() + 0.5, pos.y() + 0.5, width(), height());
    const PickTolerance tol = pixelTolerance(camera_, height(), kPickRadiusPx);
    std::optional<PickResult> best;
    std::size_t first = 0;  // global index of the chunk's first point
    for (const auto& c : vtk_->chunks) {
        auto hit = pickAlongRay(ray, c->xyz(), c->size(), tol);
        if (hit) {
            hit->index += first;
            // The rule pickAlongRay applies point by point, applied to the chunks' winners.
            const double limit = tol.absolute_m + tol.per_depth * hit->depth;
            const bool same_band = best && std::abs(hit->depth - best->depth) <= limit;
            if (!best || (same_band ? hit->off_ray_m < best->off_ray_m : hit->depth < best->depth))
                best = hit;
        }
        first += c->size();
    }
    return best;
}

void CloudView::clearPicks() {
    const bool had = !picks_.empty();
    picks_.clear();
    updatePickOverlay();
    if (had) emit picksCleared();
}

void CloudView::updatePickOverlay() {
    detail::Layer& p = vtk_->picks;
    p.clear();
    for (const auto& q : picks_)
        p.addVertex(q);
    if (picks_.size() == 2) p.addLine(picks_[0], picks_[1]);
    p.modified();
    update();
}

void CloudView::handleClick(QPoint pos, bool measure_pair) {
    const auto hit = pickAt(pos);
    if (!hit) return;
    if (!measure_pair || picks_.size() != 1) picks_.clear();
    picks_.push_back(hit->point);
    updatePickOverlay();
    emit pointPicked(hit->point.x(), hit->point.y(), hit->point.z());
    if (picks_.size() == 2) emit measured(measure(picks_[0], picks_[1]));
}

// --- mouse: free orbit, zoom, pan, pick ---

void CloudView::mousePressEvent(QMouseEvent* e) {
    press_pos_ = last_pos_ = e->position().toPoint();
    drag_button_ = e->button();
    dragged_ = false;
    e->accept();
}

void CloudView::mouseMoveEvent(QMouseEvent* e) {
    if (drag_button_ == Qt::NoButton) return;
    const QPoint pos = e->position().toPoint();
    if ((pos - press_pos_).manhattanLength() > kClickSlopPx) dragged_ = true;
    const QPoint d = pos - last_pos_;
    last_pos_ = pos;
    if (!dragged_) return;
    motion_.hold();
    const bool panning = drag_button_ == Qt::MiddleButton ||
                         (drag_button_ == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier));
    if (panning) {
        camera_ = pan(camera_, d.x(), d.y(), width(), height());
    } else if (drag_button_ == Qt::LeftButton) {
        // 0.4° per pixel: a drag across a 900 px view turns the scene about once.
        camera_ = orbit(camera_, -0.4 * d.x(), 0.4 * d.y());
    } else if (drag_button_ == Qt::RightButton) {
        camera_ = dolly(camera_, std::pow(1.01, -d.y()));
    }
    camera_set_ = true;
    update();
}

void CloudView::mouseReleaseEvent(QMouseEvent* e) {
    if (e->button() == drag_button_ && drag_button_ == Qt::LeftButton && !dragged_)
        handleClick(e->position().toPoint(), e->modifiers() & Qt::ControlModifier);
    drag_button_ = Qt::NoButton;
    if (dragged_) setInteracting(false);  // the camera rests: the refined frame
}

void CloudView::wheelEvent(QWheelEvent* e) {
    // One notch (120) zooms by 10 %.
    camera_ = dolly(camera_, std::pow(1.1, e->angleDelta().y() / 120.0));
    camera_set_ = true;
    motion_.step(nowMs());
    rest_timer_->start(int(std::ceil(CameraMotion::kDefaultRestMs)));
    update();
    e->accept();
}

void CloudView::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Escape) {
        clearPicks();
        return;
    }
    QOpenGLWidget::keyPressEvent(e);
}

}  // namespace kestrel::widgets
