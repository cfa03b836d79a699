// CloudView: the inspector's 3D point-cloud view — VTK rendering inside a Qt 6 QOpenGLWidget
// (Debian's VTK Qt module is built for Qt 5, so this widget owns a vtkGenericOpenGLRenderWindow
// itself; TOOLCHAIN.md "VTK inside a Qt 6 widget"). A dumb view: the owner appends points and
// sets overlays; it emits what the user picked and measured. It knows nothing of RLLC.
//
// Shows: the cloud (appended incrementally — appendPoints() adds, never replaces), coloured by
// height (viridis, adjustable range), by dose rate (cloud_dose.h: the rate measured nearest each
// point, inferno ramp, adjustable range, grey where no sample lies within reach; the path is
// coloured the same way) or flat; the current LiDAR scan (replaced on each
// setScan()); the vehicle (a heading arrow) and its path; picked points and the measure line.
// Depth cue: eye-dome lighting (vtkEDLShading), on by default. Camera: presets plan / side /
// perspective (cloud_camera.h) and free orbit with the mouse:
//   left drag: orbit about the focal point; right drag or wheel: zoom; middle drag or Shift +
//   left drag: pan; a left click without drag: pick the point under the cursor; with Ctrl held,
//   the second of a pair of picks → measured(). Escape clears picks.
// While the camera moves (a drag, or within 300 ms of a wheel step) at most
// interactivePointBudget() points are drawn (every lodStride()-th, cloud_lod.h); the full cloud
// is drawn again when it rests. Picking always uses every point.
// The rates come from the owner (setDoseField(), e.g. a flight log's dosimeter samples): the live
// RLLC stream carries no dose, so a live map stays grey in Dose mode until a field is set.
//
// Units: metres, world frame (x forward at take-off, y left, z up), yaw in radians. Points are
// stored once, as float xyz in VTK's array (for 5·10⁶ points: 60 MB plus 40 MB of vertex cells).
// GUI thread only. Needs a desktop OpenGL context: under tests use Xvfb (QT_QPA_PLATFORM=xcb);
// Qt's offscreen platform cannot create one.
#pragma once

#include <QColor>
#include <QOpenGLWidget>
#include <QPoint>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "kestrel/widgets/cloud_camera.h"
#include "kestrel/widgets/cloud_dose.h"
#include "kestrel/widgets/cloud_pick.h"

namespace kestrel::widgets {

using CloudPoint = std::array<float, 3>;  // x, y, z in metres

class CloudView : public QOpenGLWidget {
    Q_OBJECT
  public:
    enum class ColourMode { Height, Flat, Dose };

    static constexpr double kPathMinStepM = 0.05;  // a path vertex after ≥ 5 cm of motion
    static constexpr double kPickRadiusPx = 6;     // how near the cursor a point must lie
    static constexpr int kClickSlopPx = 4;         // a press+release within this is a click
    static constexpr std::size_t kDefaultInteractiveBudget = 1'000'000;  // points while moving

    explicit CloudView(QWidget* parent = nullptr);
    ~CloudView() override;

    // --- the cloud ---
    void appendPoints(const std::vector<CloudPoint>& points);
    void clearPoints();
    std::size_t pointCount() const;
    // Copy of every stored point, in insertion order (for export).
    std::vector<CloudPoint> points() const;
    const CloudBounds& bounds() const { return bounds_; }

    // --- overlays ---
    void setScan(const std::vector<CloudPoint>& points);  // replaces the previous scan
    void setVehicle(const Eigen::Vector3d& position, double yaw_rad);
    void clearPath();
    std::size_t pathLength() const { return path_.size(); }

    // --- appearance ---
    void setColourMode(ColourMode mode);
    ColourMode colourMode() const { return colour_mode_; }
    // low < high, metres; otherwise ignored and false returned.
    bool setHeightRange(double low_m, double high_m);
    double heightLow() const { return height_low_; }
    double heightHigh() const { return height_high_; }
    void setFlatColour(const QColor& colour);
    // Dose mode's data: every point (present and later appended) and path vertex takes its rate
    // from `field`; an empty field clears them (all grey). Costs one nearest-neighbour query per
    // point (≈ 1 s for 10⁶ points).
    void setDoseField(DoseField field);
    const DoseField& doseField() const { return dose_field_; }
    // Rate of stored point i (µSv/h, NaN without one), for tests and readouts.
    double pointDose(std::size_t i) const;
    // low < high, µSv/h; otherwise ignored and false returned.
    bool setDoseRange(double low, double high);
    double doseLow() const { return dose_low_; }
    double doseHigh() const { return dose_high_; }
    void setPointSize(double pixels);  // clamped to [1, 20]
    double pointSize() const { return point_size_; }
    void setEyeDomeLighting(bool on);
    bool eyeDomeLighting() const { return edl_; }
    void setBackground(const QColor& colour);
    // Level of detail while the camera moves (see above); budget >= 1.
    void setInteractivePointBudget(std::size_t points);
    std::size_t interactivePointBudget() const { return budget_; }
    // True while the camera is being moved (set by the mouse handlers; owners and benchmarks
    // may set it too): only the decimated cloud is drawn.
    void setInteracting(bool on);
    bool interacting() const { return interacting_; }
    std::size_t drawnPointCount() const;  // what the next frame draws of the cloud

    // --- camera ---
    void setCameraPreset(CameraPreset preset);  // frames the current bounds
    void setCameraPose(const CameraPose& pose);
    const CameraPose& cameraPose() const { return camera_; }

    // --- picking (widget coordinates, logical pixels) ---
    std::optional<PickResult> pickAt(QPoint widget_pos) const;
    const std::vector<Eigen::Vector3d>& picks() const { return picks_; }
    void clearPicks();

  signals:
    void pointPicked(double x, double y, double z);
    void measured(const kestrel::widgets::Measurement& m);
    void picksCleared();

  protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;

  private:
    struct Vtk;  // VTK objects, kept out of this header (and out of every includer's build)
    void applyCamera();
    void updatePickOverlay();
    void releaseGL();
    void handleClick(QPoint pos, bool measure);
    void rebuildLod();
    void applyColourMode();

    std::unique_ptr<Vtk> vtk_;
    CloudBounds bounds_;
    CameraPose camera_;
    bool camera_set_ = false;  // until the user or owner sets one, presets follow the bounds
    ColourMode colour_mode_ = ColourMode::Height;
    double height_low_ = 0, height_high_ = 3;
    DoseField dose_field_;
    double dose_low_ = 0, dose_high_ = 10;
    double point_size_ = 2;
    bool edl_ = true;
    bool interacting_ = false;
    std::size_t budget_ = kDefaultInteractiveBudget;
    class QTimer* wheel_rest_ = nullptr;  // ends the wheel's interaction 300 ms after the last step
    std::vector<Eigen::Vector3d> path_;
    std::vector<Eigen::Vector3d> picks_;  // at most two
    QPoint press_pos_, last_pos_;
    Qt::MouseButton drag_button_ = Qt::NoButton;
    bool dragged_ = false;
};

}  // namespace kestrel::widgets
