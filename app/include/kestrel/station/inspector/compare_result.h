// The result of comparing two inspections (issue 8 §5) as the station sees it: what
// `kestrel-tool diff A B … --json` prints (onboard/tool/src/diff_command.h) read back, the
// command line the Compare inspections window runs, the clusters as CSV, and the small geometry
// the window needs (B moved by a B→A transform, a cluster's points picked out of a change set).
// The station never links the comparison itself (PCL drags Qt 5 in — TOOLCHAIN.md): it runs the
// tool as a child process (tool_job.h) and reads this.
// Units: metres, degrees where a name says so; A's frame (the reference cloud). Pure (Qt Core
// only), any thread.
#pragma once

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <array>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace kestrel::station {

using ComparePoint = std::array<float, 3>;  // x, y, z, metres

struct CompareCluster {
    // NotObserved (logs only): a surface one flight saw where the other never looked — no change.
    enum class Kind { Appeared, Disappeared, NotObserved } kind = Kind::Appeared;
    qint64 points = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  // extent of its bounds, m
    Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
};

// An object that moved: the disappeared cluster where it was and the appeared one where it is
// (indices into CompareResult::clusters; the tool pairs them by shape, cluster_moves.h).
struct CompareMove {
    int from = 0, to = 0;
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // centroid to centroid, m
};

struct CompareResult {
    Eigen::Matrix4d b_to_a = Eigen::Matrix4d::Identity();  // applied to B
    // ICP's mean squared correspondence distance; NaN without alignment (the tool's null).
    double fitness_m2 = std::numeric_limits<double>::quiet_NaN();
    bool converged = true;
    qint64 appeared_points = 0, disappeared_points = 0;
    // Two flight logs compared: every change was checked against the other flight's beams, and
    // not_observed_points were seen by one flight only (the tool's null without logs: false, 0).
    bool visibility_checked = false;
    qint64 not_observed_points = 0;
    std::vector<CompareCluster> clusters;  // largest first, as the tool lists them
    std::vector<CompareMove> moves;

    // The move cluster `index` belongs to (as its start or its end), if any.
    const CompareMove* moveOf(int index) const;

    Eigen::Vector3d translation() const { return b_to_a.topRightCorner<3, 1>(); }
    double yawDeg() const;  // the turn about z of b_to_a
};

// Reads the tool's --json object. nullopt with *error naming what is missing or malformed (not
// JSON, a field absent or of the wrong type, a transform that is not 16 finite numbers, an
// unknown cluster kind, a move whose indices are not a disappeared then an appeared cluster).
std::optional<CompareResult> parseDiffJson(const QByteArray& json, QString* error);

// A black-box flight log (.kbb), which the tool compares with visibility (not a cloud file).
bool isFlightLog(const QString& path);

// What the window asks of the comparison.
struct CompareRequest {
    // Cloud files (.ply, .pcd or .xyz: what the tool reads), or two flight logs (.kbb).
    QString a, b;
    bool logs() const { return isFlightLog(a) && isFlightLog(b); }
    double threshold_m = 0.10;
    // Quick manual initial alignment (turn B by yaw about z, then shift); nullopt: automatic.
    struct Init {
        double x = 0, y = 0, z = 0, yaw_deg = 0;
    };
    std::optional<Init> init;
};
// File names the run writes in its output folder.
inline constexpr char kDifferencesPly[] = "differences.ply";
inline constexpr char kDifferencesPcd[] = "differences.pcd";
inline constexpr char kAppearedPcd[] = "appeared.pcd";
inline constexpr char kDisappearedPcd[] = "disappeared.pcd";
inline constexpr char kNotObservedPcd[] = "not_observed.pcd";
// `diff A B -o DIR/differences.ply -o DIR/differences.pcd --appeared DIR/appeared.pcd
//  --disappeared DIR/disappeared.pcd [--not-observed DIR/not_observed.pcd: logs]
//  --threshold T [--init X,Y,Z,YAW] --json --progress`.
QStringList diffArguments(const CompareRequest& request, const QString& out_dir);

// The clusters, one CSV row each after a header:
// `number,kind,points,centre_x,centre_y,centre_z,size_x,size_y,size_z,min_x,min_y,min_z,max_x,
// max_y,max_z,moved_with,moved_m` (metres, A's frame, millimetre resolution; number counts from
// 1 as the window's table; kind appeared, disappeared or not_observed; moved_with: the number of
// the other cluster of a move, and moved_m the distance between their centres, both empty for a
// cluster that is not part of one).
QByteArray clustersCsv(const CompareResult& result);

// The B→A transform applied to each point.
std::vector<ComparePoint> transformed(const std::vector<ComparePoint>& points,
                                      const Eigen::Matrix4d& b_to_a);
// B→A as "turn B by yaw_deg about z (anticlockwise seen from above), then shift it by (x, y, z)"
// — what the tool's --init builds, for showing the operator's guess before the run.
Eigen::Matrix4d manualTransform(const CompareRequest::Init& init);
// The points of `set` (those of one kind) within the cluster's bounds, widened by `margin_m`.
std::vector<ComparePoint> pointsInCluster(const std::vector<ComparePoint>& set,
                                          const CompareCluster& cluster, double margin_m);

}  // namespace kestrel::station
