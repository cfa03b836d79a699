#include "kestrel/slam/thesis_slam.h"

#include <chrono>
#include <cmath>
#include <flann/flann.hpp>

namespace kestrel::slam {

struct ThesisSlam::Index {
    flann::Matrix<float> data;
    flann::Index<flann::L2<float>> index;
    Index(std::vector<float>& points, int trees)
        : data(points.data(), points.size() / 3, 3), index(data, flann::KDTreeIndexParams(trees)) {
        index.buildIndex();
    }
};

ThesisSlam::ThesisSlam(SlamConfig config) : config_(std::move(config)) {}
ThesisSlam::~ThesisSlam() = default;

std::size_t ThesisSlam::mapSize() const {
    return world_.size() / 3;
}

PointCloud ThesisSlam::mapPoints() const {
    PointCloud out;
    out.reserve(mapSize());
    for (std::size_t i = 0; i + 2 < world_.size(); i += 3)
        out.emplace_back(world_[i], world_[i + 1], world_[i + 2]);
    return out;
}

std::size_t ThesisSlam::mapBytes() const {
    return world_.capacity() * sizeof(float) +
           (index_ ? static_cast<std::size_t>(index_->index.usedMemory()) : 0);
}

void ThesisSlam::reset() {
    index_.reset();
    world_.clear();
    abs_t_.setZero();
    t_.setZero();
    last_insert_xy_.setZero();
    last_insert_height_ = 0;
    has_world_ = false;
}

namespace {

double distance2d(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {  // the seed ignores z
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace

SlamFix ThesisSlam::process(const ScanInput& input) {
    const auto start = std::chrono::steady_clock::now();
    const ThesisConfig& c = config_.thesis;
    SlamFix fix;
    fix.t = input.t;
    fix.yaw = input.heading;

    const PointCloud body = input.body_points.empty()
                                ? scanToBody(input.scan, config_.projection, c.point_step)
                                : input.body_points;
    // Step 1: rotated by the orientation sensor, the height input in z.
    const double z = input.height;
    const PointCloud pts =
        bodyToWorldPoints(body, input.roll, input.pitch, input.heading, Eigen::Vector3d(0, 0, z));
    fix.scan_points = static_cast<int>(pts.size());
    const auto finish = [&](SlamFix& f) {
        f.x = abs_t_.x();
        f.y = abs_t_.y();
        f.z = z;
        f.map_points = mapSize();
        f.time_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        return f;
    };
    if (pts.empty()) return finish(fix);

    if (!has_world_) {  // setAnchor(): the first scan is the world; absolutet = 0
        abs_t_.setZero();
        for (const auto& p : pts)
            world_.insert(world_.end(), {p.x(), p.y(), p.z()});
        index_ = std::make_unique<Index>(world_, c.kdtree_trees);
        has_world_ = true;
        last_insert_xy_.setZero();
        last_insert_height_ = 0;  // the seed's lastscanheight starts at 0, not at the height
        fix.accepted = true;
        fix.inserted = true;
        return finish(fix);
    }

    // Step 2: t += absolutet; the scan starts there.
    const std::size_t n = pts.size();
    std::vector<float> scan(3 * n);
    t_ += abs_t_;
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k)
            scan[3 * i + k] = pts[i][k] + static_cast<float>(t_[k]);
    const Eigen::Vector3d initial = abs_t_;

    std::vector<int> nn(n);
    std::vector<float> dists(n);
    flann::Matrix<float> query(scan.data(), n, 3);
    flann::Matrix<int> nn_m(nn.data(), n, 1);
    flann::Matrix<float> dist_m(dists.data(), n, 1);
    const flann::SearchParams search(c.kdtree_checks);

    const auto error = [&] {  // calcerrorFunction(): mean squared distance, with the seed's t
        double sum = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const float* w = &world_[3 * static_cast<std::size_t>(nn[i])];
            for (int k = 0; k < 3; ++k) {
                const double d = scan[3 * i + k] - (w[k] + t_[k]);
                sum += d * d;
            }
        }
        return sum / static_cast<double>(n);
    };

    double error_before = 0.000001;
    bool skip = false;
    for (int it = 0; it < c.iterations; ++it) {
        // Step 3: nearest neighbours, best translation (t.z = 0), move, jump check, accumulate.
        index_->index.knnSearch(query, nn_m, dist_m, 1, search);
        Eigen::Vector3d cm = Eigen::Vector3d::Zero(), cd = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < n; ++i) {
            const float* w = &world_[3 * static_cast<std::size_t>(nn[i])];
            for (int k = 0; k < 3; ++k) {
                cd[k] += scan[3 * i + k];
                cm[k] += w[k];
            }
        }
        t_ = (cm - cd) / static_cast<double>(n);
        t_.z() = 0;
        if (it == 0) error_before = error();
        for (std::size_t i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k)
                scan[3 * i + k] += static_cast<float>(t_[k]);
        fix.iterations = it + 1;
        if (distance2d(abs_t_, initial) > c.max_jump) {
            abs_t_ = initial;  // rollbackabsT()
            skip = true;
            break;
        }
        abs_t_ += t_;  // acceptmove()
    }
    // Step 4: before/after error ratio.
    const double error_after = error();
    const double ratio = error_after / error_before;
    if (ratio < 0.0 || ratio > c.max_error_ratio) skip = true;
    fix.rms = std::sqrt(error_after);
    fix.correspondences = static_cast<int>(n);
    if (skip) return finish(fix);

    fix.accepted = true;
    fix.inlier_ratio = 1.0;
    // Step 5: applytransform() once more, then insert on enough movement and rebuild the index.
    for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 3; ++k)
            scan[3 * i + k] += static_cast<float>(t_[k]);
    const Eigen::Vector2d xy = abs_t_.head<2>();
    if ((xy - last_insert_xy_).norm() > c.insert_lateral ||
        std::abs(z - last_insert_height_) > c.insert_height) {
        last_insert_xy_ = xy;
        last_insert_height_ = z;
        const auto insert_start = std::chrono::steady_clock::now();
        world_.insert(world_.end(), scan.begin(), scan.end());
        index_ = std::make_unique<Index>(world_, c.kdtree_trees);
        fix.inserted = true;
        fix.insert_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                                  insert_start)
                            .count();
    }
    return finish(fix);
}

}  // namespace kestrel::slam
