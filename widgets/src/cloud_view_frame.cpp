// CloudView's frames: the GL context's life (initializeGL, resizes, release), paintGL — the level
// of detail, VTK's render, the blit into Qt's framebuffer, the marker overlay — and the feedback
// from each swapped frame's cost into the next one's budget (cloud_lod.h, cloud_motion.h).
#include "kestrel/widgets/cloud_view.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <algorithm>
#include <cmath>

#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>

#include "cloud_view_vtk.h"

namespace kestrel::widgets {

void CloudView::releaseGL() {
    if (!vtk_->gl_ready) return;
    // The EDL pass is detached from the renderer while EDL is off, so the window does not reach
    // it: release its textures and framebuffers here.
    vtk_->edl_pass->ReleaseGraphicsResources(vtk_->window);
    vtk_->basic_pass->ReleaseGraphicsResources(vtk_->window);
    vtk_->window->ReleaseGraphicsResources(vtk_->window);
    vtk_->gl_ready = false;
}

void CloudView::initializeGL() {
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        releaseGL();
        doneCurrent();
    });
    vtk_->window->SetSize(std::max(1, int(width() * devicePixelRatioF())),
                          std::max(1, int(height() * devicePixelRatioF())));
    vtk_->window->OpenGLInit();
    vtk_->gl_ready = true;
}

void CloudView::resizeEvent(QResizeEvent* e) {
    // Where no OpenGL context can be made (a display without OpenGL, Qt's offscreen platform),
    // Qt 6.4's QOpenGLWidget tries again on every resize and loses the failed context each time
    // (LeakSanitizer showed it). One failed try is the answer: later resizes only lay out.
    if (gl_failed_) {
        QWidget::resizeEvent(e);  // not QOpenGLWidget::resizeEvent: no retry
        return;
    }
    QOpenGLWidget::resizeEvent(e);
    if (context() && !context()->isValid()) gl_failed_ = true;
}

void CloudView::resizeGL(int w, int h) {
    vtk_->window->SetSize(std::max(1, int(w * devicePixelRatioF())),
                          std::max(1, int(h * devicePixelRatioF())));
}

double CloudView::nowMs() const {
    return static_cast<double>(clock_.nsecsElapsed()) / 1e6;
}

void CloudView::paintGL() {
    Vtk& v = *vtk_;
    if (!v.gl_ready) return;
    frame_start_ms_ = nowMs();
    const bool moving = motion_.moving(frame_start_ms_);
    const int w = std::max(1, int(width() * devicePixelRatioF()));
    const int h = std::max(1, int(height() * devicePixelRatioF()));
    const double scale = moving ? std::clamp(quality_.moving_render_scale, 0.25, 1.0) : 1.0;
    const int rw = std::max(1, int(std::lround(w * scale)));
    const int rh = std::max(1, int(std::lround(h * scale)));
    v.window->SetSize(rw, rh);
    applyCamera();

    // The level of detail: the same prefix fraction of every chunk.
    const std::size_t classes = classesToDraw(moving);
    std::size_t drawn = 0;
    for (const auto& c : v.chunks) {
        c->mapper->limit = lodPrefixLength(c->size(), classes);
        drawn += c->mapper->limit;
    }
    const bool edl = edl_ && (!moving || quality_.edl_while_moving);
    if (edl != v.edl_attached) {
        if (auto* gl = vtkOpenGLRenderer::SafeDownCast(v.renderer))
            gl->SetPass(edl ? static_cast<vtkRenderPass*>(v.edl_pass) : nullptr);
        v.edl_attached = edl;
    }
    v.renderer->ResetCameraClippingRange();

    QOpenGLFunctions* f = context()->functions();
    vtkOpenGLState* state = v.window->GetState();
    state->Reset();  // Qt changed GL state since the last frame: re-read it
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);  // Qt's default is GL_LESS
    v.window->SetReadyForRendering(true);
    v.window->Render();
    v.window->SetReadyForRendering(false);
    if (profiling_) f->glFinish();
    const double rendered_ms = nowMs();
    // Copy VTK's display framebuffer into the widget's framebuffer (scaled up while moving at a
    // reduced resolution).
    state->PushDrawFramebufferBinding();
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    v.window->BlitDisplayFramebuffer(0, 0, 0, rw, rh, 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                                     (rw == w && rh == h) ? GL_NEAREST : GL_LINEAR);
    state->PopDrawFramebufferBinding();
    state->Pop();

    // VTK's alpha is not 1 everywhere: force it, or the widget composes transparent.
    f->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    f->glClearColor(0, 0, 0, 1);
    f->glClear(GL_COLOR_BUFFER_BIT);
    f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    paintMarkerOverlay();
    if (profiling_) f->glFinish();

    pending_frame_ = FrameStats{
        moving, edl, drawn, rw, rh, rendered_ms - frame_start_ms_, nowMs() - rendered_ms, 0};
    frame_pending_ = true;
}

