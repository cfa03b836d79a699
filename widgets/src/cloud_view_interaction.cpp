// CloudView's interaction: the camera (presets and poses handed to VTK), picking and measuring,
// and the mouse and keys that drive both — free orbit, zoom, pan, click to pick (cloud_camera.h,
// cloud_pick.h).
#include "kestrel/widgets/cloud_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QTimer>
#include <QWheelEvent>
#include <cmath>

#include <vtkCamera.h>

#include "cloud_view_vtk.h"

namespace kestrel::widgets {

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
