#include "kestrel/widgets/cloud_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkEDLShading.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderer.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>

#include "kestrel/widgets/cloud_lod.h"
#include "kestrel/widgets/height_colour_ramp.h"

namespace kestrel::widgets {

namespace {

// One drawable: a polydata with its mapper and actor.
struct Layer {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkPolyData> data;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;

    Layer() {
        points->SetDataTypeToFloat();
        data->SetPoints(points);
        data->SetVerts(verts);
        data->SetLines(lines);
        mapper->SetInputData(data);
        mapper->ScalarVisibilityOff();
        actor->SetMapper(mapper);
    }
    void clear() {
        points->Reset();
        verts->Reset();
        lines->Reset();
        modified();
    }
    void modified() {
        points->Modified();
        verts->Modified();
        lines->Modified();
        data->Modified();
    }
    vtkIdType add(const Eigen::Vector3d& p) { return points->InsertNextPoint(p.data()); }
    void addVertex(const Eigen::Vector3d& p) {
        const vtkIdType id = add(p);
        verts->InsertNextCell(1, &id);
    }
    void addLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        const vtkIdType ids[2] = {add(a), add(b)};
        lines->InsertNextCell(2, ids);
    }
};

}  // namespace

struct CloudView::Vtk {
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderStepsPass> basic_pass;
    vtkNew<vtkEDLShading> edl_pass;
    vtkNew<vtkLookupTable> lut;
    vtkNew<vtkFloatArray> heights;  // the cloud's colour scalars: z, m
    vtkNew<vtkLookupTable> dose_lut;
    vtkNew<vtkFloatArray> doses;       // the cloud's dose scalars: µSv/h, NaN = none within reach
    vtkNew<vtkFloatArray> path_doses;  // the same for the path's vertices
    Layer cloud, scan, vehicle, path, picks;
    // The decimated cloud drawn while the camera moves: the same points and colours, fewer cells.
    vtkNew<vtkCellArray> lod_verts;
    vtkNew<vtkPolyData> lod_data;
    vtkNew<vtkPolyDataMapper> lod_mapper;
    vtkNew<vtkActor> lod_actor;
    std::size_t lod_stride = 1;
    vtkNew<vtkCallbackCommand> make_current, is_current, supports_gl, is_direct;
    bool gl_ready = false;
};

