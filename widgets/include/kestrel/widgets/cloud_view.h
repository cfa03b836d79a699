// CloudView: the inspector's 3D point-cloud view — VTK rendering inside a Qt 6 QOpenGLWidget
// (Debian's VTK Qt module is built for Qt 5, so this widget owns a vtkGenericOpenGLRenderWindow
// itself; TOOLCHAIN.md "VTK inside a Qt 6 widget"). A dumb view: the owner appends points and
// sets overlays; it emits what the user picked and measured. It knows nothing of RLLC.
//
// Shows: the cloud (appended incrementally — appendPoints() adds, never replaces), coloured by
// height (viridis, adjustable range), by dose rate (cloud_dose.h: the rate measured nearest each
// point, inferno ramp, adjustable range, grey where no sample lies within reach; the path is
// coloured the same way), by a per-point label (categorical: each point carries a small label
// index, the owner gives the palette — a colour and a name per label, for a legend) or flat; the
// current LiDAR scan (replaced on each setScan()); the vehicle (a heading arrow) and its path;
// picked points and the measure line; a route (route.h: a polyline through its corners with the
// target as a large point — proposed and abandoned dashed, flying solid, the map's colours);
// uncertainty ellipsoids as wireframes (cloud_ellipsoid.h); labelled markers (cloud_markers.h) in
// named sets the owner replaces or clears, painted over the rendered frame and never decimated.
// Depth cue: eye-dome lighting (vtkEDLShading), on by default. Camera: presets plan / side /
// perspective (cloud_camera.h) and free orbit with the mouse:
//   left drag: orbit about the focal point; right drag or wheel: zoom; middle drag or Shift +
//   left drag: pan; a left click without drag: pick the point under the cursor; with Ctrl held,
//   the second of a pair of picks → measured(). Escape clears picks.
// Level of detail (cloud_lod.h, cloud_motion.h): the cloud is stored and uploaded in chunks of
// kLodChunkPoints, each once (appending re-uploads only the last, growing chunk), drawn in an
// order in which every prefix is a uniform subsample. While the camera moves (a drag, or within
// 300 ms of a wheel step) each chunk draws only a prefix — interactivePointBudget() points in all,
// adapted frame by frame to hold InteractiveQuality::budget.target_frame_ms — and, by default,
// without eye-dome lighting; when it rests, the refined frame draws with full quality as many
// points as are predicted to render within InteractiveQuality::still_frame_ms (every point on any
// GPU; a uniform subsample of 5·10⁶ on a software renderer, which would otherwise block the GUI
// for 7–12 s per frame) — stillPointCount() of pointCount(). The prediction is the measured cost
// per point of the last frame that drew at least kStillProbePoints; until one was measured, the
// refined frame draws at most budget.initial_points, then refines once with the measurement.
// Picking always uses every point. lastFrame() says what each frame cost.
// The rates come from the owner (setDoseField()): a flight log's dosimeter samples, or live the
// TEL `dose`/`dose_seq` samples placed at the TEL position (app/src/inspector_feed.cpp).
//
// Units: metres, world frame (x forward at take-off, y left, z up), yaw in radians. Points are
// stored once, in chunks: float xyz, height and dose scalars, a one-byte label and one vertex
// cell each (≈ 37 B a point, 185 MB for 5·10⁶), plus VTK's mapped colours and the GL buffers (≈ 20
// B a point). GUI thread only. Needs a desktop OpenGL context: under tests use Xvfb
// (QT_QPA_PLATFORM=xcb); Qt's offscreen platform cannot create one.
#pragma once

#include <QColor>
#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QPoint>
#include <QString>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "kestrel/widgets/cloud_camera.h"
#include "kestrel/widgets/cloud_dose.h"
#include "kestrel/widgets/cloud_ellipsoid.h"
#include "kestrel/widgets/cloud_lod.h"
#include "kestrel/widgets/cloud_markers.h"
#include "kestrel/widgets/cloud_motion.h"
#include "kestrel/widgets/cloud_pick.h"
#include "kestrel/widgets/route.h"

