// Cloud camera maths: the camera presets of the 3D cloud view (the seed's Figures 6.17–6.19: plan,
// side, perspective), free orbit / dolly / pan, and the pixel ⇄ world mapping that picking uses.
// Pure (no GL, no Qt, no VTK), any thread; CloudView applies a CameraPose to its VTK camera, and
// the GL test checks that VTK draws a point at the pixel projectToPixel() gives.
//
// Frames and units: world frame of the map (metres; x forward at take-off, y left, z up).
// Pixels: x to the right, y downwards, (0, 0) the top-left corner of the top-left pixel; a
// pixel's centre is at (i + 0.5, j + 0.5). Angles in degrees. The projection follows VTK's
// conventions: view_angle_deg is the full vertical field of view; parallel_scale is half the
// viewport's height in metres; aspect = width / height.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace kestrel::widgets {

// Axis-aligned bounds of a cloud; empty until a point is added.
struct CloudBounds {
    Eigen::Vector3d min{0, 0, 0}, max{0, 0, 0};
    bool empty = true;

    void add(const Eigen::Vector3d& p);
    Eigen::Vector3d center() const {
        return empty ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d((min + max) / 2);
    }
    // Radius of the bounding sphere; at least 1 m so an empty or single-point cloud gets a view.
    double radius() const;
};

enum class CameraPreset {
    Plan,         // looking straight down (-z), +x up the screen: the seed's plan view
    Side,         // looking along +y (from the -y side), z up: the seed's side elevation
    Perspective,  // from behind-left and above (azimuth -135° from +x, 35° elevation)
};

struct CameraPose {
    Eigen::Vector3d position{0, 0, 10};  // eye
    Eigen::Vector3d focal{0, 0, 0};      // looked-at point
    Eigen::Vector3d up{1, 0, 0};         // view-up, orthogonal to the view direction
    bool parallel = true;                // orthographic projection
    double view_angle_deg = 30;          // perspective: full vertical field of view
    double parallel_scale = 10;          // parallel: half the viewport height, m

    Eigen::Vector3d forward() const;  // unit, eye → focal
    Eigen::Vector3d right() const;    // unit, screen x
    Eigen::Vector3d upOrtho() const;  // unit, screen y (up), orthogonalised
};

// A preset that frames `bounds` in a viewport of the given aspect (width / height > 0), with a
// 10 % margin.
CameraPose presetPose(CameraPreset preset, const CloudBounds& bounds, double aspect);

struct Ray {
    Eigen::Vector3d origin;
    Eigen::Vector3d direction;  // unit
};

// The ray through pixel position (px, py) of a width × height viewport (both > 0): from the eye
// (perspective) or from the view plane through the eye (parallel).
Ray pixelRay(const CameraPose& pose, double px, double py, int width, int height);

// Where a world point lands in the viewport (pixel position, not rounded); nullopt when it lies
// behind the eye (perspective) or the camera is degenerate.
std::optional<Eigen::Vector2d> projectToPixel(const CameraPose& pose, const Eigen::Vector3d& p,
                                              int width, int height);

// Size of one pixel in metres at `depth` metres in front of the eye (along forward()).
double pixelSizeAt(const CameraPose& pose, double depth, int height);

// Free orbit about the focal point: azimuth turns about the world z axis (positive anticlockwise
// seen from above), elevation tilts towards the zenith; elevation is limited so the eye never
// passes over the pole (the view-up stays defined).
CameraPose orbit(const CameraPose& pose, double azimuth_deg, double elevation_deg);
// factor > 1 moves closer (perspective) or zooms in (parallel); factor <= 0 is ignored.
CameraPose dolly(const CameraPose& pose, double factor);
// Moves eye and focal so the scene follows the cursor by (dx, dy) pixels.
CameraPose pan(const CameraPose& pose, double dx_px, double dy_px, int width, int height);

}  // namespace kestrel::widgets
