#include "kestrel/widgets/cloud_view.h"

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include <vtkCamera.h>

#include "cloud_view_vtk.h"

namespace kestrel::widgets {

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
