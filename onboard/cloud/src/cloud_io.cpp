#include "kestrel/cloud/cloud_io.h"

#include <pcl/conversions.h>
#include <pcl/io/ascii_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace kestrel::cloud {

namespace {

std::string extension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

}  // namespace

std::optional<Points> loadCloud(const std::string& path, std::string* error) {
    const std::string ext = extension(path);
    auto fail = [&](const std::string& why) -> std::optional<Points> {
        if (error) *error = path + ": " + why;
        return std::nullopt;
    };
    if (ext != ".ply" && ext != ".pcd" && ext != ".xyz")
        return fail("unknown cloud format (expected .ply, .pcd or .xyz)");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return fail("no such file");
    pcl::PointCloud<pcl::PointXYZ> cloud;
    int rc = 0;
    if (ext == ".xyz") {
        // Plain `x y z` lines (no header: PCL's ASCIIReader would read one as a point).
        pcl::ASCIIReader reader;
        reader.setExtension(".xyz");
        reader.setInputFields<pcl::PointXYZ>();
        pcl::PCLPointCloud2 blob;
        Eigen::Vector4f origin;
        Eigen::Quaternionf orientation;
        int version = 0;
        rc = reader.read(path, blob, origin, orientation, version);
        if (rc >= 0) pcl::fromPCLPointCloud2(blob, cloud);
    } else {
        rc = ext == ".ply" ? pcl::io::loadPLYFile(path, cloud) : pcl::io::loadPCDFile(path, cloud);
    }
    if (rc < 0) return fail("not a readable " + ext.substr(1) + " point cloud");
    Points out;
    out.reserve(cloud.size());
    for (const auto& p : cloud.points)
        if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
            out.push_back({p.x, p.y, p.z});
    if (out.empty()) return fail("the cloud has no points");
    return out;
}

bool saveLabelledCloud(const std::string& path, const Points& points,
                       const std::vector<std::uint32_t>& labels, std::string* error) {
    const std::string ext = extension(path);
    if (ext != ".ply" && ext != ".pcd") {
        if (error) *error = path + ": unknown cloud format (expected .ply or .pcd)";
        return false;
    }
    if (labels.size() != points.size()) {
        if (error) *error = path + ": one label per point expected";
        return false;
    }
    pcl::PointCloud<pcl::PointXYZL> cloud;
    cloud.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        cloud[i].x = points[i][0];
        cloud[i].y = points[i][1];
        cloud[i].z = points[i][2];
        cloud[i].label = labels[i];
    }
    cloud.width = static_cast<std::uint32_t>(points.size());
    cloud.height = 1;
    cloud.is_dense = true;
    // PCL cannot write an empty cloud; an empty difference is still a valid answer, so write the
    // header by hand in that case.
    int rc = 0;
    if (points.empty()) {
        std::ofstream out(path, std::ios::trunc);
        if (ext == ".ply") {
            out << "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                   "property float z\nproperty uint label\nend_header\n";
        } else {
            out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z label\n"
                   "SIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 0\nHEIGHT 1\n"
                   "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n";
        }
        rc = out ? 0 : -1;
    } else {
        rc = ext == ".ply" ? pcl::io::savePLYFileBinary(path, cloud)
                           : pcl::io::savePCDFileBinary(path, cloud);
    }
    if (rc < 0) {
        if (error) *error = "cannot write " + path;
        return false;
    }
    return true;
}

}  // namespace kestrel::cloud
