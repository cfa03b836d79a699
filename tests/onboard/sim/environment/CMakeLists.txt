# kestrel_sim_env: geometry (ray casts, surface distances), meshes, scenario files, built-in
# scenarios, LiDAR model, and the kestrel-tool scan command's output.
kestrel_add_gtest(sim_env_test
    SOURCES
        geometry_test.cpp
        mesh_test.cpp
        scenario_parser_test.cpp
        builtin_scenarios_test.cpp
        lidar_test.cpp
        lidar_errors_test.cpp
        surface_distance_test.cpp
        tool_scan_test.cpp
    LIBS kestrel::sim_env
    TIMEOUT 60)
add_dependencies(sim_env_test kestrel-tool)
target_compile_definitions(sim_env_test PRIVATE KESTREL_TOOL_PATH="$<TARGET_FILE:kestrel-tool>")

if(KESTREL_BUILD_BENCH)
    # Prints the time of a 1080-beam scan in a cluttered scenario with a 10 k-triangle mesh.
    add_executable(sim_env_bench env_bench.cpp)
    target_link_libraries(sim_env_bench PRIVATE kestrel::sim_env)
    kestrel_warnings(sim_env_bench)
endif()