CloudView::CloudView(QWidget* parent) : QOpenGLWidget(parent), vtk_(std::make_unique<Vtk>()) {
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
    Vtk& v = *vtk_;

    v.window->AddRenderer(v.renderer);
    // We blit VTK's display framebuffer into Qt's ourselves (paintGL), after Render().
    v.window->SetFrameBlitModeToNoBlit();
    v.window->SetMultiSamples(0);
    v.window->SetReadyForRendering(false);
    // VTK asks the window to make its context current, and whether it is: answer with Qt's
    // context on its own surface (not QOpenGLWidget::makeCurrent(), which rebinds Qt's
    // framebuffer behind VTK's state cache and gives a blank image).
    v.make_current->SetClientData(this);
    v.make_current->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        auto* view = static_cast<CloudView*>(self);
        if (QOpenGLContext* c = view->context()) c->makeCurrent(c->surface());
    });
    v.is_current->SetClientData(this);
    v.is_current->SetCallback([](vtkObject*, unsigned long, void* self, void* call) {
        auto* view = static_cast<CloudView*>(self);
        *static_cast<bool*>(call) =
            view->context() != nullptr && QOpenGLContext::currentContext() == view->context();
    });
    v.supports_gl->SetCallback(
        [](vtkObject*, unsigned long, void*, void* call) { *static_cast<int*>(call) = 1; });
    v.is_direct->SetCallback(
        [](vtkObject*, unsigned long, void*, void* call) { *static_cast<int*>(call) = 1; });
    v.window->AddObserver(vtkCommand::WindowMakeCurrentEvent, v.make_current);
    v.window->AddObserver(vtkCommand::WindowIsCurrentEvent, v.is_current);
    v.window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, v.supports_gl);
    v.window->AddObserver(vtkCommand::WindowIsDirectEvent, v.is_direct);

    // Viridis, the same ramp as the 2D map's legend.
    v.lut->SetNumberOfTableValues(HeightColourRamp::kSteps);
    for (int i = 0; i < HeightColourRamp::kSteps; ++i) {
        const QRgb c =
            HeightColourRamp::viridis(static_cast<double>(i) / (HeightColourRamp::kSteps - 1));
        v.lut->SetTableValue(i, qRed(c) / 255.0, qGreen(c) / 255.0, qBlue(c) / 255.0, 1.0);
    }
    v.lut->Build();
    v.dose_lut->SetNumberOfTableValues(HeightColourRamp::kSteps);
    for (int i = 0; i < HeightColourRamp::kSteps; ++i) {
        const auto c = doseRampRgb(static_cast<double>(i) / (HeightColourRamp::kSteps - 1));
        v.dose_lut->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
    }
    v.dose_lut->SetNanColor(0.45, 0.45, 0.45, 1.0);  // no sample within reach: neutral grey
    v.dose_lut->Build();
    v.heights->SetName("height");
    v.doses->SetName("dose");
    v.path_doses->SetName("dose");
    v.cloud.data->GetPointData()->AddArray(v.doses);
    v.lod_data->GetPointData()->AddArray(v.doses);
    v.path.data->GetPointData()->SetScalars(v.path_doses);
    v.path.mapper->SetLookupTable(v.dose_lut);
    v.path.mapper->UseLookupTableScalarRangeOff();
    v.path.mapper->SetColorModeToMapScalars();
    v.path.mapper->SetScalarModeToUsePointData();
    v.cloud.data->GetPointData()->SetScalars(v.heights);
    v.cloud.mapper->SetLookupTable(v.lut);
    v.cloud.mapper->UseLookupTableScalarRangeOff();
    v.cloud.mapper->SetColorModeToMapScalars();
    v.cloud.mapper->SetScalarModeToUsePointData();
    v.cloud.actor->GetProperty()->SetColor(0.85, 0.85, 0.85);
    v.cloud.actor->GetProperty()->SetLighting(false);
    v.lod_data->SetPoints(v.cloud.points);
    v.lod_data->SetVerts(v.lod_verts);
    v.lod_data->GetPointData()->SetScalars(v.heights);
    v.lod_mapper->SetInputData(v.lod_data);
    v.lod_mapper->SetLookupTable(v.lut);
    v.lod_mapper->UseLookupTableScalarRangeOff();
    v.lod_mapper->SetColorModeToMapScalars();
    v.lod_mapper->SetScalarModeToUsePointData();
    v.lod_actor->SetMapper(v.lod_mapper);
    v.lod_actor->SetProperty(v.cloud.actor->GetProperty());  // colour and point size follow
    v.lod_actor->SetVisibility(false);
    v.renderer->AddActor(v.lod_actor);
    wheel_rest_ = new QTimer(this);
    wheel_rest_->setSingleShot(true);
    wheel_rest_->setInterval(300);
    connect(wheel_rest_, &QTimer::timeout, this, [this] { setInteracting(false); });

    v.scan.actor->GetProperty()->SetColor(1.0, 0.2, 0.2);  // the live scan: red, larger
    v.scan.actor->GetProperty()->SetPointSize(3);
    v.scan.actor->GetProperty()->SetLighting(false);
    v.vehicle.actor->GetProperty()->SetColor(1.0, 0.55, 0.0);
    v.vehicle.actor->GetProperty()->SetLineWidth(3);
    v.vehicle.actor->GetProperty()->SetPointSize(8);
    v.vehicle.actor->GetProperty()->SetLighting(false);
    v.path.actor->GetProperty()->SetColor(0.2, 0.8, 1.0);
    v.path.actor->GetProperty()->SetLineWidth(2);
    v.path.actor->GetProperty()->SetLighting(false);
    v.picks.actor->GetProperty()->SetColor(1.0, 0.0, 1.0);
    v.picks.actor->GetProperty()->SetPointSize(10);
    v.picks.actor->GetProperty()->SetLineWidth(2);
    v.picks.actor->GetProperty()->SetLighting(false);
    for (Layer* l : {&v.cloud, &v.scan, &v.vehicle, &v.path, &v.picks})
        v.renderer->AddActor(l->actor);

    v.edl_pass->SetDelegatePass(v.basic_pass);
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

void CloudView::resizeGL(int w, int h) {
    vtk_->window->SetSize(std::max(1, int(w * devicePixelRatioF())),
                          std::max(1, int(h * devicePixelRatioF())));
}

void CloudView::paintGL() {
    Vtk& v = *vtk_;
    if (!v.gl_ready) return;
    const int w = std::max(1, int(width() * devicePixelRatioF()));
    const int h = std::max(1, int(height() * devicePixelRatioF()));
    v.window->SetSize(w, h);
    applyCamera();
    v.renderer->ResetCameraClippingRange();

    vtkOpenGLState* state = v.window->GetState();
    state->Reset();  // Qt changed GL state since the last frame: re-read it
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);  // Qt's default is GL_LESS
    v.window->SetReadyForRendering(true);
    v.window->Render();
    v.window->SetReadyForRendering(false);
    // Copy VTK's display framebuffer into the widget's framebuffer.
    state->PushDrawFramebufferBinding();
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    v.window->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    state->PopDrawFramebufferBinding();
    state->Pop();

    // VTK's alpha is not 1 everywhere: force it, or the widget composes transparent.
    QOpenGLFunctions* f = context()->functions();
    f->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    f->glClearColor(0, 0, 0, 1);
    f->glClear(GL_COLOR_BUFFER_BIT);
    f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// --- the cloud ---

