// CloudView's core (cloud_view.h): construction and destruction, and the cloud itself — stored
// in chunks, appended, cleared, read back. The VTK objects are cloud_view_vtk.h; the frames and
// their level of detail cloud_view_frame.cpp; colours cloud_view_appearance.cpp; the scan, path,
// route and markers cloud_view_overlays.cpp; camera, picking and input cloud_view_interaction.cpp.
#include "kestrel/widgets/cloud_view.h"

#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QTimer>
#include <algorithm>
#include <cmath>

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

}  // namespace kestrel::widgets