namespace kestrel::widgets {

using CloudPoint = std::array<float, 3>;  // x, y, z in metres

class CloudView : public QOpenGLWidget {
    Q_OBJECT
  public:
    enum class ColourMode { Height, Flat, Dose, Label };

    // Label mode's palette: entry k colours the points whose label is k.
    struct LabelClass {
        QColor colour;
        QString name;  // for the owner's legend; the view does not draw it
    };
    // Colour of points whose label has no palette entry.
    static constexpr QRgb kUnlabelledRgb = 0xff737373;

    static constexpr double kPathMinStepM = 0.05;  // a path vertex after ≥ 5 cm of motion
    static constexpr double kPickRadiusPx = 6;     // how near the cursor a point must lie
    static constexpr int kClickSlopPx = 4;         // a press+release within this is a click

    // How the moving camera trades quality for frame rate.
    struct InteractiveQuality {
        bool adaptive_budget = true;    // false: the budget stays budget.initial_points
        bool edl_while_moving = false;  // eye-dome lighting also while moving (if it is on)
        // Fraction (0.25…1) of the widget's pixels per axis VTK renders while moving; the frame
        // is scaled up when blitted (points look coarser, every per-pixel cost shrinks).
        double moving_render_scale = 1.0;
        FrameBudgetConfig budget;
        // At rest: the refined frame draws what is predicted to render within this many ms
        // (<= 0 or not finite: always every point, however long the frame blocks the GUI).
        double still_frame_ms = 1500;
    };
    // Frames drawing at least this many points measure the cost per point for the refined frame.
    static constexpr std::size_t kStillProbePoints = 100'000;

    // What one frame cost (milliseconds of wall time on the GUI thread).
    struct FrameStats {
        bool moving = false;                      // drawn with the interactive level of detail
        bool edl = false;                         // with eye-dome lighting
        std::size_t drawn = 0;                    // cloud points drawn
        int render_width = 0, render_height = 0;  // VTK's framebuffer, device pixels
        double render_ms = 0;  // VTK's Render() (incl. uploads of modified chunks)
        double blit_ms = 0;    // VTK's framebuffer into the widget's, alpha forced to 1
        double frame_ms = 0;   // paintGL start → Qt reports the frame swapped
    };

    explicit CloudView(QWidget* parent = nullptr);
    ~CloudView() override;

    // --- the cloud ---
    void appendPoints(const std::vector<CloudPoint>& points);  // every point's label is 0
    // With one label per point (Label mode's palette index); false, nothing added, when the
    // sizes differ. A non-finite point is left out with its label.
    bool appendPoints(const std::vector<CloudPoint>& points,
                      const std::vector<std::uint8_t>& labels);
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
    // The route to show (metres, world frame); nullopt removes it.
    void setRoute(std::optional<Route> route);
    const std::optional<Route>& route() const { return route_; }
    // Line segments the route's actor holds now (dashes count one each), for tests.
    std::size_t routeSegmentCount() const;
    // Uncertainty ellipsoids (cloud_ellipsoid.h) as wireframes in one colour, replacing the
    // previous ones (an empty list removes them).
    void setEllipsoids(std::vector<CloudEllipsoid> ellipsoids, const QColor& colour);
    const std::vector<CloudEllipsoid>& ellipsoids() const { return ellipsoids_; }
    std::size_t ellipsoidSegmentCount() const;  // line segments drawn now, for tests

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
    // Label mode: the palette (index = label, at most 256 entries; further ones are ignored).
    // Labels without an entry are drawn kUnlabelledRgb.
    void setLabelPalette(const std::vector<LabelClass>& palette);
    const std::vector<LabelClass>& labelPalette() const { return label_palette_; }
    // Label of stored point i (0 beyond the cloud), for tests and readouts.
    std::uint8_t pointLabel(std::size_t i) const;
    void setPointSize(double pixels);  // clamped to [1, 20]
    double pointSize() const { return point_size_; }
    void setEyeDomeLighting(bool on);
    bool eyeDomeLighting() const { return edl_; }
    void setBackground(const QColor& colour);
    // Level of detail while the camera moves (see above).
    void setInteractiveQuality(const InteractiveQuality& quality);
    const InteractiveQuality& interactiveQuality() const { return quality_; }
    // A fixed budget (>= 1 point) for the moving camera: adaptation off.
    void setInteractivePointBudget(std::size_t points);
    std::size_t interactivePointBudget() const { return budget_.budget(); }
    // True while the camera is being moved (set by the mouse handlers; owners and benchmarks
    // may hold it too): only the level of detail is drawn. Off: the next frame is refined.
    void setInteracting(bool on);
    bool interacting() const;
    std::size_t drawnPointCount() const;  // what the next frame draws of the cloud
    std::size_t stillPointCount() const;  // what a refined frame at rest draws now (see above)
    // The latest frame swapped. With profiling on, glFinish() after the render and after the
    // blit make render_ms and blit_ms the GPU's time too (slower frames; for benchmarks).
    const FrameStats& lastFrame() const { return last_frame_; }
    void setFrameProfiling(bool on) { profiling_ = on; }

