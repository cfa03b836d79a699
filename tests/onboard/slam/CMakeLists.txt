# kestrel_slam: projection maths (also against the simulator's LiDAR), both SLAM engines on
# synthetic clouds, the voxel map's bounds, the CARMEN parsers, the relation metric, and a short
# prefix of the Intel log when ../shared is there.
kestrel_add_gtest(slam_test
    SOURCES
        projection_test.cpp
        synthetic_clouds.cpp
        kestrel_icp_test.cpp
        thesis_rules_test.cpp
        voxel_map_test.cpp
        carmen_test.cpp
        relations_test.cpp
        intel_prefix_test.cpp
    LIBS kestrel::slam kestrel::sim_env
    TIMEOUT 60)
target_compile_definitions(slam_test PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}")
