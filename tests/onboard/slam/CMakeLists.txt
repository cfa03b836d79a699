# kestrel_slam: projection maths (also against the simulator's LiDAR), both SLAM engines on
# synthetic clouds, the voxel map's bounds, loop closure on synthetic 2D worlds, the CARMEN parsers, the relation metric, and a short
# prefix of the Intel log when ../shared is there.
kestrel_add_gtest(slam_test
    SOURCES
        projection_test.cpp
        obstacle_memory_test.cpp
        synthetic_clouds.cpp
        kestrel_icp_test.cpp
        imu_prior_test.cpp
        thesis_rules_test.cpp
        voxel_map_test.cpp
        carmen_test.cpp
        relations_test.cpp
        intel_prefix_test.cpp
        loop_closure_test.cpp
    LIBS kestrel::slam kestrel::sim_env
    TIMEOUT 60)
target_compile_definitions(slam_test PRIVATE KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}")

# kestrel-tool bench-slam, slam-eval --sim and postprocess, their command functions compiled in (like the diff
# command's test). The postprocess test flies a short mission with kestrel-onboard for its log.
if(TARGET kestrel_tool_pcl)
    set(tool_src ${PROJECT_SOURCE_DIR}/onboard/tool/src)
    kestrel_add_gtest(bench_slam_tool_test
        SOURCES bench_slam_tool_test.cpp ${tool_src}/bench_slam.cpp ${tool_src}/slam_eval.cpp
                ${tool_src}/slam_eval_flight.cpp ${tool_src}/slam_eval_log.cpp
                ${tool_src}/arguments.cpp ${tool_src}/command_line.cpp
        LIBS kestrel_tool_pcl kestrel::slam kestrel::sim kestrel::sim_env kestrel::control
             kestrel::blackbox_format kestrel::blackbox_raw kestrel::onboard_json kestrel::cli
        TIMEOUT 120)
    target_include_directories(bench_slam_tool_test PRIVATE ${tool_src})
    target_compile_definitions(bench_slam_tool_test PRIVATE
        KESTREL_SHARED_DIR="${KESTREL_SHARED_DIR}")
    if(TARGET kestrel-onboard AND TARGET kestrel::cloud)
        kestrel_add_gtest(postprocess_tool_test
            SOURCES postprocess_tool_test.cpp ${tool_src}/postprocess.cpp ${tool_src}/arguments.cpp
                    ${tool_src}/command_line.cpp
            LIBS kestrel_tool_pcl kestrel_tool_reprocess kestrel::slam kestrel::blackbox_format
                 kestrel::cloud
                 kestrel::control kestrel::cli
            TIMEOUT 180)
        target_include_directories(postprocess_tool_test PRIVATE ${tool_src})
        target_compile_definitions(postprocess_tool_test PRIVATE
            KESTREL_ONBOARD="$<TARGET_FILE:kestrel-onboard>")
        add_dependencies(postprocess_tool_test kestrel-onboard)
        # Issue 23 §4: the seed's mission (arena, seed 2, honest sensors) flown, post-processed with
        # and without the smoothing, measured against the scenario's true surfaces
        # (kestrel-tool cloud-accuracy).
        kestrel_add_gtest(cloud_accuracy_flight_test
            SOURCES cloud_accuracy_flight_test.cpp ${tool_src}/postprocess.cpp
                    ${tool_src}/cloud_accuracy_command.cpp ${tool_src}/arguments.cpp
                    ${tool_src}/command_line.cpp
            LIBS kestrel_tool_pcl kestrel_tool_reprocess kestrel::slam kestrel::blackbox_format kestrel::cloud
                 kestrel::control kestrel::sim_env kestrel::protocol kestrel::onboard_json
                 kestrel::cli
            TIMEOUT 900)  # two dense postprocess runs of a 137 s flight: ≈ 6 min, more under load
        target_include_directories(cloud_accuracy_flight_test PRIVATE ${tool_src})
        target_compile_definitions(cloud_accuracy_flight_test PRIVATE
            KESTREL_ONBOARD="$<TARGET_FILE:kestrel-onboard>"
            KESTREL_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/resources/missions")
        add_dependencies(cloud_accuracy_flight_test kestrel-onboard)
    endif()
endif()
