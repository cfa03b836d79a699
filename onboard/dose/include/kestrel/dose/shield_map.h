// ShieldMap: where the mapped geometry can shield a radiation source, as a 2.5D column map built
// from the flight's LiDAR returns (world frame, metres).
//
// A planar LiDAR flown at one height sees each surface only in a thin band around its scan
// plane, so a 3D voxel map would have no surface where a ray from a low source to the vehicle
// actually passes. The map therefore keeps, per plan-view cell (`cell_m` square), the number of
// returns and the highest return seen, and assumes every surface stands on the floor: a cell
// with at least `min_hits` returns is solid from `floor_z` up to its highest return + half a
// cell (the column assumption; overhanging geometry — a gantry, a pipe on a wall — is not
// modelled above or below what was seen). A cell never hit is free.
//
// crossings(a, b) counts the surfaces the straight segment a→b passes through: each run of
// consecutive solid cells (along the segment's 4-connected plan-view traversal, Amanatides &
// Woo, at the segment's height in each cell) is one surface. A LiDAR sees the faces of a solid
// object, never its inside, so a solid wall seen from both sides gives two runs and a thin sheet
// one — the counting rule the simulator's dosimeter uses (sim/dosimeter_model.h); a face never
// seen (the far side of a drum) gives none. An object low enough for the LiDAR to see its top
// (a drum's lid) is a filled disk of cells: a run through it at least `solid_run_m` long counts
// two (in and out), unless the segment starts or ends inside it (a source in a drum: one). An
// 8-connected line of solid cells stops every 4-connected traversal, so a surface mapped as a
// diagonal staircase does not leak.
//
// Pure: no I/O, no threads; not thread-safe for insert(), const methods may be called
// concurrently.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace kestrel::dose {

struct ShieldMapConfig {
    double cell_m = 0.05;  // m, plan-view cell size (two drums 0.1 m apart stay two)
    int min_hits = 3;      // returns before a cell counts as a surface (a stray echo does not)
    double floor_z = 0.0;  // m, world z of the floor every surface is assumed to stand on
    // m; returns lower than this above the floor are taken as the floor itself (a tilted scan
    // reaches it 15-30 m away, its height off by the attitude's error times the range) and left
    // out, so that the floor never reads as a surface in front of a low source.
    double floor_clearance = 0.25;
    // m in plan; a run of solid cells at least this long that the segment passes through (neither
    // starting nor ending in it) is a solid object seen from above, two surfaces; shorter, one
    // face (a face smeared by pose noise is 0.1-0.3 m). 0: every run is one surface.
    double solid_run_m = 0.35;
};

class ShieldMap {
  public:
    explicit ShieldMap(ShieldMapConfig config = {});

    // One LiDAR return, world frame (m). Non-finite points and floor returns are ignored.
    void insert(const Eigen::Vector3d& point);

    // Number of surfaces (runs of solid cells at the segment's height) between a and b.
    int crossings(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

    // The cell at plan-view point (x, y) is a surface covering height z.
    bool solidAt(double x, double y, double z) const;

    std::size_t solidCells() const;  // cells with at least min_hits returns
    // Each solid cell as (x, y of its centre, its top), m: what the fit takes as shielding.
    std::vector<Eigen::Vector3d> solidColumns() const;
    // Plan-view bounds of the solid cells and the highest column top (m); false when empty.
    bool bounds(Eigen::Vector3d& min, Eigen::Vector3d& max) const;
    const ShieldMapConfig& config() const { return config_; }

  private:
    struct Cell {
        std::uint32_t hits = 0;
        float top = 0;  // m, highest return
    };
    static std::uint64_t key(std::int64_t ix, std::int64_t iy);
    const Cell* solidCell(std::int64_t ix, std::int64_t iy) const;

    ShieldMapConfig config_;
    std::unordered_map<std::uint64_t, Cell> cells_;
};

}  // namespace kestrel::dose