    // --- markers (cloud_markers.h): named sets, each replaced or cleared as a whole ---
    // Replaces set `name` (an empty list removes it). Sets are drawn in name order, then by
    // placeMarkers()'s order within the whole.
    void setMarkers(const QString& name, std::vector<CloudMarker> markers);
    void addMarker(const QString& name, const CloudMarker& marker);
    void clearMarkers(const QString& name);
    void clearAllMarkers();
    std::vector<CloudMarker> markers(const QString& name) const;
    // Every set's markers, in name order (what the view draws).
    std::vector<CloudMarker> allMarkers() const;
    // Where the current camera puts them in the widget (logical pixels), as the next frame
    // draws them; indices into allMarkers().
    std::vector<PlacedMarker> placedMarkers() const;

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
    // setDoseField() applied a new field (e.g. for an owner that ranges the colours on it).
    void doseFieldChanged();

  protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void resizeEvent(QResizeEvent* e) override;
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
    void applyColourMode();
    void paintMarkerOverlay();
    void onFrameSwapped();
    double nowMs() const;
    std::size_t classesToDraw(bool moving) const;
    std::size_t stillClasses() const;  // the refined frame's level of detail

    std::unique_ptr<Vtk> vtk_;
    CloudBounds bounds_;
    CameraPose camera_;
    bool camera_set_ = false;  // until the user or owner sets one, presets follow the bounds
    bool gl_failed_ = false;   // no OpenGL context could be made here: no further tries
    ColourMode colour_mode_ = ColourMode::Height;
    double height_low_ = 0, height_high_ = 3;
    DoseField dose_field_;
    double dose_low_ = 0, dose_high_ = 10;
    std::vector<LabelClass> label_palette_;
    std::map<QString, std::vector<CloudMarker>> marker_sets_;
    std::vector<CloudEllipsoid> ellipsoids_;
    double point_size_ = 2;
    bool edl_ = true;
    InteractiveQuality quality_;
    FrameBudget budget_;
    CameraMotion motion_;
    class QTimer* rest_timer_ = nullptr;  // draws the refined frame when a step's motion ends
    QElapsedTimer clock_;                 // frame timing and motion (monotonic)
    FrameStats pending_frame_, last_frame_;
    double ms_per_point_ = 0;  // render ms per point of the last large frame; 0: not measured
    double frame_start_ms_ = 0;
    bool frame_pending_ = false;
    bool profiling_ = false;
    std::vector<Eigen::Vector3d> path_;
    std::optional<Route> route_;
    std::vector<Eigen::Vector3d> picks_;  // at most two
    QPoint press_pos_, last_pos_;
    Qt::MouseButton drag_button_ = Qt::NoButton;
    bool dragged_ = false;
};

}  // namespace kestrel::widgets