void CloudView::appendPoints(const std::vector<CloudPoint>& points) {
    if (points.empty()) return;
    Vtk& v = *vtk_;
    const auto n = static_cast<vtkIdType>(points.size());
    for (vtkIdType k = 0; k < n; ++k) {
        const CloudPoint& p = points[static_cast<std::size_t>(k)];
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
        const vtkIdType id = v.cloud.points->InsertNextPoint(p[0], p[1], p[2]);
        v.heights->InsertNextValue(p[2]);
        v.doses->InsertNextValue(static_cast<float>(
            dose_field_.rateAt(Eigen::Vector3d(p[0], p[1], p[2]))));  // NaN when the field is empty
        v.cloud.verts->InsertNextCell(1, &id);
        if (static_cast<std::size_t>(id) % v.lod_stride == 0) v.lod_verts->InsertNextCell(1, &id);
        bounds_.add(Eigen::Vector3d(p[0], p[1], p[2]));
    }
    v.heights->Modified();
    v.doses->Modified();
    v.cloud.modified();
    if (lodStride(pointCount(), budget_) != v.lod_stride) {
        rebuildLod();
    } else {
        v.lod_verts->Modified();
        v.lod_data->Modified();
    }
    // Until the user or the owner moves the camera, it keeps the whole cloud in view.
    if (!camera_set_) {
        const double aspect = height() > 0 ? double(width()) / height() : 4.0 / 3.0;
        camera_ = presetPose(CameraPreset::Perspective, bounds_, aspect);
    }
    update();
}

void CloudView::clearPoints() {
    vtk_->cloud.clear();
    vtk_->heights->Reset();
    vtk_->heights->Modified();
    vtk_->doses->Reset();
    vtk_->doses->Modified();
    rebuildLod();
    bounds_ = CloudBounds{};
    clearPicks();
    update();
}

void CloudView::rebuildLod() {
    Vtk& v = *vtk_;
    const std::size_t n = pointCount();
    v.lod_stride = lodStride(n, budget_);
    v.lod_verts->Reset();
    for (std::size_t i = 0; i < n; i += v.lod_stride) {
        const auto id = static_cast<vtkIdType>(i);
        v.lod_verts->InsertNextCell(1, &id);
    }
    v.lod_verts->Modified();
    v.lod_data->Modified();
    setInteracting(interacting_);  // which actor shows may change with the stride
}

void CloudView::setInteractivePointBudget(std::size_t points) {
    budget_ = std::max<std::size_t>(1, points);
    rebuildLod();
}

void CloudView::setInteracting(bool on) {
    interacting_ = on;
    const bool decimate = on && vtk_->lod_stride > 1;
    vtk_->cloud.actor->SetVisibility(!decimate);
    vtk_->lod_actor->SetVisibility(decimate);
    update();
}

std::size_t CloudView::drawnPointCount() const {
    if (interacting_ && vtk_->lod_stride > 1)
        return static_cast<std::size_t>(vtk_->lod_verts->GetNumberOfCells());
    return pointCount();
}

std::size_t CloudView::pointCount() const {
    return static_cast<std::size_t>(vtk_->cloud.points->GetNumberOfPoints());
}

std::vector<CloudPoint> CloudView::points() const {
    const std::size_t n = pointCount();
    std::vector<CloudPoint> out(n);
    if (n == 0) return out;
    const auto* xyz = static_cast<const float*>(vtk_->cloud.points->GetVoidPointer(0));
    std::copy(xyz, xyz + 3 * n, out.front().data());
    return out;
}

// --- overlays ---

