// The station's map export (widgets/cloud_file.h: PLY, PCD, written without PCL) read back by
// PCL's own readers — what CloudCompare and the PCL tools open — point for point (PLY, PCD, and
// the header-less .xyz text through PCL's ASCIIReader).
#include <gtest/gtest.h>

#include <filesystem>

#include "kestrel/cloud/cloud_io.h"
#include "kestrel/widgets/cloud_file.h"

using namespace kestrel;

TEST(CloudExport, StationPlyAndPcdReadBackByPclIdentically) {
    const auto dir = std::filesystem::temp_directory_path() / "kestrel_cloud_export_pcl";
    std::filesystem::create_directories(dir);
    std::vector<std::array<float, 3>> pts;
    for (int i = 0; i < 1000; ++i)
        pts.push_back({0.001f * float(i) - 0.37f, 12.5f - 0.03f * float(i), 0.1f * float(i % 31)});
    for (const auto& [name, format] : {std::pair{"m.ply", widgets::CloudFormat::Ply},
                                       std::pair{"m.pcd", widgets::CloudFormat::Pcd},
                                       std::pair{"m.xyz", widgets::CloudFormat::Xyz}}) {
        const std::string path = (dir / name).string();
        std::string error;
        ASSERT_TRUE(widgets::writeCloud(path, format, pts, &error)) << error;
        const auto back = cloud::loadCloud(path, &error);
        ASSERT_TRUE(back) << error;
        EXPECT_EQ(*back, pts) << name;
    }
    std::filesystem::remove_all(dir);
}
