# kestrel-tool: offline commands (one subcommand per file under src/; the table in main.cpp).
add_executable(kestrel-tool
    src/main.cpp
    src/arguments.cpp
    src/command_line.cpp
    src/scan_command.cpp
    src/scenarios_command.cpp
    src/slam_eval.cpp
    src/slam_eval_flight.cpp
    src/slam_eval_log.cpp
    src/bench_slam.cpp
    src/postprocess.cpp
    src/decode_command.cpp
    src/emulate_command.cpp
    src/export.cpp
    src/dose_sources.cpp
)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(kestrel-tool PRIVATE kestrel::sim_env kestrel::sim kestrel::sim_devices
    kestrel::control kestrel::slam kestrel::blackbox_format kestrel::blackbox_raw kestrel_tool_pcl
    kestrel::driver_xbus kestrel::driver_scip2 kestrel::driver_srf02 kestrel::driver_mavlink
    kestrel::onboard_json nlohmann_json::nlohmann_json kestrel::dose
    kestrel::cli)  # the commands' command lines (command_line.h)
if(TARGET kestrel::cloud)  # kestrel-tool diff, cloud-accuracy (onboard/cloud)
    target_sources(kestrel-tool PRIVATE src/diff_command.cpp src/cloud_accuracy_command.cpp)
    target_link_libraries(kestrel-tool PRIVATE kestrel::cloud)
endif()
# A logged flight re-run by the dense SLAM engine (flight_reprocess.h): postprocess and diff on
# logs, and their tests.
add_library(kestrel_tool_reprocess STATIC src/flight_reprocess.cpp)
target_include_directories(kestrel_tool_reprocess PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kestrel_tool_reprocess PUBLIC kestrel::slam
    PRIVATE kestrel::blackbox_format kestrel::control)
kestrel_warnings(kestrel_tool_reprocess)
target_link_libraries(kestrel-tool PRIVATE kestrel_tool_reprocess)
set_target_properties(kestrel-tool PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
kestrel_warnings(kestrel-tool)

# PCL, for bench-slam's PCL ICP baseline and postprocess, in a library of its own (linked
# PRIVATE, pcl_* targets named). VTK is hidden from find_package(PCL) so that PCL never looks for
# Debian's Qt 5 VTK module (../shared/TOOLCHAIN.md); PCL's VTK features are not used.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search registration filters io surface)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)
add_library(kestrel_tool_pcl STATIC
    src/bench_slam_pcl_icp.cpp
    src/postprocess_pcl.cpp
)
target_include_directories(kestrel_tool_pcl PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(kestrel_tool_pcl PUBLIC kestrel::slam
    PRIVATE pcl_common pcl_kdtree pcl_search pcl_registration pcl_filters pcl_io pcl_surface)
kestrel_warnings(kestrel_tool_pcl)
# GCC 12 false positive inside Eigen::umeyama (instantiated by PCL's SVD ICP): an SSE load of a
# 3-float vector reported as "partly outside array bounds". Only this file, only this warning.
set_source_files_properties(src/bench_slam_pcl_icp.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
