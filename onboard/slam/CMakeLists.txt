# kestrel_slam: scan projection, the SLAM engines (`thesis`: the seed's ICP, faithfully;
# `kestrel`: x-y-yaw Gauss-Newton ICP against a bounded voxel hash map), the CARMEN log parser and
# the relation metric of Kümmerle et al. 2009, and loop closure (submaps, branch-and-bound search,
# a Ceres pose graph). Pure: no file or network I/O, no threads, no Qt.
# FLANN (randomised kd-tree, used only by `thesis`) is linked PRIVATE; its headers need lz4.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(Ceres REQUIRED)
find_package(nanoflann REQUIRED)
pkg_check_modules(KESTREL_LZ4 REQUIRED IMPORTED_TARGET liblz4)

add_library(kestrel_slam STATIC
    src/projection.cpp
    src/obstacle_memory.cpp
    src/surface_fit.cpp
    src/voxel_map.cpp
    src/thesis_slam.cpp
    src/kestrel_slam.cpp
    src/kestrel_slam_predict.cpp
    src/kestrel_slam_register.cpp
    src/imu_velocity.cpp
    src/make_slam.cpp
    src/slam_config.cpp
    src/carmen.cpp
    src/carmen_eval.cpp
    src/pose_graph.cpp
    src/submap_grid.cpp
    src/correlative_matcher.cpp
    src/loop_refine.cpp
    src/loop_closure.cpp
)
add_library(kestrel::slam ALIAS kestrel_slam)
target_include_directories(kestrel_slam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(kestrel_slam PUBLIC kestrel::sensors Eigen3::Eigen PRIVATE PkgConfig::KESTREL_LZ4 Ceres::ceres nanoflann::nanoflann)
set_target_properties(kestrel_slam PROPERTIES POSITION_INDEPENDENT_CODE ON)
kestrel_warnings(kestrel_slam)