void CloudView::onFrameSwapped() {
    if (!frame_pending_) return;
    frame_pending_ = false;
    last_frame_ = pending_frame_;
    last_frame_.frame_ms = nowMs() - frame_start_ms_;
    if (last_frame_.moving && quality_.adaptive_budget)
        budget_.frameDrawn(last_frame_.drawn, last_frame_.frame_ms);
    const std::size_t still_before = stillClasses();
    if (last_frame_.drawn >= kStillProbePoints && last_frame_.render_ms > 0)
        ms_per_point_ = last_frame_.render_ms / static_cast<double>(last_frame_.drawn);
    // Still moving (a drag holds the motion without new events, or a step's rest is pending):
    // nothing to do; the next camera change asks for the next frame. A frame drawn moving whose
    // motion has since ended is followed by the refined one; a refined frame drawn before the
    // cost per point was known (or when it changed) by one that draws what the cost allows.
    if (last_frame_.moving && !motion_.moving(nowMs())) {
        update();
    } else if (!last_frame_.moving && stillClasses() > still_before) {
        update();
    }
}

// --- the level of detail ---

std::size_t CloudView::stillClasses() const {
    if (!(quality_.still_frame_ms > 0) || !std::isfinite(quality_.still_frame_ms))
        return kLodClasses;
    const std::vector<std::size_t> sizes = vtk_->chunkSizes();
    std::size_t total = 0;
    for (std::size_t n : sizes)
        total += n;
    const double affordable =
        ms_per_point_ > 0
            ? quality_.still_frame_ms / ms_per_point_
            : static_cast<double>(std::max(quality_.budget.initial_points, kStillProbePoints));
    if (affordable >= static_cast<double>(total)) return kLodClasses;
    return lodClassesWithin(sizes, static_cast<std::size_t>(affordable));
}

std::size_t CloudView::classesToDraw(bool moving) const {
    if (!moving) return stillClasses();
    return lodClassesWithin(vtk_->chunkSizes(), budget_.budget());
}

std::size_t CloudView::stillPointCount() const {
    const std::size_t classes = stillClasses();
    std::size_t n = 0;
    for (const auto& c : vtk_->chunks)
        n += lodPrefixLength(c->size(), classes);
    return n;
}

void CloudView::setInteractiveQuality(const InteractiveQuality& quality) {
    quality_ = quality;
    budget_ = FrameBudget(quality_.budget);
    update();
}

void CloudView::setInteractivePointBudget(std::size_t points) {
    InteractiveQuality q = quality_;
    q.adaptive_budget = false;
    q.budget.initial_points = std::max<std::size_t>(1, points);
    q.budget.min_points = std::min(q.budget.min_points, q.budget.initial_points);
    setInteractiveQuality(q);
}

void CloudView::setInteracting(bool on) {
    if (on)
        motion_.hold();
    else
        motion_.release();
    update();
}

bool CloudView::interacting() const {
    return motion_.moving(nowMs());
}

std::size_t CloudView::drawnPointCount() const {
    const std::size_t classes = classesToDraw(interacting());
    std::size_t n = 0;
    for (const auto& c : vtk_->chunks)
        n += lodPrefixLength(c->size(), classes);
    return n;
}

}  // namespace kestrel::widgets