void CloudView::setScan(const std::vector<CloudPoint>& points) {
    Layer& s = vtk_->scan;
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
    Layer& veh = vtk_->vehicle;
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
        Layer& p = vtk_->path;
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

// --- appearance ---

void CloudView::setColourMode(ColourMode mode) {
    colour_mode_ = mode;
    applyColourMode();
}

// Height and Dose share the cloud's mappers: the mode picks the active array, table and range.
void CloudView::applyColourMode() {
    Vtk& v = *vtk_;
    const bool dose = colour_mode_ == ColourMode::Dose;
    const bool scalars = colour_mode_ != ColourMode::Flat;
    for (vtkPolyData* d : {v.cloud.data.Get(), v.lod_data.Get()})
        d->GetPointData()->SetActiveScalars(dose ? "dose" : "height");
    for (vtkPolyDataMapper* m : {v.cloud.mapper.Get(), v.lod_mapper.Get()}) {
        m->SetScalarVisibility(scalars);
        m->SetLookupTable(dose ? v.dose_lut.Get() : v.lut.Get());
        if (dose)
            m->SetScalarRange(dose_low_, dose_high_);
        else
            m->SetScalarRange(height_low_, height_high_);
    }
    v.path.mapper->SetScalarVisibility(dose);
    v.path.mapper->SetScalarRange(dose_low_, dose_high_);
    v.cloud.data->Modified();
    v.lod_data->Modified();
    update();
}

void CloudView::setDoseField(DoseField field) {
    dose_field_ = std::move(field);
    Vtk& v = *vtk_;
    const std::size_t n = pointCount();
    const auto* xyz = n ? static_cast<const float*>(v.cloud.points->GetVoidPointer(0)) : nullptr;
    v.doses->SetNumberOfValues(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i)
        v.doses->SetValue(static_cast<vtkIdType>(i),
                          static_cast<float>(dose_field_.rateAt(
                              Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]))));
    v.doses->Modified();
    v.path_doses->SetNumberOfValues(static_cast<vtkIdType>(path_.size()));
    for (std::size_t i = 0; i < path_.size(); ++i)
        v.path_doses->SetValue(static_cast<vtkIdType>(i),
                               static_cast<float>(dose_field_.rateAt(path_[i])));
    v.path_doses->Modified();
    v.path.modified();
    applyColourMode();
}

double CloudView::pointDose(std::size_t i) const {
    if (i >= static_cast<std::size_t>(vtk_->doses->GetNumberOfValues()))
        return std::numeric_limits<double>::quiet_NaN();
    return vtk_->doses->GetValue(static_cast<vtkIdType>(i));
}

bool CloudView::setDoseRange(double low, double high) {
    if (!(low < high) || !std::isfinite(low) || !std::isfinite(high)) return false;
    dose_low_ = low;
    dose_high_ = high;
    applyColourMode();
    return true;
}

bool CloudView::setHeightRange(double low_m, double high_m) {
    if (!(low_m < high_m) || !std::isfinite(low_m) || !std::isfinite(high_m)) return false;
    height_low_ = low_m;
    height_high_ = high_m;
    applyColourMode();
    return true;
}

void CloudView::setFlatColour(const QColor& c) {
    vtk_->cloud.actor->GetProperty()->SetColor(c.redF(), c.greenF(), c.blueF());
    update();
}

void CloudView::setPointSize(double pixels) {
    point_size_ = std::clamp(pixels, 1.0, 20.0);
    vtk_->cloud.actor->GetProperty()->SetPointSize(static_cast<float>(point_size_));
    update();
}

void CloudView::setEyeDomeLighting(bool on) {
    edl_ = on;
    auto* gl = vtkOpenGLRenderer::SafeDownCast(vtk_->renderer);
    if (gl) gl->SetPass(on ? static_cast<vtkRenderPass*>(vtk_->edl_pass) : nullptr);
    update();
}

void CloudView::setBackground(const QColor& c) {
    vtk_->renderer->SetBackground(c.redF(), c.greenF(), c.blueF());
    update();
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
    const std::size_t n = pointCount();
    if (n == 0) return std::nullopt;
    const Ray ray = pixelRay(camera_, pos.x() + 0.5, pos.y() + 0.5, width(), height());
    const auto* xyz = static_cast<const float*>(vtk_->cloud.points->GetVoidPointer(0));
    return pickAlongRay(ray, xyz, n, pixelTolerance(camera_, height(), kPickRadiusPx));
}

void CloudView::clearPicks() {
    const bool had = !picks_.empty();
    picks_.clear();
    updatePickOverlay();
    if (had) emit picksCleared();
}

void CloudView::updatePickOverlay() {
    Layer& p = vtk_->picks;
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
    if (!interacting_) setInteracting(true);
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
    if (dragged_) setInteracting(false);  // the camera rests: draw every point
}

void CloudView::wheelEvent(QWheelEvent* e) {
    // One notch (120) zooms by 10 %.
    camera_ = dolly(camera_, std::pow(1.1, e->angleDelta().y() / 120.0));
    camera_set_ = true;
    if (!interacting_) setInteracting(true);
    wheel_rest_->start();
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
