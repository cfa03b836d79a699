// Geometric primitives of the simulated environment. Each answers four questions exactly:
// where a ray first meets its surface, whether a sphere overlaps it, how far a point is from its
// surface, and its axis-aligned bounds.
//
// Units: metres and radians, world frame (z up). Shapes are immutable after construction and safe
// to query from any thread. Rays are origin + t * dir with dir of unit length; intersect() reports
// the smallest t in (t_min, t_max] at which the ray meets the shape's surface — for solids that
// is the entry point, or the exit point when the origin is inside. The normal is a unit normal of
// the surface at the hit, with either orientation (the World turns it towards the ray's origin).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

namespace kestrel::sim {

struct ShapeHit {
    double t = 0;
    Eigen::Vector3d normal;
};

class Shape {
  public:
    virtual ~Shape() = default;
    virtual std::optional<ShapeHit> intersect(const Eigen::Vector3d& origin,
                                              const Eigen::Vector3d& dir, double t_min,
                                              double t_max) const = 0;
    // True if any point of the shape (its solid, for solids; its surface, for sheets and
    // triangles) lies within `radius` of `center`.
    virtual bool overlapsSphere(const Eigen::Vector3d& center, double radius) const = 0;
    // Distance in m from `p` to the closest point of the shape's surface (>= 0). For a solid the
    // surface is its boundary, so a point inside is as far as the nearest face, not 0; a sheet or
    // triangle is its own surface. The surface lies inside aabb(), so the distance is at least
    // the point's distance to that box (what ShapeWorld's search prunes with).
    virtual double distanceToSurface(const Eigen::Vector3d& p) const = 0;
    virtual Eigen::AlignedBox3d aabb() const = 0;
};

// Solid box: `size` is the full extent along its own axes; it is turned by `yaw` about the
// vertical axis through `center`.
class Box final : public Shape {
  public:
    Box(const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw = 0);
    std::optional<ShapeHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                      double t_min, double t_max) const override;
    bool overlapsSphere(const Eigen::Vector3d& center, double radius) const override;
    double distanceToSurface(const Eigen::Vector3d& p) const override;
    Eigen::AlignedBox3d aabb() const override;

  private:
    Eigen::Vector3d center_, half_;
    double cos_yaw_, sin_yaw_;
};

// Vertical cylinder standing on `base` (centre of its bottom face). With inner_radius > 0 it is a
// hollow tube (the chimney): solid between inner and outer radius, open at both ends.
class Cylinder final : public Shape {
  public:
    Cylinder(const Eigen::Vector3d& base, double radius, double height, double inner_radius = 0);
    std::optional<ShapeHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                      double t_min, double t_max) const override;
    bool overlapsSphere(const Eigen::Vector3d& center, double radius) const override;
    double distanceToSurface(const Eigen::Vector3d& p) const override;
    Eigen::AlignedBox3d aabb() const override;

  private:
    Eigen::Vector3d base_;
    double radius_, height_, inner_;
};

// Zero-thickness rectangle (a bounded plane): `size` = (length along its x, width along its y).
// Its x axis is turned by `yaw` about z and tilted up by `tilt` (the +x edge rises), so a sloped
// plane is a rectangle with a tilt.
class Rectangle final : public Shape {
  public:
    Rectangle(const Eigen::Vector3d& center, const Eigen::Vector2d& size, double yaw = 0,
              double tilt = 0);
    std::optional<ShapeHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                      double t_min, double t_max) const override;
    bool overlapsSphere(const Eigen::Vector3d& center, double radius) const override;
    double distanceToSurface(const Eigen::Vector3d& p) const override;
    Eigen::AlignedBox3d aabb() const override;

  private:
    Eigen::Vector3d center_, u_, v_, n_;
    double half_u_, half_v_;
};

// Solid wedge (a ramp): footprint centred on `base`, size = (length along its x, width, height).
// Its top face rises from the floor at local x = -length/2 to `height` at +length/2, where a
// vertical face closes it. Turned by `yaw` about z.
class Wedge final : public Shape {
  public:
    Wedge(const Eigen::Vector3d& base, const Eigen::Vector3d& size, double yaw = 0);
    std::optional<ShapeHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                      double t_min, double t_max) const override;
    bool overlapsSphere(const Eigen::Vector3d& center, double radius) const override;
    double distanceToSurface(const Eigen::Vector3d& p) const override;
    Eigen::AlignedBox3d aabb() const override;

  private:
    struct Plane {
        Eigen::Vector3d n;  // outward unit normal
        double d;           // inside: n . p <= d
    };
    Plane planes_[5];
    Eigen::Vector3d vertices_[6];
    Eigen::AlignedBox3d box_;
};

// Capsule around the segment a-b: a thin cable, a pipe or a scaffold tube.
class Capsule final : public Shape {
  public:
    Capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
    std::optional<ShapeHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                      double t_min, double t_max) const override;
    bool overlapsSphere(const Eigen::Vector3d& center, double radius) const override;
    double distanceToSurface(const Eigen::Vector3d& p) const override;
    Eigen::AlignedBox3d aabb() const override;

  private:
    Eigen::Vector3d a_, b_;
    double radius_;
};

// One double-sided triangle (Möller–Trumbore), the element of loaded meshes.
class Triangle final : public Shape {
  public:
    Triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
    std::optional<ShapeHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                                      double t_min, double t_max) const override;
    bool overlapsSphere(const Eigen::Vector3d& center, double radius) const override;
    double distanceToSurface(const Eigen::Vector3d& p) const override;
    Eigen::AlignedBox3d aabb() const override;

  private:
    Eigen::Vector3d a_, b_, c_, normal_;
};

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace kestrel::sim
